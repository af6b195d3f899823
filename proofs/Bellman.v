(* The Bellman optimality operator of a finite discounted MDP is a gamma-contraction in the
   sup norm; hence the residual bound for it and the uniqueness of Q*. *)
From Coq Require Import Reals Lra List Lia.
From TTQL Require Import Finite Residual.
Import ListNotations.
Open Scope R_scope.

Record mdp := {
  n_states : nat; n_actions : nat;
  trans : nat -> nat -> nat -> R;   (* trans s a s' = P(s' | s, a) *)
  reward : nat -> nat -> R;
  discount : R }.

Definition well_formed (m : mdp) : Prop :=
  (1 <= n_actions m)%nat /\ 0 <= discount m < 1 /\
  (forall s a s', (s < n_states m)%nat -> (a < n_actions m)%nat -> (s' < n_states m)%nat ->
     0 <= trans m s a s') /\
  (forall s a, (s < n_states m)%nat -> (a < n_actions m)%nat ->
     ssum (n_states m) (trans m s a) = 1).

(* All (s, a) with s < |S| and a < |A|. *)
Definition pairs (m : mdp) : list (nat * nat) :=
  list_prod (seq 0 (n_states m)) (seq 0 (n_actions m)).

Lemma in_pairs : forall m s a, In (s, a) (pairs m) <-> (s < n_states m)%nat /\ (a < n_actions m)%nat.
Proof. intros m s a; unfold pairs; rewrite in_prod_iff, !in_seq; lia. Qed.

Definition vmax (m : mdp) (q : nat * nat -> R) (s : nat) : R :=
  amax (n_actions m - 1) (fun a => q (s, a)).

(* (T q)(s,a) = r(s,a) + gamma * sum_s' P(s'|s,a) max_a' q(s',a'). *)
Definition bellman (m : mdp) (q : nat * nat -> R) (sa : nat * nat) : R :=
  reward m (fst sa) (snd sa) +
  discount m * ssum (n_states m) (fun s' => trans m (fst sa) (snd sa) s' * vmax m q s').

Theorem bellman_contraction : forall m, well_formed m ->
  is_contraction _ (pairs m) (bellman m) (discount m).
Proof.
  intros m (HA & Hg & HP & Hsum) u v. unfold sup_dist.
  set (D := supl (pairs m) (fun i => u i - v i)).
  apply supl_le.
  - pose proof (supl_nonneg (pairs m) (fun i => u i - v i)). unfold D. nra.
  - intros [s a] Hin. apply in_pairs in Hin as [Hs Ha]. unfold bellman; simpl.
    replace (reward m s a + discount m * ssum (n_states m) (fun s' => trans m s a s' * vmax m u s') -
            (reward m s a + discount m * ssum (n_states m) (fun s' => trans m s a s' * vmax m v s')))
      with (discount m * ssum (n_states m) (fun s' => trans m s a s' * (vmax m u s' - vmax m v s')))
      by (rewrite <- (ssum_ext _ (fun s' => trans m s a s' * vmax m u s' - trans m s a s' * vmax m v s'))
            by (intros; ring);
          rewrite <- ssum_minus; ring).
    rewrite Rabs_mult, (Rabs_pos_eq (discount m)) by lra.
    apply Rmult_le_compat_l; [lra|].
    rewrite <- (Rmult_1_r D), <- (Hsum s a Hs Ha).
    apply ssum_weighted_bound.
    + intros s' Hs'; apply HP; auto.
    + intros s' Hs'. unfold vmax. apply amax_diff_le. intros a' Ha'.
      apply (supl_ge (pairs m) (fun i => u i - v i) (s', a')). apply in_pairs; lia.
Qed.

(* Enclosure certificates: ||q - Q*|| <= ||T q - q|| / (1 - gamma). *)
Theorem bellman_residual_bound : forall m q qstar, well_formed m ->
  is_fixed_point _ (pairs m) (bellman m) qstar ->
  sup_dist _ (pairs m) q qstar <= sup_dist _ (pairs m) (bellman m q) q / (1 - discount m).
Proof.
  intros m q qs Hwf Hfix. apply residual_bound; [apply Hwf | apply bellman_contraction, Hwf | exact Hfix].
Qed.

(* Exact certificates: a q with T q = q on every (s, a) is the only such function. *)
Theorem bellman_fixed_point_unique : forall m q1 q2, well_formed m ->
  is_fixed_point _ (pairs m) (bellman m) q1 -> is_fixed_point _ (pairs m) (bellman m) q2 ->
  forall s a, (s < n_states m)%nat -> (a < n_actions m)%nat -> q1 (s, a) = q2 (s, a).
Proof.
  intros m q1 q2 Hwf H1 H2 s a Hs Ha.
  apply (fixed_point_unique _ (pairs m) (bellman m) (discount m)); try assumption.
  - apply Hwf.
  - apply bellman_contraction, Hwf.
  - apply in_pairs; auto.
Qed.
