(* MDP data and Q-tables as rows of integers over one denominator, the representation the
   per-pair Coq developments use: cheap to parse (no rational literal per entry) and cheap to
   evaluate with vm_compute (integer sums, no gcd per term).  [mdp_ofZ] gives the real MDP
   the data denote; the checks and computations below are proven to say what they compute
   about that real MDP: well-formedness, the exact Bellman residual of a table, the residual
   radius ||q - Q*|| <= ||T q - q|| / (1 - gamma), and the rational values of the norms and
   distances of Proposition 1. *)
From Coq Require Import Reals Lra Lia List ZArith QArith Qreals.
From TTQL Require Import Finite Residual Bellman Existence Prop1 QBellman.
Import ListNotations.
Open Scope R_scope.

(* [mkrow d [z0; z1; ...]] stands for the rationals [z0/d; z1/d; ...]. *)
Record row := mkrow { den : positive; nums : list Z }.
Definition no_row : row := mkrow 1 nil.
Definition row_at (w : row) (j : nat) : Q := Qmake (nth j (nums w) 0%Z) (den w).

Record mdpZ := {
  z_states : nat; z_actions : nat;
  z_trans : list (list row);   (* z_trans[s][a] = the row P(. | s, a) over |S| states *)
  z_reward : list row;         (* z_reward[s] = the row r(s, .) over |A| actions *)
  z_discount : Q }.

Definition trans_atZ (D : mdpZ) (s a s' : nat) : Q := row_at (nth a (nth s (z_trans D) nil) no_row) s'.
Definition reward_atZ (D : mdpZ) (s a : nat) : Q := row_at (nth s (z_reward D) no_row) a.

Definition mdp_ofZ (D : mdpZ) : mdp := Build_mdp (z_states D) (z_actions D)
  (fun s a s' => Q2R (trans_atZ D s a s')) (fun s a => Q2R (reward_atZ D s a)) (Q2R (z_discount D)).

(* A Q-table over one denominator: q(s, a) = rows[s][a] / den. *)
Record tableZ := { t_den : positive; t_rows : list (list Z) }.
Definition table_at (t : tableZ) (s a : nat) : Q := Qmake (nth a (nth s (t_rows t) nil) 0%Z) (t_den t).
Definition qfunZ (t : tableZ) : nat * nat -> R := fun sa => Q2R (table_at t (fst sa) (snd sa)).

(* --- Integer sums and maxima with the structure of ssum and amax. --- *)

Fixpoint zsumN (n : nat) (f : nat -> Z) : Z := match n with O => 0%Z | S k => (zsumN k f + f k)%Z end.
Fixpoint zmaxN (k : nat) (f : nat -> Z) : Z := match k with O => f O | S j => Z.max (zmaxN j f) (f (S j)) end.

Lemma IZR_zsumN : forall n f, IZR (zsumN n f) = ssum n (fun j => IZR (f j)).
Proof. induction n as [|n IH]; intros f; simpl; [reflexivity|]. rewrite plus_IZR, IH. reflexivity. Qed.

Lemma IZR_max : forall a b, IZR (Z.max a b) = Rmax (IZR a) (IZR b).
Proof.
  intros a b. destruct (Z.le_ge_cases a b) as [H|H].
  - rewrite Z.max_r, Rmax_right by (auto; apply IZR_le; exact H). reflexivity.
  - rewrite Z.max_l, Rmax_left by (auto; apply IZR_le; lia). reflexivity.
Qed.

Lemma IZR_zmaxN : forall k f, IZR (zmaxN k f) = amax k (fun j => IZR (f j)).
Proof. induction k as [|k IH]; intros f; simpl; [reflexivity|]. rewrite IZR_max, IH. reflexivity. Qed.

Lemma Q2R_make : forall z d, Q2R (Qmake z d) = IZR z * / IZR (Zpos d).
Proof. reflexivity. Qed.

Lemma IZR_pos_pos : forall d, 0 < IZR (Zpos d).
Proof. intros d. apply IZR_lt. lia. Qed.

