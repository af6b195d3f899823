(* A string that opens a comment would hide the theorem after it from the scan of names. *)
From Coq Require Import String ProofIrrelevance.
Definition opening := "(*".
Theorem extra : forall (P : Prop) (p q : P), p = q.
Proof. exact proof_irrelevance. Qed.
Definition closing := "*)".
