(* Exact Q* certificates checked by computation: a finite MDP and a Q-table with rational
   entries, a boolean check evaluated by vm_compute, and the bridge from that check to the
   real Bellman operator of Bellman.v, so that Q is the unique real fixed point. *)
From Coq Require Import Reals Lra Lia List QArith Qreals.
From TTQL Require Import Finite Residual Bellman.
Import ListNotations.

Record mdpQ := {
  q_states : nat; q_actions : nat;
  q_trans : list (list (list Q));   (* q_trans[s][a][s'] = P(s' | s, a) *)
  q_reward : list (list Q);         (* q_reward[s][a] = r(s, a) *)
  q_discount : Q }.

Definition get2 (t : list (list Q)) (i j : nat) : Q := nth j (nth i t nil) 0%Q.
Definition trans_at (m : mdpQ) (s a s' : nat) : Q := nth s' (nth a (nth s (q_trans m) nil) nil) 0%Q.

(* Sums are reduced at every step (Qred): unreduced denominators grow with each term and
   make vm_compute slow on 10-state MDPs. *)
Fixpoint ssumQ (n : nat) (f : nat -> Q) : Q :=
  match n with O => 0%Q | S k => Qred (ssumQ k f + Qred (f k))%Q end.
Definition qmax (x y : Q) : Q := if Qle_bool x y then y else x.
Fixpoint amaxQ (k : nat) (f : nat -> Q) : Q :=
  match k with O => f O | S j => qmax (amaxQ j f) (f (S j)) end.

Definition bellmanQ (m : mdpQ) (q : list (list Q)) (s a : nat) : Q :=
  (get2 (q_reward m) s a + q_discount m *
   ssumQ (q_states m) (fun s' => trans_at m s a s' * amaxQ (q_actions m - 1) (fun a' => get2 q s' a')))%Q.

Definition forall_lt (n : nat) (f : nat -> bool) : bool := forallb f (seq 0 n).

Definition has_length {A} (n : nat) (l : list A) : bool := Nat.eqb (length l) n.

(* Every list has the length its index set says: |S| rows of |A| rows of |S| entries for P,
   |S| rows of |A| entries for r.  Without it an extra column would be silently ignored. *)
Definition check_shapes (m : mdpQ) : bool :=
  has_length (q_states m) (q_trans m) &&
  forallb (fun rows => has_length (q_actions m) rows && forallb (has_length (q_states m)) rows) (q_trans m) &&
  has_length (q_states m) (q_reward m) && forallb (has_length (q_actions m)) (q_reward m).

Definition check_values (m : mdpQ) : bool :=
  Nat.leb 1 (q_actions m) && Qle_bool 0 (q_discount m) && negb (Qle_bool 1 (q_discount m)) &&
  forall_lt (q_states m) (fun s => forall_lt (q_actions m) (fun a =>
    forall_lt (q_states m) (fun s' => Qle_bool 0 (trans_at m s a s')) &&
    Qeq_bool (ssumQ (q_states m) (trans_at m s a)) 1)).

Definition check_well_formed (m : mdpQ) : bool := check_values m && check_shapes m.

Definition check_bellman_fixed (m : mdpQ) (q : list (list Q)) : bool :=
  has_length (q_states m) q && forallb (has_length (q_actions m)) q &&
  forall_lt (q_states m) (fun s => forall_lt (q_actions m) (fun a =>
    Qeq_bool (bellmanQ m q s a) (get2 q s a))).

(* The real MDP and Q-function that the rational data denote. *)
Definition mdp_of (m : mdpQ) : mdp := {|
  n_states := q_states m; n_actions := q_actions m;
  trans := fun s a s' => Q2R (trans_at m s a s');
  reward := fun s a => Q2R (get2 (q_reward m) s a);
  discount := Q2R (q_discount m) |}.
Definition qfun (q : list (list Q)) : nat * nat -> R := fun sa => Q2R (get2 q (fst sa) (snd sa)).

Lemma forall_lt_spec : forall n f, forall_lt n f = true -> forall i, (i < n)%nat -> f i = true.
Proof. intros n f H i Hi. unfold forall_lt in H. rewrite forallb_forall in H. apply H, in_seq. lia. Qed.

Lemma Q2R_zero : Q2R 0 = 0%R.
Proof. unfold Q2R; simpl; ring. Qed.

Lemma Q2R_one : Q2R 1 = 1%R.
Proof. unfold Q2R; simpl; field. Qed.

Lemma Q2R_ssum : forall n f, Q2R (ssumQ n f) = ssum n (fun j => Q2R (f j)).
Proof.
  induction n as [|n IH]; intros f; cbn [ssumQ ssum]; [apply Q2R_zero|].
  rewrite (Qeq_eqR _ _ (Qred_correct _)), Q2R_plus, (Qeq_eqR _ _ (Qred_correct _)), IH. reflexivity.
Qed.

Lemma Q2R_qmax : forall x y, Q2R (qmax x y) = Rmax (Q2R x) (Q2R y).
Proof.
  intros x y. unfold qmax. destruct (Qle_bool x y) eqn:E.
  - apply Qle_bool_iff, Qle_Rle in E. rewrite Rmax_right; auto.
  - assert (Hlt : (y < x)%Q) by (apply Qnot_le_lt; intro H; apply Qle_bool_iff in H; congruence).
    apply Qlt_Rlt in Hlt. rewrite Rmax_left; [reflexivity | lra].
Qed.

Lemma Q2R_amax : forall k f, Q2R (amaxQ k f) = amax k (fun j => Q2R (f j)).
Proof. induction k as [|k IH]; intros f; simpl; [reflexivity | rewrite Q2R_qmax, IH; reflexivity]. Qed.

Lemma Q2R_bellman : forall m q s a, Q2R (bellmanQ m q s a) = bellman (mdp_of m) (qfun q) (s, a).
Proof.
  intros m q s a. unfold bellmanQ, bellman, vmax, qfun; simpl.
  rewrite Q2R_plus, Q2R_mult, Q2R_ssum. f_equal. f_equal.
  apply ssum_ext. intros j _. rewrite Q2R_mult, Q2R_amax. reflexivity.
Qed.

Theorem check_well_formed_sound : forall m, check_well_formed m = true -> well_formed (mdp_of m).
Proof.
  intros m H. unfold check_well_formed, check_values in H. apply andb_prop in H as [H _].
  apply andb_prop in H as [H Hrows]. apply andb_prop in H as [H Hlt1].
  apply andb_prop in H as [HA H0].
  unfold well_formed; simpl. repeat split.
  - apply Nat.leb_le; exact HA.
  - apply Qle_bool_iff, Qle_Rle in H0. rewrite Q2R_zero in H0; exact H0.
  - apply negb_true_iff in Hlt1.
    assert (Hlt : (q_discount m < 1)%Q) by (apply Qnot_le_lt; intro E; apply Qle_bool_iff in E; congruence).
    apply Qlt_Rlt in Hlt. rewrite Q2R_one in Hlt; exact Hlt.
  - intros s a s' Hs Ha Hs'.
    pose proof (forall_lt_spec _ _ (forall_lt_spec _ _ Hrows s Hs) a Ha) as Hsa.
    apply andb_prop in Hsa as [Hnn _].
    pose proof (forall_lt_spec _ _ Hnn s' Hs') as Hp. apply Qle_bool_iff, Qle_Rle in Hp.
    rewrite Q2R_zero in Hp; exact Hp.
  - intros s a Hs Ha.
    pose proof (forall_lt_spec _ _ (forall_lt_spec _ _ Hrows s Hs) a Ha) as Hsa.
    apply andb_prop in Hsa as [_ Hsum]. apply Qeq_bool_iff, Qeq_eqR in Hsum.
    rewrite Q2R_ssum, Q2R_one in Hsum. exact Hsum.
Qed.

Theorem check_bellman_fixed_sound : forall m q, check_bellman_fixed m q = true ->
  is_fixed_point _ (pairs (mdp_of m)) (bellman (mdp_of m)) (qfun q).
Proof.
  intros m q H [s a] Hin. apply in_pairs in Hin as [Hs Ha]. simpl in Hs, Ha.
  unfold check_bellman_fixed in H. apply andb_prop in H as [_ H].
  pose proof (forall_lt_spec _ _ (forall_lt_spec _ _ H s Hs) a Ha) as E.
  apply Qeq_bool_iff, Qeq_eqR in E. rewrite Q2R_bellman in E. exact E.
Qed.

(* What an exact qstar certificate concludes: q solves the Bellman optimality equations of the
   real MDP exactly, and every real fixed point equals q, so q is Q*. *)
Theorem qstar_certified : forall m q,
  check_well_formed m = true -> check_bellman_fixed m q = true ->
  is_fixed_point _ (pairs (mdp_of m)) (bellman (mdp_of m)) (qfun q) /\
  forall q', is_fixed_point _ (pairs (mdp_of m)) (bellman (mdp_of m)) q' ->
    forall s a, (s < q_states m)%nat -> (a < q_actions m)%nat -> q' (s, a) = qfun q (s, a).
Proof.
  intros m q Hwf Hfix. pose proof (check_well_formed_sound m Hwf) as Hw.
  pose proof (check_bellman_fixed_sound m q Hfix) as Hq. split; [exact Hq|].
  intros q' Hq' s a Hs Ha. apply (bellman_fixed_point_unique (mdp_of m)); auto.
Qed.