(* --- Shapes and well-formedness, checked by computation. --- *)

Definition len_is {A} (n : nat) (l : list A) : bool := Nat.eqb (length l) n.

Definition prob_row_ok (nS : nat) (w : row) : bool :=
  len_is nS (nums w) && forallb (Z.leb 0) (nums w) && Z.eqb (zsumN nS (fun j => nth j (nums w) 0%Z)) (Zpos (den w)).

(* Every list has exactly the length its index set says: |S| rows of |A| rows of |S| entries
   for P, |S| rows of |A| entries for r; P's rows are non-negative and sum to 1; 1 <= |A|;
   0 <= gamma < 1. *)
Definition check_wfZ (D : mdpZ) : bool :=
  Nat.leb 1 (z_actions D) && Qle_bool 0 (z_discount D) && negb (Qle_bool 1 (z_discount D)) &&
  len_is (z_states D) (z_trans D) &&
  forallb (fun rs => len_is (z_actions D) rs && forallb (prob_row_ok (z_states D)) rs) (z_trans D) &&
  len_is (z_states D) (z_reward D) && forallb (fun w => len_is (z_actions D) (nums w)) (z_reward D).

Definition check_tableZ (nS nA : nat) (t : tableZ) : bool :=
  len_is nS (t_rows t) && forallb (len_is nA) (t_rows t).

Lemma forallb_nth' : forall {A} (f : A -> bool) l n d, forallb f l = true -> (n < length l)%nat -> f (nth n l d) = true.
Proof. intros A f l n d H Hn. rewrite forallb_forall in H. apply H, nth_In, Hn. Qed.

Lemma nth_nonneg : forall l j, forallb (Z.leb 0) l = true -> (0 <= nth j l 0)%Z.
Proof.
  induction l as [|z t IH]; intros j H; simpl in H.
  - destruct j; simpl; lia.
  - apply andb_prop in H as [H1 H2]. destruct j; simpl; [apply Z.leb_le; exact H1 | apply IH; exact H2].
Qed.

Lemma len_is_spec : forall {A} n (l : list A), len_is n l = true -> length l = n.
Proof. intros A n l H. apply Nat.eqb_eq, H. Qed.

(* What check_wfZ gives, unpacked. *)
Lemma check_wfZ_rows : forall D, check_wfZ D = true ->
  (1 <= z_actions D)%nat /\ (0 <= Q2R (z_discount D) < 1)%R /\
  length (z_trans D) = z_states D /\ length (z_reward D) = z_states D /\
  (forall s, (s < z_states D)%nat -> length (nth s (z_trans D) nil) = z_actions D /\
     forall a, (a < z_actions D)%nat -> prob_row_ok (z_states D) (nth a (nth s (z_trans D) nil) no_row) = true) /\
  (forall s, (s < z_states D)%nat -> length (nums (nth s (z_reward D) no_row)) = z_actions D).
