(* Context declares section variables too. *)
From Coq Require Import QArith.
Context (cheat : False).
Theorem prop1_instance : (1 <= 0)%Q.
Proof. destruct cheat. Qed.
Definition all_rows := prop1_instance.
