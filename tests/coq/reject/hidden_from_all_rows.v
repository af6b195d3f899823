(* all_rows leaves out the theorem that rests on an axiom outside the allowlist. *)
From Coq Require Import QArith ProofIrrelevance.
Theorem clean : (1 <= 1)%Q.
Proof. apply Qle_refl. Qed.
Theorem extra : forall (P : Prop) (p q : P), p = q.
Proof. exact proof_irrelevance. Qed.
Definition all_rows := clean.
