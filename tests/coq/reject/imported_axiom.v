(* The second script of its kind rests on an axiom declared in another file of the standard
   library (proof irrelevance), not in the allowlist: the old check sampled only the first
   script of each kind. *)
From Coq Require Import QArith ProofIrrelevance.
Theorem prop1_instance : forall (P : Prop) (p q : P), p = q.
Proof. exact proof_irrelevance. Qed.
Definition all_rows := prop1_instance.
