(* Theorem 2: the sum S_n = sum_{k<n} w_k^2 of the sampling error.
   - For c = gamma beta* <> 1/2, c >= 0, the printed bound
       S_n <= e^(2c) / n^(2-2c) (n^(1-2c)/(1-2c) - 1/(1-2c) + 1)
     holds for every n >= 1 and every 0 <= c_i <= c ([thm2_printed]).  The proof is not the
     paper's: its step (d) is false at k = n - 1 (the intermediate bound fails at n = 2, 3);
     here w_k <= e^c (n/(n-k))^c / n termwise (Lemma sumint with 1/a <= 1 and n - 1 <= n),
     and sum_{t=1}^{n} t^(-2c) <= 1 + (n^(1-2c) - 1)/(1-2c) by the mean value theorem.
   - For c = 1/2 the printed branch (n-2)^(2c)/n^2 e^(2c) (1 + ln n) is false at n = 1, 2, 3
     ([thm2_c_half_false]); with n in place of n - 2 it holds for every n ([thm2_half_corrected]). *)
From Coq Require Import Reals Lra Lia.
From TTQL Require Import Finite SumInt RatesDefs Theorem3.
Open Scope R_scope.

(* --- Tools. --- *)

(* For e <= 0 the power x^e decreases in x > 0. *)
Lemma Rpower_anti : forall x y e, 0 < x -> x <= y -> e <= 0 -> Rpower y e <= Rpower x e.
Proof.
  intros x y e Hx Hxy He. unfold Rpower. apply exp_le.
  assert (ln x <= ln y) by (apply ln_le; lra). nra.
Qed.

Lemma Rpower_pos : forall x e, 0 < Rpower x e.
Proof. intros; unfold Rpower; apply exp_pos. Qed.

(* One step of the sum-to-integral comparison: (x+1)^(-2c) <= ((x+1)^a - x^a)/a, a = 1 - 2c <> 0. *)
Lemma rpow_step : forall c x, 0 <= c -> c <> / 2 -> 1 <= x ->
  Rpower (x + 1) (- (2 * c)) <= (Rpower (x + 1) (1 - 2 * c) - Rpower x (1 - 2 * c)) / (1 - 2 * c).
Proof.
  intros c x Hc Hh Hx. set (a := 1 - 2 * c). assert (Ha : a <> 0) by (unfold a; intro; apply Hh; lra).
  set (f := mult_real_fct (/ a) (fun y => Rpower y a)).
  destruct (MVT_cor2 f (fun y => / a * (a * Rpower y (a - 1))) x (x + 1)) as (xi & Hmvt & Hxi); [lra| |].
  { intros y Hy. apply derivable_pt_lim_scal, derivable_pt_lim_power. lra. }
  unfold f, mult_real_fct in Hmvt.
  replace ((Rpower (x + 1) a - Rpower x a) / a) with (/ a * Rpower (x + 1) a - / a * Rpower x a) by (field; exact Ha).
  rewrite Hmvt. replace (/ a * (a * Rpower xi (a - 1)) * (x + 1 - x)) with (Rpower xi (a - 1)) by (field; exact Ha).
  replace (a - 1) with (- (2 * c)) by (unfold a; ring). apply Rpower_anti; lra.
Qed.

(* sum_{t=1}^{n} t^(-2c) <= 1 + (n^(1-2c) - 1)/(1-2c). *)
Lemma rpow_sum_bound : forall c n, 0 <= c -> c <> / 2 -> (1 <= n)%nat ->
  ssum n (fun j => Rpower (INR (S j)) (- (2 * c))) <= 1 + (Rpower (INR n) (1 - 2 * c) - 1) / (1 - 2 * c).
Proof.
  intros c n Hc Hh Hn. assert (Ha : 1 - 2 * c <> 0) by (intro; apply Hh; lra).
  induction n as [|n IH]; [lia|]. destruct n as [|n].
  - simpl. rewrite !Rpower_base_1. replace ((1 - 1) / (1 - 2 * c)) with 0 by (field; exact Ha). lra.
  - change (ssum (S (S n)) (fun j => Rpower (INR (S j)) (- (2 * c))))
      with (ssum (S n) (fun j => Rpower (INR (S j)) (- (2 * c))) + Rpower (INR (S (S n))) (- (2 * c))).
    assert (Hs := rpow_step c (INR (S n)) Hc Hh ltac:(rewrite S_INR; pose proof (pos_INR n); lra)).
    rewrite <- S_INR in Hs. specialize (IH ltac:(lia)).
    replace (1 + (Rpower (INR (S (S n))) (1 - 2 * c) - 1) / (1 - 2 * c)) with
      ((1 + (Rpower (INR (S n)) (1 - 2 * c) - 1) / (1 - 2 * c)) +
       (Rpower (INR (S (S n))) (1 - 2 * c) - Rpower (INR (S n)) (1 - 2 * c)) / (1 - 2 * c)) by (field; exact Ha).
    lra.
