(* Small lemmas that generated per-instance proof scripts (certs/**/*.v) rely on: instances
   name n, a and b as binary N numbers, which stay cheap where a unary nat would not. *)
From Coq Require Import Reals Lra Lia NArith.
Open Scope R_scope.

Lemma nat_le_N : forall k n, N.leb (N.of_nat k) n = true -> (k <= N.to_nat n)%nat.
Proof. intros k n H. apply N.leb_le in H. lia. Qed.

Lemma N_to_nat_le : forall a b, N.leb a b = true -> (N.to_nat a <= N.to_nat b)%nat.
Proof. intros a b H. apply N.leb_le in H. lia. Qed.

Lemma N_to_nat_ltb : forall a b, N.ltb a b = true -> Nat.ltb (N.to_nat a) (N.to_nat b) = true.
Proof. intros a b H. apply N.ltb_lt in H. apply Nat.ltb_lt. lia. Qed.

Lemma INR_N : forall x, INR (N.to_nat x) = IZR (Z.of_N x).
Proof. intros x. rewrite INR_IZR_INZ. f_equal. apply N_nat_Z. Qed.
