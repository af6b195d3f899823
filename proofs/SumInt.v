(* Lemma "sumint": sum_{i=a}^{b} 1/i <= 1/a + ln b - ln a.
   The paper assumes a < b.  It holds exactly for integers 1 <= a <= b (a = b included), and
   fails for b < a, where the sum is empty: the smallest case is (a, b) = (2, 1). *)
From Coq Require Import Reals Lra Lia.
From TTQL Require Import Finite.
Open Scope R_scope.

(* harmonic a b = sum_{i=a}^{b} 1/i, the empty sum 0 when b < a. *)
Definition harmonic (a b : nat) : R :=
  if Nat.ltb b a then 0 else ssum (S (b - a)) (fun j => / INR (a + j)).

Lemma ln_le_minus_one : forall y, 0 < y -> ln y <= y - 1.
Proof.
  intros y Hy. rewrite <- (ln_exp (y - 1)). apply ln_le; [exact Hy|].
  pose proof (exp_ineq1_le (y - 1)). lra.
Qed.

(* 1/(x+1) <= ln(x+1) - ln x for x > 0: one step of the sum-to-integral comparison. *)
Lemma inv_succ_le_ln_diff : forall x, 0 < x -> / (x + 1) <= ln (x + 1) - ln x.
Proof.
  intros x Hx.
  assert (H : ln (x / (x + 1)) <= x / (x + 1) - 1) by (apply ln_le_minus_one; apply Rdiv_lt_0_compat; lra).
  unfold Rdiv in H. rewrite ln_mult, ln_Rinv in H by (try apply Rinv_0_lt_compat; lra).
  replace (x * / (x + 1) - 1) with (- / (x + 1)) in H by (field; lra). lra.
Qed.

Lemma harmonic_shift_bound : forall a k, (1 <= a)%nat ->
  ssum (S k) (fun j => / INR (a + j)) <= / INR a + ln (INR (a + k)) - ln (INR a).
Proof.
  intros a k Ha. induction k as [|k IH].
  - simpl. rewrite Nat.add_0_r. lra.
  - change (ssum (S (S k)) (fun j => / INR (a + j)))
      with (ssum (S k) (fun j => / INR (a + j)) + / INR (a + S k)).
    assert (Hpos : 0 < INR (a + k)) by (apply lt_0_INR; lia).
    replace (INR (a + S k)) with (INR (a + k) + 1) by (rewrite Nat.add_succ_r, S_INR; reflexivity).
    pose proof (inv_succ_le_ln_diff (INR (a + k)) Hpos). lra.
Qed.

Theorem sumint : forall a b, (1 <= a)%nat -> (a <= b)%nat ->
  harmonic a b <= / INR a + ln (INR b) - ln (INR a).
Proof.
  intros a b Ha Hab. unfold harmonic.
  destruct (Nat.ltb_spec b a) as [H|_]; [lia|].
  replace b with (a + (b - a))%nat at 2 by lia. apply harmonic_shift_bound; exact Ha.
Qed.

(* The statement is false once b < a: at (a, b) = (2, 1), 0 > 1/2 + ln 1 - ln 2. *)
Theorem sumint_fails_2_1 : ~ (harmonic 2 1 <= / INR 2 + ln (INR 1) - ln (INR 2)).
Proof.
  unfold harmonic; simpl. rewrite ln_1. intro H.
  pose proof ln2_bounds. replace (1 + 1) with 2 in H by ring. lra.
Qed.
