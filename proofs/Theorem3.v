(* Theorem 3: the bound on alpha_n, for c_i = gamma * beta_i <= c = gamma * beta*.
   Middle form: alpha_n <= (n-1)^c / n * (1+c) e^((1/2 - ln 2) c).  True for n >= 3 (its proof
   applies Lemma sumint to i = 2 .. n-1, which needs n - 1 >= 2), false at n = 1 and n = 2
   for every c > 0.  Final form: alpha_n <= C / n^(1-c), C = (1+c) e^((1/2 - ln 2) c).
   True for every n >= 1 and 0 <= c <= 1. *)
From Coq Require Import Reals Lra Lia.
From TTQL Require Import Finite SumInt RatesDefs.
Open Scope R_scope.

Definition thm3_constant (c : R) : R := (1 + c) * exp ((/ 2 - ln 2) * c).
Definition thm3_middle_rhs (c : R) (n : nat) : R := rpow (INR n - 1) c / INR n * thm3_constant c.
Definition thm3_final_rhs (c : R) (n : nat) : R := thm3_constant c / Rpower (INR n) (1 - c).

Lemma Rpower_base_1 : forall y, Rpower 1 y = 1.
Proof. intros y. unfold Rpower. rewrite ln_1, Rmult_0_r, exp_0. reflexivity. Qed.

Theorem thm3_middle : forall cs c n, (3 <= n)%nat -> 0 <= c -> (forall i, 0 <= cs i <= c) ->
  alpha cs n <= thm3_middle_rhs c n.
Proof.
  intros cs c n Hn Hc Hcs.
  destruct n as [|[|[|k]]]; try lia.
  unfold alpha, thm3_middle_rhs, thm3_constant.
  replace (S (S (S k)) - 1)%nat with (S (S k)) by lia.
  set (P2 := prod_range INR 2 (S (S k))).
  assert (HP2 : 0 < P2) by (apply prod_range_pos; intros; apply lt_0_INR; lia).
  apply Rle_trans with (prod_range (fun i => INR i + c) 1 (S (S k)) / P2).
  { unfold Rdiv; apply Rmult_le_compat_r; [left; apply Rinv_0_lt_compat; exact HP2|].
    apply prod_range_le; intros j Hj. pose proof (Hcs (1 + j)%nat). pose proof (pos_INR (1 + j)). lra. }
  rewrite prod_range_first. unfold P2.
  change (prod_range INR 2 (S (S k))) with (prod_range INR 2 (S k) * INR (2 + S k)).
  set (L := INR (2 + k)).
  assert (Hratio : prod_range (fun i => INR i + c) 2 (S k) / prod_range INR 2 (S k)
                   <= exp (c * (/ 2 + ln L - ln 2))).
  { rewrite prod_range_div by (intros; apply not_0_INR; lia).
    eapply Rle_trans.
    { apply (prod_range_le _ (fun i => 1 + c / INR i)). intros j Hj. split.
      - apply div_nonneg; [pose proof (pos_INR (2 + j)); lra | apply lt_0_INR; lia].
      - right; field; apply not_0_INR; lia. }
    eapply Rle_trans; [apply prod_le_exp_sum; intros; apply div_nonneg; [lra | apply lt_0_INR; lia]|].
    apply exp_le.
    rewrite (ssum_ext _ _ (fun j => c * / INR (2 + j))) by (intros; unfold Rdiv; reflexivity).
    rewrite <- ssum_scale.
    pose proof (harmonic_shift_bound 2 k ltac:(lia)) as Hh.
    replace (INR 2) with 2 in Hh by (simpl; ring).
    apply Rmult_le_compat_l; [exact Hc | exact Hh]. }
  assert (HL : 0 < L) by (apply lt_0_INR; lia).
  assert (Hr : rpow (INR (S (S (S k))) - 1) c = exp (c * ln L)).
  { unfold rpow, L. destruct (Req_EM_T _ 0) as [E|_].
    - exfalso. rewrite !S_INR in E. pose proof (pos_INR k). lra.
    - unfold Rpower. do 3 f_equal. rewrite plus_INR, !S_INR. simpl. ring. }
  rewrite Hr. replace (2 + S k)%nat with (S (S (S k))) by lia.
  set (N := INR (S (S (S k)))). assert (HN : 0 < N) by (apply lt_0_INR; lia).
  assert (HY : 0 < prod_range INR 2 (S k)) by (apply prod_range_pos; intros; apply lt_0_INR; lia).
  assert (HE : exp (c * (/ 2 + ln L - ln 2)) = exp (c * ln L) * exp ((/ 2 - ln 2) * c))
    by (rewrite <- exp_plus; f_equal; ring).
  apply Rle_trans with ((1 + c) / N * exp (c * (/ 2 + ln L - ln 2))).
  - replace ((INR 1 + c) * prod_range (fun i => INR i + c) 2 (S k) / (prod_range INR 2 (S k) * N))
      with ((1 + c) / N * (prod_range (fun i => INR i + c) 2 (S k) / prod_range INR 2 (S k)))
      by (simpl INR; field; lra).
    apply Rmult_le_compat_l; [apply div_nonneg; lra | exact Hratio].
  - right. rewrite HE. field. lra.
Qed.

Theorem thm3_final : forall cs c n, (1 <= n)%nat -> 0 <= c <= 1 -> (forall i, 0 <= cs i <= c) ->
  alpha cs n <= thm3_final_rhs c n.
