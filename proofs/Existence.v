(* Existence of Q*: for every well-formed finite MDP, value iteration q_0 = 0, q_(k+1) = T q_k
   converges (T is a gamma-contraction in the sup norm, so the iterates are Cauchy on each
   (s, a), and R is complete), and its limit is a fixed point of the Bellman optimality
   operator T, the only one (Bellman.v).  [Qstar m] is that limit, a plain function of m:
   it is 0 outside S x A and for MDPs that are not well formed, where nothing is claimed. *)
From Coq Require Import Reals Lra Lia List.
From TTQL Require Import Finite Residual Bellman.
Open Scope R_scope.

(* --- Decidability of well-formedness (the reals' order is decidable in Coq.Reals). --- *)

Lemma forall_lt_dec : forall n (P : nat -> Prop), (forall i, {P i} + {~ P i}) ->
  {forall i, (i < n)%nat -> P i} + {~ forall i, (i < n)%nat -> P i}.
Proof.
  induction n as [|n IH]; intros P HP.
  - left; intros; lia.
  - destruct (IH P HP) as [H|H].
    + destruct (HP n) as [Hn|Hn].
      * left; intros i Hi. destruct (Nat.eq_dec i n) as [->|E]; [exact Hn | apply H; lia].
      * right; intro H'. apply Hn, H'. lia.
    + right; intro H'. apply H; intros; apply H'; lia.
Qed.

Definition well_formed_dec (m : mdp) : {well_formed m} + {~ well_formed m}.
Proof.
  unfold well_formed.
  destruct (le_dec 1 (n_actions m)) as [HA|HA]; [|right; tauto].
  destruct (Rle_dec 0 (discount m)) as [H0|H0]; [|right; tauto].
  destruct (Rlt_dec (discount m) 1) as [H1|H1]; [|right; tauto].
  destruct (forall_lt_dec (n_states m) (fun s => forall a, (a < n_actions m)%nat ->
              forall s', (s' < n_states m)%nat -> 0 <= trans m s a s')) as [HP|HP].
  { intros s. apply forall_lt_dec; intros a. apply forall_lt_dec; intros s'. apply Rle_dec. }
  - destruct (forall_lt_dec (n_states m) (fun s => forall a, (a < n_actions m)%nat ->
                ssum (n_states m) (trans m s a) = 1)) as [HS|HS].
    { intros s. apply forall_lt_dec; intros a. apply Req_EM_T. }
    + left. repeat split; auto.
    + right. intros (_ & _ & _ & H). apply HS. intros s Hs a Ha. apply H; auto.
  - right. intros (_ & _ & H & _). apply HP. intros s Hs a Ha s' Hs'. apply H; auto.
Defined.

(* --- Bounds on maxima and on the operator. --- *)

Lemma amax_abs_le : forall k f d, (forall j, (j <= k)%nat -> Rabs (f j) <= d) -> Rabs (amax k f) <= d.
Proof.
  induction k as [|k IH]; intros f d H; simpl; [apply H; lia|].
  assert (H1 : Rabs (amax k f) <= d) by (apply IH; intros; apply H; lia).
  assert (H2 : Rabs (f (S k)) <= d) by (apply H; lia).
  apply abs_le_iff in H1, H2. apply abs_le_iff. unfold Rmax; destruct (Rle_dec _ _); lra.
Qed.

(* |max_a q(s, a)| <= ||q|| for every state s < |S|. *)
Lemma vmax_abs_le : forall m q s, (1 <= n_actions m)%nat -> (s < n_states m)%nat ->
  Rabs (vmax m q s) <= supl (pairs m) q.
Proof.
  intros m q s HA Hs. unfold vmax. apply amax_abs_le. intros a Ha.
  apply (supl_ge (pairs m) q (s, a)). apply in_pairs. lia.
Qed.

(* --- Value iteration. --- *)

Fixpoint vi (m : mdp) (k : nat) : nat * nat -> R :=
  match k with O => fun _ => 0 | S j => bellman m (vi m j) end.

Definition vi_d0 (m : mdp) : R := sup_dist _ (pairs m) (vi m 1) (vi m 0).

Lemma vi_step : forall m k, well_formed m ->
  sup_dist _ (pairs m) (vi m (S k)) (vi m k) <= discount m ^ k * vi_d0 m.
Proof.
  intros m k Hwf. pose proof (bellman_contraction m Hwf) as Hc. destruct Hwf as (_ & Hg & _).
  induction k as [|k IH]; [rewrite pow_O, Rmult_1_l; right; reflexivity|].
  change (vi m (S (S k))) with (bellman m (vi m (S k))).
  change (vi m (S k)) with (bellman m (vi m k)) at 2.
  eapply Rle_trans; [apply Hc|].
  change (discount m ^ S k) with (discount m * discount m ^ k). rewrite Rmult_assoc.
  apply Rmult_le_compat_l; [lra | exact IH].
Qed.

Lemma vi_d0_nonneg : forall m, 0 <= vi_d0 m.
Proof. intros; apply sup_dist_nonneg. Qed.

(* ||q_(n+p) - q_n|| <= gamma^n d0 (1 - gamma^p) / (1 - gamma) <= gamma^n d0 / (1 - gamma). *)
Lemma vi_tail : forall m n p, well_formed m ->
  sup_dist _ (pairs m) (vi m (n + p)) (vi m n) <= discount m ^ n * vi_d0 m / (1 - discount m).
Proof.
  intros m n p Hwf. pose proof Hwf as (_ & Hg & _).
  assert (Hgn : 0 <= discount m ^ n) by (apply pow_le; lra).
  assert (Hd := vi_d0_nonneg m).
  assert (Hb : sup_dist _ (pairs m) (vi m (n + p)) (vi m n) <=
               discount m ^ n * vi_d0 m * (1 - discount m ^ p) / (1 - discount m)).
  { induction p as [|p IH].
    - rewrite Nat.add_0_r. unfold sup_dist. simpl pow.
      replace (discount m ^ n * vi_d0 m * (1 - 1) / (1 - discount m)) with 0 by (field; lra).
      apply supl_le; [lra|]. intros i _. rewrite Rminus_diag_eq, Rabs_R0 by reflexivity. lra.
    - eapply Rle_trans; [apply (sup_dist_triangle _ _ _ (vi m (n + p)))|].
      rewrite Nat.add_succ_r. eapply Rle_trans; [apply Rplus_le_compat; [apply vi_step; exact Hwf | exact IH]|].
      right. rewrite pow_add. simpl pow. field. lra. }
  eapply Rle_trans; [exact Hb|]. unfold Rdiv. apply Rmult_le_compat_r; [left; apply Rinv_0_lt_compat; lra|].
  assert (0 <= discount m ^ p) by (apply pow_le; lra).
  assert (0 <= discount m ^ n * vi_d0 m) by (apply Rmult_le_pos; lra). nra.
Qed.

(* gamma^n d0 / (1 - gamma) gets below any eps > 0. *)
Lemma vi_rate_small : forall m eps, well_formed m -> 0 < eps ->
  exists N, forall n, (N <= n)%nat -> discount m ^ n * vi_d0 m / (1 - discount m) < eps.
Proof.
  intros m eps Hwf He. pose proof Hwf as (_ & Hg & _). pose proof (vi_d0_nonneg m) as Hd.
  assert (Hy : 0 < eps * (1 - discount m) / (vi_d0 m + 1)) by (apply Rdiv_lt_0_compat; nra).
  destruct (pow_lt_1_zero (discount m) ltac:(rewrite Rabs_pos_eq; lra) _ Hy) as [N HN].
  exists N. intros n Hn. specialize (HN n Hn). rewrite Rabs_pos_eq in HN by (apply pow_le; lra).
  assert (Hgn : 0 <= discount m ^ n) by (apply pow_le; lra).
  apply Rmult_lt_reg_r with (1 - discount m); [lra|].
  unfold Rdiv. rewrite Rmult_assoc, Rinv_l, Rmult_1_r by lra.
  apply Rmult_lt_compat_r with (r := vi_d0 m + 1) in HN; [|lra].
  unfold Rdiv in HN. rewrite Rmult_assoc, Rinv_l, Rmult_1_r in HN by lra. nra.
Qed.

Lemma vi_cauchy : forall m, well_formed m -> forall sa, In sa (pairs m) ->
  Cauchy_crit (fun k => vi m k sa).
Proof.
  intros m Hwf sa Hin eps He. destruct (vi_rate_small m eps Hwf He) as [N HN].
  exists N. intros n p Hn Hp. unfold R_dist.
  assert (Hk : forall a b, (N <= a)%nat -> (a <= b)%nat -> Rabs (vi m b sa - vi m a sa) < eps).
  { intros a b Ha Hab. replace b with (a + (b - a))%nat by lia.
    eapply Rle_lt_trans; [apply (supl_ge (pairs m) (fun i => vi m _ i - vi m a i)); exact Hin|].
    eapply Rle_lt_trans; [apply vi_tail; exact Hwf | apply HN; exact Ha]. }
  destruct (le_dec n p) as [H|H].
  - rewrite Rabs_minus_sym. apply Hk; lia.
  - apply Hk; lia.
Qed.

(* --- The limit. --- *)

Lemma in_pairs_of : forall m s a, (s < n_states m)%nat -> (a < n_actions m)%nat -> In (s, a) (pairs m).
Proof. intros m s a Hs Ha. apply in_pairs; auto. Qed.

Definition Qstar (m : mdp) (sa : nat * nat) : R :=
  match well_formed_dec m, lt_dec (fst sa) (n_states m), lt_dec (snd sa) (n_actions m) with
  | left Hwf, left Hs, left Ha =>
      proj1_sig (R_complete _ (vi_cauchy m Hwf (fst sa, snd sa) (in_pairs_of m _ _ Hs Ha)))
  | _, _, _ => 0
  end.

Lemma qstar_limit : forall m s a, well_formed m -> In (s, a) (pairs m) ->
  Un_cv (fun k => vi m k (s, a)) (Qstar m (s, a)).
Proof.
  intros m s a Hwf Hin. apply in_pairs in Hin as [Hs Ha]. unfold Qstar; simpl.
  destruct (well_formed_dec m) as [H|H]; [|contradiction].
  destruct (lt_dec s (n_states m)) as [Hs'|]; [|contradiction].
  destruct (lt_dec a (n_actions m)) as [Ha'|]; [|contradiction].
  exact (proj2_sig (R_complete _ (vi_cauchy m H (s, a) (in_pairs_of m s a Hs' Ha')))).
Qed.

(* A limit keeps a bound that holds from index n on. *)
Lemma cv_keeps_bound : forall u l n x b, Un_cv u l -> (forall p, Rabs (u (n + p)%nat - x) <= b) ->
  Rabs (l - x) <= b.
Proof.
  intros u l n x b Hcv Hb. destruct (Rle_dec (Rabs (l - x)) b) as [H|H]; [exact H|].
  apply Rnot_le_lt in H. exfalso.
  destruct (Hcv (Rabs (l - x) - b) ltac:(lra)) as [N HN].
  specialize (HN (n + N)%nat ltac:(lia)). specialize (Hb N). unfold R_dist in HN.
  replace (n + N)%nat with (n + N)%nat in Hb by reflexivity.
  pose proof (Rabs_triang (u (n + N)%nat - x) (l - u (n + N)%nat)) as T.
  replace (u (n + N)%nat - x + (l - u (n + N)%nat)) with (l - x) in T by ring.
  rewrite Rabs_minus_sym in HN. lra.
Qed.

(* ||Q* - q_n|| <= gamma^n d0 / (1 - gamma). *)
Lemma qstar_vi_dist : forall m n, well_formed m ->
  sup_dist _ (pairs m) (Qstar m) (vi m n) <= discount m ^ n * vi_d0 m / (1 - discount m).
Proof.
  intros m n Hwf. pose proof Hwf as (_ & Hg & _).
  apply supl_le.
  - apply div_nonneg; [apply Rmult_le_pos; [apply pow_le; lra | apply vi_d0_nonneg] | lra].
  - intros [s a] Hin. apply (cv_keeps_bound (fun k => vi m k (s, a)) _ n); [apply qstar_limit; auto|].
    intros p. eapply Rle_trans; [apply (supl_ge (pairs m) (fun i => vi m (n + p) i - vi m n i)); exact Hin|].
    apply vi_tail; exact Hwf.
Qed.

(* Q* is a fixed point of the Bellman optimality operator on S x A. *)
Theorem qstar_fixed_point : forall m, well_formed m ->
  is_fixed_point _ (pairs m) (bellman m) (Qstar m).
Proof.
  intros m Hwf sa Hin. pose proof Hwf as (_ & Hg & _). pose proof (bellman_contraction m Hwf) as Hc.
  set (x := Rabs (bellman m (Qstar m) sa - Qstar m sa)).
  set (C := vi_d0 m / (1 - discount m)).
  assert (HC : 0 <= C) by (apply div_nonneg; [apply vi_d0_nonneg | lra]).
  (* For every n: x <= 2 gamma^(n+1) C. *)
  assert (Hx : forall n, x <= 2 * (discount m ^ n * C)).
  { intros n. pose proof (qstar_vi_dist m n Hwf) as H1. pose proof (qstar_vi_dist m (S n) Hwf) as H2.
    assert (E1 : Rabs (bellman m (Qstar m) sa - bellman m (vi m n) sa) <= discount m * (discount m ^ n * C)).
    { eapply Rle_trans; [apply (supl_ge (pairs m) (fun i => bellman m (Qstar m) i - bellman m (vi m n) i)); exact Hin|].
      eapply Rle_trans; [apply Hc|]. apply Rmult_le_compat_l; [lra|].
      unfold C, Rdiv in *. rewrite <- Rmult_assoc. exact H1. }
    assert (E2 : Rabs (vi m (S n) sa - Qstar m sa) <= discount m ^ S n * C).
    { rewrite Rabs_minus_sym. eapply Rle_trans; [apply (supl_ge (pairs m) (fun i => Qstar m i - vi m (S n) i)); exact Hin|].
      unfold C, Rdiv in *. rewrite <- Rmult_assoc. exact H2. }
    change (vi m (S n) sa) with (bellman m (vi m n) sa) in E2.
    unfold x. replace (bellman m (Qstar m) sa - Qstar m sa)
      with ((bellman m (Qstar m) sa - bellman m (vi m n) sa) + (bellman m (vi m n) sa - Qstar m sa)) by ring.
    eapply Rle_trans; [apply Rabs_triang|]. simpl pow in E2.
    assert (0 <= discount m ^ n * C) by (apply Rmult_le_pos; [apply pow_le; lra | exact HC]).
    nra. }
  destruct (Req_dec x 0) as [E|E].
  - unfold x in E. destruct (Req_dec (bellman m (Qstar m) sa) (Qstar m sa)) as [E'|E']; [exact E'|].
    exfalso. apply Rminus_eq_contra in E'. apply Rabs_no_R0 in E'. contradiction.
  - exfalso. assert (Hxp : 0 < x) by (pose proof (Rabs_pos (bellman m (Qstar m) sa - Qstar m sa)); unfold x in *; lra).
    destruct (Req_dec C 0) as [HC0|HC0].
    + specialize (Hx O). rewrite HC0, Rmult_0_r, Rmult_0_r in Hx. lra.
    + assert (HCp : 0 < C) by lra.
      assert (Hy : 0 < x / (2 * C)) by (apply Rdiv_lt_0_compat; lra).
      destruct (pow_lt_1_zero (discount m) ltac:(rewrite Rabs_pos_eq; lra) _ Hy) as [N HN].
      specialize (HN N (le_n N)). rewrite Rabs_pos_eq in HN by (apply pow_le; lra).
      specialize (Hx N). apply Rmult_lt_compat_r with (r := 2 * C) in HN; [|lra].
      unfold Rdiv in HN. rewrite Rmult_assoc, Rinv_l, Rmult_1_r in HN by lra. nra.
Qed.

(* Existence and uniqueness: Q* is a fixed point, and every fixed point equals Q* on S x A. *)
Theorem qstar_exists : forall m, well_formed m ->
  is_fixed_point _ (pairs m) (bellman m) (Qstar m) /\
  forall q, is_fixed_point _ (pairs m) (bellman m) q ->
    forall s a, (s < n_states m)%nat -> (a < n_actions m)%nat -> q (s, a) = Qstar m (s, a).
Proof.
  intros m Hwf. split; [apply qstar_fixed_point; exact Hwf|].
  intros q Hq s a Hs Ha. apply (bellman_fixed_point_unique m); auto. apply qstar_fixed_point; exact Hwf.
Qed.

(* Every fixed point is Q*, as a statement about sup-norm distances. *)
Lemma qstar_unique_dist : forall m q, well_formed m -> is_fixed_point _ (pairs m) (bellman m) q ->
  forall u, sup_dist _ (pairs m) u q = sup_dist _ (pairs m) u (Qstar m).
Proof.
  intros m q Hwf Hq u. apply sup_dist_ext; [reflexivity|].
  intros [s a] Hin. apply in_pairs in Hin as [Hs Ha]. apply qstar_exists; auto.
Qed.

(* The residual bound for Q* itself: ||q - Q*|| <= ||T q - q|| / (1 - gamma). *)
Theorem qstar_residual_bound : forall m q, well_formed m ->
  sup_dist _ (pairs m) q (Qstar m) <= sup_dist _ (pairs m) (bellman m q) q / (1 - discount m).
Proof. intros m q Hwf. apply bellman_residual_bound; [exact Hwf | apply qstar_fixed_point; exact Hwf]. Qed.

(* ||Q*|| <= ||r|| / (1 - gamma). *)
Theorem qstar_norm_bound : forall m, well_formed m ->
  supl (pairs m) (Qstar m) <= supl (pairs m) (fun sa => reward m (fst sa) (snd sa)) / (1 - discount m).
Proof.
  intros m Hwf. pose proof Hwf as (HA & Hg & HP & Hsum).
  set (N := supl (pairs m) (Qstar m)). set (R0 := supl (pairs m) (fun sa => reward m (fst sa) (snd sa))).
  assert (HN : N <= R0 + discount m * N).
  { apply supl_le.
    - pose proof (supl_nonneg (pairs m) (Qstar m)). pose proof (supl_nonneg (pairs m) (fun sa => reward m (fst sa) (snd sa))).
      unfold N, R0. nra.
    - intros [s a] Hin. rewrite <- (qstar_fixed_point m Hwf (s, a) Hin). apply in_pairs in Hin as [Hs Ha].
      unfold bellman; simpl. eapply Rle_trans; [apply Rabs_triang|]. apply Rplus_le_compat.
      + apply (supl_ge (pairs m) (fun sa => reward m (fst sa) (snd sa)) (s, a)). apply in_pairs; auto.
      + rewrite Rabs_mult, Rabs_pos_eq by lra. apply Rmult_le_compat_l; [lra|].
        rewrite <- (Rmult_1_r N), <- (Hsum s a Hs Ha). apply ssum_weighted_bound.
        * intros; apply HP; auto.
        * intros s' Hs'. apply vmax_abs_le; auto. }
  apply Rmult_le_reg_r with (1 - discount m); [lra|].
  unfold Rdiv; rewrite Rmult_assoc, Rinv_l, Rmult_1_r by lra. lra.
Qed.
