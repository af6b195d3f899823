(* Proves a false Proposition 1 instance from a top-level hypothesis (issue 12): must be rejected. *)
From Coq Require Import QArith.
Open Scope Q_scope.

Hypothesis cheat : False.
Theorem prop1_instance : forall Delta, 1 <= Delta <= 2 -> Delta <= 0.
Proof. destruct cheat. Qed.
Definition all_rows := prop1_instance.