Qed.

(* --- The termwise bound on w_k. --- *)

Lemma w_nonneg : forall cs n k, (forall i, 0 <= cs i) -> (k < n)%nat -> 0 <= w cs n k.
Proof.
  intros cs n k Hcs Hk. unfold w. apply div_nonneg.
  - left. apply prod_range_pos. intros j _. pose proof (Hcs (n - k + j)%nat). assert (0 < INR (n - k + j)) by (apply lt_0_INR; lia). lra.
  - apply prod_range_pos. intros j _. apply lt_0_INR. lia.
Qed.

(* w_k <= e^c n^c (n-k)^(-c) / n, for 0 <= c_i <= c and k < n. *)
Lemma w_bound : forall cs c n k, (forall i, 0 <= cs i <= c) -> (k < n)%nat ->
  w cs n k <= exp c * Rpower (INR n) c * Rpower (INR (n - k)) (- c) / INR n.
Proof.
  intros cs c n k Hcs Hk. set (m := (n - k)%nat). assert (Hm : (1 <= m)%nat) by (unfold m; lia).
  assert (Hc : 0 <= c) by (pose proof (Hcs O); lra).
  assert (Hn : 0 < INR n) by (apply lt_0_INR; lia). assert (HmR : 0 < INR m) by (apply lt_0_INR; lia).
  unfold w. fold m.
  change (prod_range INR m (S k)) with (prod_range INR m k * INR (m + k)). replace (m + k)%nat with n by (unfold m; lia).
  assert (HP : 0 < prod_range INR m k) by (apply prod_range_pos; intros; apply lt_0_INR; lia).
  replace (prod_range (fun i => INR i + cs i) m k / (prod_range INR m k * INR n))
    with (prod_range (fun i => INR i + cs i) m k / prod_range INR m k / INR n) by (field; lra).
  unfold Rdiv at 1 3. apply Rmult_le_compat_r; [left; apply Rinv_0_lt_compat; exact Hn|].
  rewrite prod_range_div by (intros; apply not_0_INR; lia).
  eapply Rle_trans.
  { apply (prod_range_le _ (fun i => 1 + c / INR i)). intros j _. assert (0 < INR (m + j)) by (apply lt_0_INR; lia).
    pose proof (Hcs (m + j)%nat). split.
    - apply div_nonneg; lra.
    - replace ((INR (m + j) + cs (m + j)%nat) / INR (m + j)) with (1 + cs (m + j)%nat / INR (m + j)) by (field; lra).
      apply Rplus_le_compat_l. unfold Rdiv. apply Rmult_le_compat_r; [left; apply Rinv_0_lt_compat|]; lra. }
  eapply Rle_trans; [apply prod_le_exp_sum; intros; apply div_nonneg; [lra | apply lt_0_INR; lia]|].
  (* sum_j c/(m+j) <= c (1 + ln n - ln m) *)
  assert (Hh : ssum k (fun j => / INR (m + j)) <= 1 + ln (INR n) - ln (INR m)).
  { destruct k as [|k'].
    - simpl. replace m with n by (unfold m; lia). lra.
    - eapply Rle_trans; [apply harmonic_shift_bound; exact Hm|].
      assert (/ INR m <= 1). { rewrite <- Rinv_1. apply Rinv_le_contravar; [lra|]. apply (le_INR 1); exact Hm. }
      assert (ln (INR (m + k')) <= ln (INR n)) by (apply ln_le; [apply lt_0_INR; lia | apply le_INR; unfold m; lia]).
      lra. }
  rewrite (ssum_ext _ _ (fun j => c * / INR (m + j))) by (intros; reflexivity). rewrite <- ssum_scale.
  replace (exp c * Rpower (INR n) c * Rpower (INR m) (- c)) with (exp (c * (1 + ln (INR n) - ln (INR m)))).
  - apply exp_le. apply Rmult_le_compat_l; [exact Hc | exact Hh].
  - unfold Rpower. rewrite <- !exp_plus. f_equal. ring.
Qed.

(* S_n <= e^(2c) n^(2c) / n^2 * sum_{t=1}^{n} t^(-2c). *)
Lemma sum_w2_bound : forall cs c n, (forall i, 0 <= cs i <= c) -> (1 <= n)%nat ->
  sum_w2 cs n <= exp (2 * c) * Rpower (INR n) (2 * c) / (INR n * INR n) *
                 ssum n (fun j => Rpower (INR (S j)) (- (2 * c))).
Proof.
  intros cs c n Hcs Hn. assert (Hnn : 0 < INR n) by (apply lt_0_INR; lia).
  assert (Hcs0 : forall i, 0 <= cs i) by (intros i; apply Hcs).
  unfold sum_w2. rewrite ssum_scale.
  rewrite <- (ssum_rev n (fun j => exp (2 * c) * Rpower (INR n) (2 * c) / (INR n * INR n) *
                                   Rpower (INR (S j)) (- (2 * c)))).
  apply ssum_le. intros k Hk. replace (S (n - 1 - k)) with (n - k)%nat by lia.
  pose proof (w_bound cs c n k Hcs Hk) as Hw. pose proof (w_nonneg cs n k Hcs0 Hk) as H0.
  assert (HmR : 0 < INR (n - k)) by (apply lt_0_INR; lia).
  apply Rle_trans with ((exp c * Rpower (INR n) c * Rpower (INR (n - k)) (- c) / INR n) ^ 2).
  - apply pow_incr. lra.
  - right. replace (2 * c) with (c + c) by ring. replace (- (c + c)) with (- c + - c) by ring.
    rewrite !Rpower_plus, exp_plus. field. lra.
Qed.

(* --- Theorem 2 as printed, c <> 1/2: true for every n >= 1. --- *)

Lemma Rpower_split2 : forall x c, 0 < x -> Rpower x (2 - 2 * c) * Rpower x (2 * c) = x * x.
Proof.
  intros x c Hx. rewrite <- Rpower_plus. replace (2 - 2 * c + 2 * c) with (INR 2) by (simpl; ring).
  rewrite Rpower_pow by exact Hx. ring.
Qed.

Theorem thm2_printed : forall cs c n, (1 <= n)%nat -> c <> / 2 -> (forall i, 0 <= cs i <= c) ->
  sum_w2 cs n <= thm2_printed_rhs c n.
Proof.
  intros cs c n Hn Hh Hcs. assert (Hc : 0 <= c) by (pose proof (Hcs O); lra).
  assert (HN : 0 < INR n) by (apply lt_0_INR; lia). assert (Ha : 1 - 2 * c <> 0) by (intro; apply Hh; lra).
  eapply Rle_trans; [apply (sum_w2_bound cs c n Hcs Hn)|].
  assert (HE : 0 <= exp (2 * c) * Rpower (INR n) (2 * c) / (INR n * INR n)).
  { apply div_nonneg; [apply Rmult_le_pos; [left; apply exp_pos | left; apply Rpower_pos] | nra]. }
  eapply Rle_trans; [apply Rmult_le_compat_l; [exact HE | apply rpow_sum_bound; assumption]|].
  right. unfold thm2_printed_rhs. pose proof (Rpower_split2 (INR n) c HN) as Hs.
  pose proof (Rpower_pos (INR n) (2 - 2 * c)). pose proof (Rpower_pos (INR n) (2 * c)).
  replace (Rpower (INR n) (2 * c)) with (INR n * INR n / Rpower (INR n) (2 - 2 * c))
    by (rewrite <- Hs; field; lra).
  field. repeat split; lra.
Qed.

(* --- The c = 1/2 branch. --- *)

(* With n^(2c) in place of the printed (n-2)^(2c): S_n <= n^(2c)/n^2 e^(2c) (1 + ln n) at c = 1/2. *)
Theorem thm2_half_corrected : forall cs n, (1 <= n)%nat -> (forall i, 0 <= cs i <= / 2) ->
  sum_w2 cs n <= Rpower (INR n) (2 * / 2) / (INR n * INR n) * exp (2 * / 2) * (1 + ln (INR n)).
Proof.
  intros cs n Hn Hcs. assert (HN : 0 < INR n) by (apply lt_0_INR; lia).
  eapply Rle_trans; [apply (sum_w2_bound cs (/ 2) n Hcs Hn)|].
  replace (2 * / 2) with 1 by field. replace (- 1) with (- (1)) by ring.
  rewrite (ssum_ext _ _ (fun j => / INR (1 + j))).
  2:{ intros j _. rewrite Rpower_Ropp, Rpower_1 by (apply lt_0_INR; lia). reflexivity. }
  assert (Hh : ssum n (fun j => / INR (1 + j)) <= 1 + ln (INR n)).
  { destruct n as [|k]; [lia|]. pose proof (harmonic_shift_bound 1 k ltac:(lia)) as H.
    replace (1 + k)%nat with (S k) in H by lia. change (INR 1) with 1 in H. rewrite Rinv_1, ln_1 in H. lra. }
  assert (0 <= exp 1 * Rpower (INR n) 1 / (INR n * INR n))
    by (apply div_nonneg; [apply Rmult_le_pos; [left; apply exp_pos | left; apply Rpower_pos] | nra]).
  apply Rle_trans with (exp 1 * Rpower (INR n) 1 / (INR n * INR n) * (1 + ln (INR n))).
  - apply Rmult_le_compat_l; assumption.
  - right. field. lra.
Qed.

(* S_1 = 1, S_2 = 13/16, S_3 = 389/576 at c_i = 1/2. *)
Lemma sum_w2_half_values :
  sum_w2 (fun _ => / 2) 1 = 1 /\ sum_w2 (fun _ => / 2) 2 = 13 / 16 /\ sum_w2 (fun _ => / 2) 3 = 389 / 576.
Proof. unfold sum_w2, w; simpl; repeat split; field. Qed.

(* e (1 + ln 3) <= 6: ln 3 <= 3/e since ln (3/e) <= 3/e - 1. *)
Lemma e_ln3_le_6 : exp 1 * (1 + ln 3) <= 6.
Proof.
  pose proof exp_le_3 as He3. pose proof (exp_pos 1) as He.
  assert (H : ln (3 / exp 1) <= 3 / exp 1 - 1) by (apply ln_le_minus_one; apply Rdiv_lt_0_compat; lra).
  unfold Rdiv in H. rewrite ln_mult, ln_Rinv, ln_exp in H by (try apply Rinv_0_lt_compat; lra).
  assert (exp 1 * ln 3 <= 3).
  { apply Rmult_le_compat_l with (r := exp 1) in H; [|lra].
    replace (exp 1 * (3 * / exp 1 - 1)) with (3 - exp 1) in H by (field; lra). nra. }
  nra.
Qed.

(* Theorem 2, c = 1/2, as printed: S_n <= (n-2)^(2c)/n^2 e^(2c) (1 + ln n).  Since 2c = 1 is an
   integer, (n - 2)^(2c) is the integer power (n - 2)^1, defined also at n = 1 where it is -1
   and the right-hand side is negative.  False at n = 1, 2, 3 (with c_i = c = 1/2 for all i);
   at n = 2, 3 also with the library's reading [thm2_printed_rhs_half] (0^1 = 0, 1^1 = 1). *)
Theorem thm2_c_half_false :
  (forall n, (1 <= n <= 3)%nat ->
     (INR n - 2) ^ 1 / (INR n * INR n) * exp 1 * (1 + ln (INR n)) < sum_w2 (fun _ => / 2) n) /\
  (forall n, (2 <= n <= 3)%nat -> thm2_printed_rhs_half (/ 2) n < sum_w2 (fun _ => / 2) n).
Proof.
  destruct sum_w2_half_values as (H1 & H2 & H3). pose proof e_ln3_le_6 as H6. pose proof (exp_pos 1).
  assert (Hln3 : 0 < ln 3) by (rewrite <- ln_1; apply ln_increasing; lra).
  assert (R3 : rpow 1 1 = 1) by (rewrite rpow_pos_base by lra; apply Rpower_1; lra).
  assert (R2 : rpow 0 1 = 0) by (apply rpow_zero_base; lra).
  split; intros n Hn; [|unfold thm2_printed_rhs_half; replace (2 * / 2) with 1 by field];
    (destruct n as [|[|[|[|n]]]]; try lia); simpl INR;
    [rewrite H1 | rewrite H2 | rewrite H3 | rewrite H2 | rewrite H3];
    replace (1 + 1) with 2 by ring; try replace (2 + 1) with 3 by ring; try rewrite ln_1.
  - simpl. lra.
  - replace (2 - 2) with 0 by ring. simpl. lra.
  - replace (3 - 2) with 1 by ring. simpl. nra.
  - replace (2 - 2) with 0 by ring. rewrite R2. lra.
  - replace (3 - 2) with 1 by ring. rewrite R3. nra.
Qed.
