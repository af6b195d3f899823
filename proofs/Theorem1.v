(* Theorem 1, its deterministic part: the proof's recursion for E_n = MNE(Q_n), unrolled.
   The recursion (proof of Theorem 1): for n >= 1 and every (s, a),
     Q_(n+1)(s,a) = n/(n+1) Q_n(s,a) + 1/(n+1) (r(s,a) + gamma max_a' Q'_n(s'_n, a'))
   with s'_n = next n (s, a) the sampled next state and Q'_n the target.  The noise is the
   paper's x(s'_n) - E_s' x(s') with x(s') = gamma max_a' Q*(s', a').  If
   MNE(Q'_n) <= beta_n E_n with beta_n >= 0 (the paper asks 0 <= beta_n <= 1; the upper
   bound is not needed), then with c_i = gamma beta_i
     E_n <= alpha_n E_1 + sum_{k=0}^{n-2} w_k ||noise_(n-1-k)||,
   alpha_n and w_k as defined in RatesDefs.v.  Only the probabilistic step (Hoeffding, which
   the project's audit found to need the range (b - a)^2 and a union bound) is left out. *)
From Coq Require Import Reals Lra Lia List.
From TTQL Require Import Finite Residual Bellman Existence MneMnbe RatesDefs.
Open Scope R_scope.

(* The sampling noise at step j: gamma max Q*(s'_j) - gamma E_s' max Q*(s'). *)
Definition noise (m : mdp) (next : nat -> nat * nat -> nat) (j : nat) (sa : nat * nat) : R :=
  discount m * vmax m (Qstar m) (next j sa) -
  discount m * ssum (n_states m) (fun s' => trans m (fst sa) (snd sa) s' * vmax m (Qstar m) s').

(* One TTQL update with step size 1/(j+1). *)
Definition ttql_update (m : mdp) (j : nat) (q target : nat * nat -> R) (next : nat * nat -> nat) : nat * nat -> R :=
  fun sa => INR j / INR (S j) * q sa + / INR (S j) * (reward m (fst sa) (snd sa) + discount m * vmax m target (next sa)).

Lemma vmax_diff : forall m u v s, (1 <= n_actions m)%nat -> (s < n_states m)%nat ->
  Rabs (vmax m u s - vmax m v s) <= supl (pairs m) (fun sa => u sa - v sa).
Proof.
  intros m u v s HA Hs. unfold vmax. apply amax_diff_le. intros a Ha.
  apply (supl_ge (pairs m) (fun sa => u sa - v sa) (s, a)). apply in_pairs. lia.
Qed.

(* One step: E_(j+1) <= (j + c_j)/(j+1) E_j + ||noise_j|| / (j+1). *)
Lemma ttql_one_step : forall m j q target next beta, well_formed m -> (1 <= j)%nat ->
  (forall sa, In sa (pairs m) -> (next sa < n_states m)%nat) -> 0 <= beta ->
  mne m (Qstar m) target <= beta * mne m (Qstar m) q ->
  mne m (Qstar m) (ttql_update m j q target next) <=
    (INR j + discount m * beta) / INR (S j) * mne m (Qstar m) q +
    supl (pairs m) (noise m (fun _ => next) j) / INR (S j).
Proof.
  intros m j q target next beta Hwf Hj Hnext Hb Hbeta. pose proof Hwf as (HA & Hg & _).
  assert (HJ : 0 < INR j) by (apply lt_0_INR; lia). assert (HS : 0 < INR (S j)) by (apply lt_0_INR; lia).
  rewrite S_INR in *.
  set (E := mne m (Qstar m) q). set (X := supl (pairs m) (noise m (fun _ => next) j)).
  assert (HE : 0 <= E) by apply supl_nonneg. assert (HX : 0 <= X) by apply supl_nonneg.
  apply supl_le.
  - assert (0 <= discount m * beta) by (apply Rmult_le_pos; lra).
    assert (0 <= (INR j + discount m * beta) / (INR j + 1)) by (apply div_nonneg; lra).
    assert (0 <= X / (INR j + 1)) by (apply div_nonneg; lra). nra.
  - intros [s a] Hin. pose proof (Hnext (s, a) Hin) as Hs'. pose proof Hin as Hin'. apply in_pairs in Hin' as [Hs Ha].
    rewrite <- (qstar_fixed_point m Hwf (s, a) Hin) at 1. unfold ttql_update, bellman. simpl fst; simpl snd. rewrite S_INR.
    set (V := vmax m (Qstar m)). set (Pv := ssum (n_states m) (fun s' => trans m s a s' * V s')).
    set (qs := Qstar m (s, a)).
    assert (Hq : Rabs (q (s, a) - qs) <= E) by (apply (supl_ge (pairs m) (fun sa => q sa - Qstar m sa)); exact Hin).
    assert (Ht : Rabs (vmax m target (next (s, a)) - V (next (s, a))) <= beta * E).
    { eapply Rle_trans; [apply vmax_diff; assumption|]. exact Hbeta. }
    assert (Hn : Rabs (noise m (fun _ => next) j (s, a)) <= X) by (apply (supl_ge (pairs m) (noise m (fun _ => next) j)); exact Hin).
    unfold noise in Hn. simpl fst in Hn; simpl snd in Hn. fold V in Hn. fold Pv in Hn.
    (* the error splits as j/(j+1) times the old error plus 1/(j+1) times (gamma times the target gap, plus the noise) *)
    replace (INR j / (INR j + 1) * q (s, a) + / (INR j + 1) * (reward m s a + discount m * vmax m target (next (s, a))) -
             (reward m s a + discount m * Pv))
      with (INR j / (INR j + 1) * (q (s, a) - qs) +
            / (INR j + 1) * (discount m * (vmax m target (next (s, a)) - V (next (s, a))) +
                             (discount m * V (next (s, a)) - discount m * Pv)))
      by (unfold qs; rewrite <- (qstar_fixed_point m Hwf (s, a) Hin); unfold bellman; simpl; fold V; fold Pv; field; lra).
    eapply Rle_trans; [apply Rabs_triang|]. rewrite !Rabs_mult.
    rewrite (Rabs_pos_eq (INR j / (INR j + 1))) by (apply div_nonneg; lra).
    rewrite (Rabs_pos_eq (/ (INR j + 1))) by (left; apply Rinv_0_lt_compat; lra).
    assert (Hsum : Rabs (discount m * (vmax m target (next (s, a)) - V (next (s, a))) +
                         (discount m * V (next (s, a)) - discount m * Pv)) <= discount m * beta * E + X).
    { eapply Rle_trans; [apply Rabs_triang|]. rewrite Rabs_mult, (Rabs_pos_eq (discount m)) by lra.
      apply Rplus_le_compat; [rewrite Rmult_assoc; apply Rmult_le_compat_l; lra | exact Hn]. }
    apply Rle_trans with (INR j / (INR j + 1) * E + / (INR j + 1) * (discount m * beta * E + X)).
    + apply Rplus_le_compat; apply Rmult_le_compat_l; try assumption.
      * apply div_nonneg; lra.
      * left; apply Rinv_0_lt_compat; lra.
    + right. field. lra.
Qed.

(* The product identities behind the unrolling. *)
Lemma alpha_succ : forall c p, alpha c (S (S p)) = alpha c (S p) * (INR (S p) + c (S p)) / INR (S (S p)).
Proof.
  intros c p. unfold alpha. replace (S (S p) - 1)%nat with (S p) by lia. replace (S p - 1)%nat with p by lia.
  change (prod_range (fun i => INR i + c i) 1 (S p)) with (prod_range (fun i => INR i + c i) 1 p * (INR (1 + p) + c (1 + p)%nat)).
  change (prod_range INR 2 (S p)) with (prod_range INR 2 p * INR (2 + p)).
  replace (1 + p)%nat with (S p) by lia. replace (2 + p)%nat with (S (S p)) by lia.
  assert (0 < prod_range INR 2 p) by (apply prod_range_pos; intros; apply lt_0_INR; lia).
  assert (0 < INR (S (S p))) by (apply lt_0_INR; lia). field. lra.
Qed.

Lemma w_succ : forall c p k, (k <= p)%nat ->
  w c (S (S p)) (S k) = w c (S p) k * (INR (S p) + c (S p)) / INR (S (S p)).
Proof.
  intros c p k Hk. unfold w. replace (S (S p) - S k)%nat with (S p - k)%nat by lia. set (m := (S p - k)%nat).
  change (prod_range (fun i => INR i + c i) m (S k)) with (prod_range (fun i => INR i + c i) m k * (INR (m + k) + c (m + k)%nat)).
  change (prod_range INR m (S (S k))) with (prod_range INR m (S k) * INR (m + S k)).
  replace (m + k)%nat with (S p) by (unfold m; lia). replace (m + S k)%nat with (S (S p)) by (unfold m; lia).
  assert (0 < prod_range INR m (S k)) by (apply prod_range_pos; intros; apply lt_0_INR; unfold m; lia).
  assert (0 < INR (S (S p))) by (apply lt_0_INR; lia). field. lra.
Qed.

Lemma w_zero : forall c n, w c (S n) 0 = / INR (S n).
Proof. intros c n. unfold w. rewrite Nat.sub_0_r. cbn [prod_range]. rewrite Nat.add_0_r. field. apply not_0_INR. lia. Qed.

(* Theorem 1, deterministic step: for every n >= 1,
   E_n <= alpha_n E_1 + sum_{k=0}^{n-2} w_k ||noise_(n-1-k)||. *)
Theorem thm1_unrolled : forall (m : mdp) (Q Qt : nat -> nat * nat -> R) (next : nat -> nat * nat -> nat) (beta : nat -> R),
  well_formed m ->
  (forall j sa, In sa (pairs m) -> (next j sa < n_states m)%nat) ->
  (forall j, (1 <= j)%nat -> forall sa, In sa (pairs m) -> Q (S j) sa = ttql_update m j (Q j) (Qt j) (next j) sa) ->
  (forall j, (1 <= j)%nat -> 0 <= beta j /\ mne m (Qstar m) (Qt j) <= beta j * mne m (Qstar m) (Q j)) ->
  forall n, (1 <= n)%nat ->
    mne m (Qstar m) (Q n) <=
    alpha (fun i => discount m * beta i) n * mne m (Qstar m) (Q 1%nat) +
    ssum (n - 1) (fun k => w (fun i => discount m * beta i) n k * supl (pairs m) (noise m next (n - 1 - k))).
Proof.
  intros m Q Qt next beta Hwf Hnext HQ Hbeta n Hn. pose proof Hwf as (_ & Hg & _).
  set (c := fun i => discount m * beta i). set (E := fun j => mne m (Qstar m) (Q j)).
  set (N := fun j => supl (pairs m) (noise m next j)).
  (* The recursion, from ttql_one_step. *)
  assert (Hrec : forall j, (1 <= j)%nat -> E (S j) <= (INR j + c j) / INR (S j) * E j + N j / INR (S j)).
  { intros j Hj. unfold E, mne at 1. rewrite (supl_ext (pairs m) _ (fun sa => ttql_update m j (Q j) (Qt j) (next j) sa - Qstar m sa))
      by (intros sa Hsa; rewrite HQ by assumption; reflexivity).
    destruct (Hbeta j Hj) as [Hb0 Hb]. apply (ttql_one_step m j (Q j) (Qt j) (next j) (beta j)); auto. }
  destruct n as [|p]; [lia|]. replace (S p - 1)%nat with p by lia. clear Hn.
  induction p as [|p IH].
  - rewrite alpha_1. simpl. fold (E 1%nat). lra.
  - rewrite ssum_first. replace (S p - 0)%nat with (S p) by lia. rewrite w_zero.
    rewrite (ssum_ext _ _ (fun k => w c (S p) k * (INR (S p) + c (S p)) / INR (S (S p)) * N (p - k)%nat)).
    2:{ intros k Hk. rewrite w_succ by lia. reflexivity. }
    rewrite alpha_succ. fold (E (S (S p))) (E 1%nat). fold c in IH. fold N in IH.
    assert (Hrho : 0 <= (INR (S p) + c (S p)) / INR (S (S p))).
    { apply div_nonneg; [|apply lt_0_INR; lia]. pose proof (pos_INR (S p)). unfold c.
      pose proof (proj1 (Hbeta (S p) ltac:(lia))). pose proof (Rmult_le_pos _ _ (proj1 Hg) H0). lra. }
    eapply Rle_trans; [apply Hrec; lia|].
    rewrite (ssum_ext _ _ (fun k => (INR (S p) + c (S p)) / INR (S (S p)) * (w c (S p) k * N (p - k)%nat)))
      by (intros; unfold Rdiv; ring).
    rewrite <- ssum_scale.
    apply Rle_trans with ((INR (S p) + c (S p)) / INR (S (S p)) * (alpha c (S p) * E 1%nat + ssum p (fun k => w c (S p) k * N (p - k)%nat)) +
                          N (S p) / INR (S (S p))).
    + apply Rplus_le_compat_r. apply Rmult_le_compat_l; [exact Hrho | exact IH].
    + right. unfold N, Rdiv. ring.
Qed.
