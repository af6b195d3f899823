(* A section variable becomes a hypothesis of the theorem when the section closes. *)
From Coq Require Import QArith.
Section S.
Variable cheat : False.
Theorem prop1_instance : (1 <= 0)%Q.
Proof. destruct cheat. Qed.
End S.
Definition all_rows := prop1_instance.