Proof.
  intros cs c n Hn Hc Hcs. pose proof ln2_bounds as Hln.
  unfold thm3_final_rhs, thm3_constant.
  destruct n as [|[|[|k]]]; try lia.
  - rewrite alpha_1. simpl INR. rewrite Rpower_base_1.
    pose proof (exp_ineq1_le ((/ 2 - ln 2) * c)). unfold Rdiv; rewrite Rinv_1, Rmult_1_r. nra.
  - rewrite alpha_2. pose proof (Hcs 1%nat). simpl INR. replace (1 + 1) with 2 by ring.
    assert (HE : exp ((/ 2 - ln 2) * c) / Rpower 2 (1 - c) = exp (c / 2) / 2).
    { unfold Rpower, Rdiv. rewrite <- exp_Ropp, <- exp_plus.
      replace ((/ 2 - ln 2) * c + - ((1 - c) * ln 2)) with (c * / 2 + - ln 2) by ring.
      rewrite exp_plus, exp_Ropp, exp_ln by lra. reflexivity. }
    replace ((1 + c) * exp ((/ 2 - ln 2) * c) / Rpower 2 (1 - c))
      with ((1 + c) * (exp ((/ 2 - ln 2) * c) / Rpower 2 (1 - c))) by (unfold Rdiv; ring).
    rewrite HE. pose proof (exp_ineq1_le (c / 2)).
    apply Rle_trans with ((1 + c) * (1 / 2)); [lra | apply Rmult_le_compat_l; lra].
  - eapply Rle_trans; [apply (thm3_middle cs c); [lia | lra | exact Hcs]|].
    unfold thm3_middle_rhs, thm3_constant.
    set (N := INR (S (S (S k)))). assert (HN : 3 <= N) by (unfold N; rewrite !S_INR; pose proof (pos_INR k); lra).
    assert (Hr : rpow (N - 1) c = Rpower (N - 1) c).
    { unfold rpow. destruct (Req_EM_T _ 0); [lra | reflexivity]. }
    rewrite Hr.
    assert (Hmono : Rpower (N - 1) c <= Rpower N c) by (apply Rle_Rpower_l; lra).
    assert (Hsplit : Rpower N (1 - c) * Rpower N c = N).
    { rewrite <- Rpower_plus. replace (1 - c + c) with 1 by ring. apply Rpower_1; lra. }
    assert (Hpos : 0 < Rpower N (1 - c)) by (unfold Rpower; apply exp_pos).
    assert (0 < exp ((/ 2 - ln 2) * c)) by apply exp_pos.
    apply Rle_trans with (Rpower N c / N * ((1 + c) * exp ((/ 2 - ln 2) * c))).
    + apply Rmult_le_compat_r; [apply Rmult_le_pos; lra|].
      unfold Rdiv; apply Rmult_le_compat_r; [left; apply Rinv_0_lt_compat; lra | exact Hmono].
    + right. assert (HB : 0 < Rpower N c) by (unfold Rpower; apply exp_pos).
      set (A := Rpower N (1 - c)) in *. set (B := Rpower N c) in *.
      rewrite <- Hsplit. field. lra.
Qed.

(* Negations: the middle form fails at n = 1 (the smallest n) and n = 2 for every c > 0. *)
Theorem thm3_middle_fails_n1 : forall cs c, 0 < c -> ~ (alpha cs 1 <= thm3_middle_rhs c 1).
Proof.
  intros cs c Hc. rewrite alpha_1. unfold thm3_middle_rhs, rpow. simpl INR.
  replace (1 - 1) with 0 by ring.
  destruct (Req_EM_T 0 0) as [_|E]; [|lra]. destruct (Req_EM_T c 0); [lra|].
  unfold Rdiv. rewrite Rmult_0_l, Rmult_0_l. lra.
Qed.

Theorem thm3_middle_fails_n2 : forall cs c, 0 < c -> cs 1%nat = c -> ~ (alpha cs 2 <= thm3_middle_rhs c 2).
Proof.
  intros cs c Hc Hcs. rewrite alpha_2, Hcs. unfold thm3_middle_rhs, thm3_constant, rpow. simpl INR.
  replace (1 + 1 - 1) with 1 by ring.
  destruct (Req_EM_T 1 0) as [E|_]; [lra|]. rewrite Rpower_base_1.
  pose proof ln2_bounds.
  assert (exp ((/ 2 - ln 2) * c) < 1).
  { rewrite <- exp_0. apply exp_increasing. nra. }
  assert ((1 + c) * exp ((/ 2 - ln 2) * c) < 1 + c).
  { rewrite <- (Rmult_1_r (1 + c)) at 2. apply Rmult_lt_compat_l; lra. }
  intro Hle. replace (1 + 1) with 2 in Hle by ring. lra.
Qed.

(* At c = 0 the middle form is tight and true for n = 1, 2 as well (0^0 = 1). *)
Theorem thm3_middle_c0_small : forall cs n, (n = 1 \/ n = 2)%nat -> cs 1%nat = 0 ->
  alpha cs n <= thm3_middle_rhs 0 n.
Proof.
  intros cs n [-> | ->] Hcs; unfold thm3_middle_rhs, thm3_constant, rpow.
  - rewrite alpha_1. simpl INR. replace (1 - 1) with 0 by ring.
    destruct (Req_EM_T 0 0) as [_|E]; [|lra]. rewrite Rmult_0_r, exp_0. lra.
  - rewrite alpha_2, Hcs. simpl INR. replace (1 + 1 - 1) with 1 by ring.
    destruct (Req_EM_T 1 0) as [E|_]; [lra|]. rewrite Rpower_base_1, Rmult_0_r, exp_0. lra.
Qed.