Proof.
  intros D H. unfold check_wfZ in H. repeat rewrite andb_true_iff in H.
  destruct H as [[[[[[HA H0] Hlt1] HTlen] Ht] HRlen] Hr]. apply Nat.leb_le in HA.
  apply len_is_spec in HTlen, HRlen.
  split; [exact HA|]. split.
  { split.
    - apply Qle_bool_iff, Qle_Rle in H0. rewrite Q2R_zero in H0. exact H0.
    - apply negb_true_iff in Hlt1.
      assert (Hq : (z_discount D < 1)%Q) by (apply Qnot_le_lt; intro E; apply Qle_bool_iff in E; congruence).
      apply Qlt_Rlt in Hq. rewrite Q2R_one in Hq. exact Hq. }
  split; [exact HTlen|]. split; [exact HRlen|]. split.
  - intros s Hs. pose proof (forallb_nth' _ _ s nil Ht ltac:(lia)) as Hrow.
    apply andb_prop in Hrow as [Hl Hp]. split; [apply len_is_spec; exact Hl|].
    intros a Ha. apply forallb_nth'; [exact Hp | apply len_is_spec in Hl; lia].
  - intros s Hs. pose proof (forallb_nth' _ _ s no_row Hr ltac:(lia)) as Hw. apply len_is_spec; exact Hw.
Qed.

Theorem check_wfZ_sound : forall D, check_wfZ D = true -> well_formed (mdp_ofZ D).
Proof.
  intros D H. destruct (check_wfZ_rows D H) as (HA & Hg & _ & _ & Ht & _).
  unfold well_formed; simpl. repeat split; try apply Hg; try exact HA.
  - intros s a s' Hs Ha Hs'. destruct (Ht s Hs) as [_ Hp]. specialize (Hp a Ha).
    unfold prob_row_ok in Hp. apply andb_prop in Hp as [Hp _]. apply andb_prop in Hp as [_ Hnn].
    unfold trans_atZ, row_at. rewrite Q2R_make. apply Rmult_le_pos.
    + apply IZR_le, nth_nonneg, Hnn.
    + left; apply Rinv_0_lt_compat, IZR_pos_pos.
  - intros s a Hs Ha. destruct (Ht s Hs) as [_ Hp]. specialize (Hp a Ha).
    unfold prob_row_ok in Hp. apply andb_prop in Hp as [_ Hsum]. apply Z.eqb_eq in Hsum.
    unfold trans_atZ, row_at.
    set (w := nth a (nth s (z_trans D) nil) no_row) in *.
    rewrite (ssum_ext _ _ (fun j => / IZR (Zpos (den w)) * IZR (nth j (nums w) 0%Z)))
      by (intros; rewrite Q2R_make; ring).
    rewrite <- ssum_scale, <- IZR_zsumN, Hsum. field. apply Rgt_not_eq, IZR_pos_pos.
Qed.

(* --- The Bellman residual of a table, computed exactly. --- *)

(* V(s') * den = max_a rows[s'][a]: the table's state values, computed once. *)
Definition vnumsZ (nA : nat) (t : tableZ) : list Z :=
  map (fun qs => zmaxN (nA - 1) (fun a => nth a qs 0%Z)) (t_rows t).

(* (T q)(s, a) - q(s, a) = r(s, a) + gamma sum_s' P(s'|s,a) V(s') - q(s, a). *)
Definition backup_gapZ (D : mdpZ) (t : tableZ) (V : list Z) (s a : nat) : Q :=
  let w := nth a (nth s (z_trans D) nil) no_row in
  (reward_atZ D s a +
   z_discount D * Qmake (zsumN (z_states D) (fun j => (nth j (nums w) 0 * nth j V 0)%Z)) (den w * t_den t)%positive -
   table_at t s a)%Q.

Definition pairsN (nS nA : nat) : list (nat * nat) := list_prod (seq 0 nS) (seq 0 nA).

Definition qabs (x : Q) : Q := if Qle_bool 0 x then x else (- x)%Q.

(* max over l of |f i|, 0 for the empty list: supl in Q. *)
Fixpoint suplQ {I : Type} (l : list I) (f : I -> Q) : Q :=
  match l with nil => 0%Q | i :: t => qmax (qabs (f i)) (suplQ t f) end.

Definition residualZ (D : mdpZ) (t : tableZ) : Q :=
  let V := vnumsZ (z_actions D) t in
  suplQ (pairsN (z_states D) (z_actions D)) (fun sa => backup_gapZ D t V (fst sa) (snd sa)).

(* ||q - Q*|| <= residual / (1 - gamma). *)
Definition radiusZ (D : mdpZ) (t : tableZ) : Q := (residualZ D t / (1 - z_discount D))%Q.

Lemma Q2R_qabs : forall x, Q2R (qabs x) = Rabs (Q2R x).
Proof.
  intros x. unfold qabs. destruct (Qle_bool 0 x) eqn:E.
  - apply Qle_bool_iff, Qle_Rle in E. rewrite Q2R_zero in E. rewrite Rabs_pos_eq; auto.
  - assert (Hlt : (x < 0)%Q) by (apply Qnot_le_lt; intro H; apply Qle_bool_iff in H; congruence).
    apply Qlt_Rlt in Hlt. rewrite Q2R_zero in Hlt. rewrite Q2R_opp, Rabs_left; auto.
Qed.

Lemma Q2R_suplQ : forall {I} (l : list I) f, Q2R (suplQ l f) = supl l (fun i => Q2R (f i)).
Proof.
  induction l as [|i t IH]; intros f; simpl; [apply Q2R_zero|].
  rewrite Q2R_qmax, Q2R_qabs, IH. reflexivity.
Qed.

Lemma pairsN_pairs : forall D, pairsN (z_states D) (z_actions D) = pairs (mdp_ofZ D).
Proof. reflexivity. Qed.

Lemma vnumsZ_nth : forall nA t s, (s < length (t_rows t))%nat ->
  nth s (vnumsZ nA t) 0%Z = zmaxN (nA - 1) (fun a => nth a (nth s (t_rows t) nil) 0%Z).
Proof.
  intros nA t s Hs. unfold vnumsZ.
  rewrite (nth_indep _ 0%Z (zmaxN (nA - 1) (fun a => nth a nil 0%Z))) by (rewrite map_length; exact Hs).
  apply (map_nth (fun qs => zmaxN (nA - 1) (fun a => nth a qs 0%Z))).
Qed.

Lemma vmax_tableZ : forall D t s, (s < length (t_rows t))%nat ->
  vmax (mdp_ofZ D) (qfunZ t) s = IZR (nth s (vnumsZ (z_actions D) t) 0%Z) * / IZR (Zpos (t_den t)).
Proof.
  intros D t s Hs. rewrite vnumsZ_nth by exact Hs. rewrite IZR_zmaxN. unfold vmax, qfunZ, table_at; simpl.
  rewrite Rmult_comm, <- amax_scale by (left; apply Rinv_0_lt_compat, IZR_pos_pos).
  apply amax_ext. intros a _. rewrite Q2R_make. ring.
Qed.

Lemma check_tableZ_rows : forall nS nA t, check_tableZ nS nA t = true ->
  length (t_rows t) = nS /\ forall s, (s < nS)%nat -> length (nth s (t_rows t) nil) = nA.
Proof.
  intros nS nA t H. unfold check_tableZ in H. apply andb_prop in H as [Hl Hr].
  apply len_is_spec in Hl. split; [exact Hl|]. intros s Hs. apply len_is_spec, forallb_nth'; [exact Hr | lia].
Qed.

Lemma backup_gapZ_spec : forall D t s a, check_wfZ D = true ->
  check_tableZ (z_states D) (z_actions D) t = true -> (s < z_states D)%nat -> (a < z_actions D)%nat ->
  Q2R (backup_gapZ D t (vnumsZ (z_actions D) t) s a) =
  bellman (mdp_ofZ D) (qfunZ t) (s, a) - qfunZ t (s, a).
Proof.
  intros D t s a Hwf Ht Hs Ha. destruct (check_tableZ_rows _ _ _ Ht) as [Hlen _].
  unfold backup_gapZ, bellman. cbn [fst snd mdp_ofZ n_states trans reward discount].
  rewrite Q2R_minus, Q2R_plus, Q2R_mult. f_equal. f_equal. f_equal.
  set (w := nth a (nth s (z_trans D) nil) no_row).
  rewrite Q2R_make, IZR_zsumN, Pos2Z.inj_mul, mult_IZR, Rmult_comm, ssum_scale.
  apply ssum_ext. intros j Hj. rewrite vmax_tableZ by lia.
  unfold trans_atZ, row_at. fold w. rewrite Q2R_make, mult_IZR.
  field. split; apply Rgt_not_eq, IZR_pos_pos.
Qed.

(* The computed residual is ||T q - q|| over S x A, exactly. *)
Theorem residualZ_spec : forall D t, check_wfZ D = true -> check_tableZ (z_states D) (z_actions D) t = true ->
  Q2R (residualZ D t) = sup_dist _ (pairs (mdp_ofZ D)) (bellman (mdp_ofZ D) (qfunZ t)) (qfunZ t).
Proof.
  intros D t Hwf Ht. unfold residualZ, sup_dist. rewrite Q2R_suplQ, pairsN_pairs.
  apply supl_ext. intros [s a] Hin. apply in_pairs in Hin as [Hs Ha]. apply backup_gapZ_spec; auto.
Qed.

(* The whole certificate of one Q* enclosure: the data are well formed, the table has the
   right shape, and its residual radius is at most rho. *)
Definition qstar_within (D : mdpZ) (t : tableZ) (rho : Q) : bool :=
  check_wfZ D && check_tableZ (z_states D) (z_actions D) t && Qle_bool (radiusZ D t) rho.

(* With rho the computed radius itself only the shapes are left to check: a development
   defines rho_X := radiusZ D q_X, and the residual is computed once, when a verdict first
   needs rho_X (the VM keeps the value of a defined constant), not once more to compare it. *)
Lemma qstar_within_self : forall D t, (check_wfZ D && check_tableZ (z_states D) (z_actions D) t)%bool = true ->
  qstar_within D t (radiusZ D t) = true.
Proof. intros D t H. unfold qstar_within. rewrite H. apply Qle_bool_iff, Qle_refl. Qed.

(* ||q - Q*|| <= rho: the residual lemma with the exact residual. *)
Theorem qstar_within_sound : forall D t rho, qstar_within D t rho = true ->
  sup_dist _ (pairs (mdp_ofZ D)) (qfunZ t) (Qstar (mdp_ofZ D)) <= Q2R rho.
Proof.
  intros D t rho H. unfold qstar_within in H. apply andb_prop in H as [H Hr]. apply andb_prop in H as [Hwf Ht].
  pose proof (check_wfZ_rows D Hwf) as (_ & Hg & _).
  eapply Rle_trans; [apply qstar_residual_bound, check_wfZ_sound; exact Hwf|].
  apply Qle_bool_iff, Qle_Rle in Hr. eapply Rle_trans; [|exact Hr]. right.
  unfold radiusZ. rewrite Q2R_div.
  - rewrite Q2R_minus, Q2R_one, residualZ_spec by auto. reflexivity.
  - intro E. apply Qeq_eqR in E. rewrite Q2R_minus, Q2R_one, Q2R_zero in E. simpl in Hg. lra.
Qed.

(* With rho = 0 the table is Q* itself on S x A. *)
Corollary qstar_exactZ : forall D t, qstar_within D t 0 = true ->
  forall s a, (s < z_states D)%nat -> (a < z_actions D)%nat -> Qstar (mdp_ofZ D) (s, a) = qfunZ t (s, a).
Proof.
  intros D t H s a Hs Ha. pose proof (qstar_within_sound D t 0 H) as Hd. rewrite Q2R_zero in Hd.
  pose proof (supl_zero (pairs (mdp_ofZ D)) (fun i => qfunZ t i - Qstar (mdp_ofZ D) i) Hd (s, a)) as E.
  simpl in E. symmetry. apply Rminus_diag_uniq, E. apply in_pairs; auto.
Qed.

(* --- The same MDP as QBellman's rational lists: what a test compares against the JSON. --- *)

Definition agrees_with (A : mdpZ) (B : mdpQ) : bool :=
  Nat.eqb (z_states A) (q_states B) && Nat.eqb (z_actions A) (q_actions B) &&
  Qeq_bool (z_discount A) (q_discount B) &&
  forall_lt (z_states A) (fun s => forall_lt (z_actions A) (fun a =>
    Qeq_bool (reward_atZ A s a) (get2 (q_reward B) s a) &&
    forall_lt (z_states A) (fun s' => Qeq_bool (trans_atZ A s a s') (trans_at B s a s')))).
