(* The paper's alpha_n, w_k and S_n = sum_k w_k^2 (Theorems 1-3), over R, for any sequence
   c_i = gamma * beta_i. *)
From Coq Require Import Reals Lra Lia.
From TTQL Require Import Finite.
Open Scope R_scope.

(* prod_range f a k = f a * f (a+1) * ... * f (a+k-1). *)
Fixpoint prod_range (f : nat -> R) (a k : nat) : R :=
  match k with O => 1 | S j => prod_range f a j * f (a + j)%nat end.

(* alpha_n = prod_{i=1}^{n-1} (i + c_i) / prod_{i=2}^{n} i. *)
Definition alpha (c : nat -> R) (n : nat) : R :=
  prod_range (fun i => INR i + c i) 1 (n - 1) / prod_range INR 2 (n - 1).

(* w_k = prod_{i=n-k}^{n-1} (i + c_i) / prod_{i=n-k}^{n} i. *)
Definition w (c : nat -> R) (n k : nat) : R :=
  prod_range (fun i => INR i + c i) (n - k) k / prod_range INR (n - k) (S k).

(* S_n = sum_{k=0}^{n-1} w_k^2. *)
Definition sum_w2 (c : nat -> R) (n : nat) : R := ssum n (fun k => (w c n k) ^ 2).

(* x^y for x >= 0 with 0^y = 0 (y <> 0) and 0^0 = 1, as the paper reads (n-1)^c at n = 1.
   Rpower alone would give the junk value exp (y * ln 0) = 1 there. *)
Definition rpow (x y : R) : R :=
  if Req_EM_T x 0 then (if Req_EM_T y 0 then 1 else 0) else Rpower x y.

Lemma prod_range_pos : forall f a k, (forall j, (j < k)%nat -> 0 < f (a + j)%nat) -> 0 < prod_range f a k.
Proof.
  intros f a k; induction k as [|k IH]; intros H; simpl; [lra|].
  apply Rmult_lt_0_compat; [apply IH; intros; apply H; lia | apply H; lia].
Qed.

Lemma prod_range_le : forall f g a k,
  (forall j, (j < k)%nat -> 0 <= f (a + j)%nat <= g (a + j)%nat) -> prod_range f a k <= prod_range g a k.
Proof.
  intros f g a k; induction k as [|k IH]; intros H; simpl; [lra|].
  assert (Hf : 0 <= prod_range f a k).
  { clear IH. induction k as [|k IHk]; simpl; [lra|].
    apply Rmult_le_pos; [apply IHk; intros; apply H; lia | apply H; lia]. }
  apply Rmult_le_compat; [exact Hf | apply H; lia | apply IH; intros; apply H; lia | apply H; lia].
Qed.

Lemma prod_range_first : forall f a k, prod_range f a (S k) = f a * prod_range f (S a) k.
Proof.
  intros f a k; induction k as [|k IH].
  - simpl. rewrite Nat.add_0_r. ring.
  - change (prod_range f a (S (S k))) with (prod_range f a (S k) * f (a + S k)%nat).
    rewrite IH. change (prod_range f (S a) (S k)) with (prod_range f (S a) k * f (S a + k)%nat).
    replace (a + S k)%nat with (S a + k)%nat by lia. ring.
Qed.

Lemma prod_range_div : forall f g a k, (forall j, (j < k)%nat -> g (a + j)%nat <> 0) ->
  prod_range f a k / prod_range g a k = prod_range (fun i => f i / g i) a k.
Proof.
  intros f g a k; induction k as [|k IH]; intros H; simpl; [field|].
  rewrite <- IH by (intros; apply H; lia).
  assert (prod_range g a k <> 0).
  { clear IH. induction k as [|k IHk]; simpl; [lra|].
    apply Rmult_integral_contrapositive; split; [apply IHk; intros; apply H; lia | apply H; lia]. }
  field. split; [apply H; lia | assumption].
Qed.

(* prod (1 + x_j) <= exp (sum x_j) for x_j >= 0. *)
Lemma prod_le_exp_sum : forall x a k, (forall j, (j < k)%nat -> 0 <= x (a + j)%nat) ->
  prod_range (fun i => 1 + x i) a k <= exp (ssum k (fun j => x (a + j)%nat)).
Proof.
  intros x a k; induction k as [|k IH]; intros H; simpl; [rewrite exp_0; lra|].
  rewrite exp_plus. apply Rmult_le_compat.
  - clear IH. induction k as [|k IHk]; simpl; [lra|].
    apply Rmult_le_pos; [apply IHk; intros; apply H; lia | pose proof (H k ltac:(lia)); lra].
  - pose proof (H k ltac:(lia)); lra.
  - apply IH; intros; apply H; lia.
  - apply exp_ineq1_le.
Qed.

(* Theorem 2 as printed, c <> 1/2: S_n <= e^(2c) / n^(2-2c) * (n^(1-2c)/(1-2c) - 1/(1-2c) + 1). *)
Definition thm2_printed_rhs (c : R) (n : nat) : R :=
  exp (2 * c) / Rpower (INR n) (2 - 2 * c) *
  (Rpower (INR n) (1 - 2 * c) / (1 - 2 * c) - 1 / (1 - 2 * c) + 1).

(* Theorem 2 as printed, c = 1/2: S_n <= (n-2)^(2c) / n^2 * e^(2c) * (1 + ln n). *)
Definition thm2_printed_rhs_half (c : R) (n : nat) : R :=
  rpow (INR n - 2) (2 * c) / (INR n * INR n) * exp (2 * c) * (1 + ln (INR n)).

(* Theorem 1's right-hand side alpha_n E_1 + sqrt(ln(1/delta) S_n / 2). *)
Definition thm1_rhs (c : nat -> R) (e1 delta : R) (n : nat) : R :=
  alpha c n * e1 + sqrt (ln (/ delta) * sum_w2 c n / 2).

Lemma alpha_1 : forall cs, alpha cs 1 = 1.
Proof. intros cs. unfold alpha. simpl. field. Qed.

Lemma alpha_2 : forall cs, alpha cs 2 = (1 + cs 1%nat) / 2.
Proof. intros cs. unfold alpha. simpl. field. Qed.

Lemma rpow_pos_base : forall x y, 0 < x -> rpow x y = Rpower x y.
Proof. intros x y H. unfold rpow. destruct (Req_EM_T x 0); [lra | reflexivity]. Qed.

Lemma rpow_zero_base : forall x y, x = 0 -> y <> 0 -> rpow x y = 0.
Proof. intros x y Hx Hy. unfold rpow. destruct (Req_EM_T x 0); [|lra]. destruct (Req_EM_T y 0); [lra | reflexivity]. Qed.
