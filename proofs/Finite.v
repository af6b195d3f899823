(* Finite sums, maxima and sup norms over R, the vocabulary of every other file. *)
From Coq Require Import Reals Lra Lia List.
Import ListNotations.
Open Scope R_scope.

(* ssum n f = f 0 + ... + f (n-1). *)
Fixpoint ssum (n : nat) (f : nat -> R) : R :=
  match n with O => 0 | S k => ssum k f + f k end.

(* amax k f = max (f 0, ..., f k): a maximum over k+1 >= 1 values. *)
Fixpoint amax (k : nat) (f : nat -> R) : R :=
  match k with O => f O | S j => Rmax (amax j f) (f (S j)) end.

(* supl l v = max over the finite index list l of |v i| (0 for the empty list). *)
Fixpoint supl {I : Type} (l : list I) (v : I -> R) : R :=
  match l with nil => 0 | i :: t => Rmax (Rabs (v i)) (supl t v) end.

Lemma abs_le_iff : forall x d, Rabs x <= d <-> - d <= x <= d.
Proof. intros x d; unfold Rabs; destruct (Rcase_abs x); split; intros; lra. Qed.

Lemma supl_nonneg : forall {I} (l : list I) v, 0 <= supl l v.
Proof.
  induction l as [|i t IH]; intros v; simpl; [lra|].
  apply Rle_trans with (supl t v); [apply IH | apply Rmax_r].
Qed.

Lemma supl_ge : forall {I} (l : list I) v i, In i l -> Rabs (v i) <= supl l v.
Proof.
  induction l as [|j t IH]; intros v i Hi; simpl in *; [contradiction|].
  destruct Hi as [<-|Hi]; [apply Rmax_l|].
  apply Rle_trans with (supl t v); [apply IH; exact Hi | apply Rmax_r].
Qed.

Lemma supl_le : forall {I} (l : list I) v d,
  0 <= d -> (forall i, In i l -> Rabs (v i) <= d) -> supl l v <= d.
Proof.
  induction l as [|j t IH]; intros v d Hd H; simpl; [lra|].
  apply Rmax_lub; [apply H; left; reflexivity|].
  apply IH; [exact Hd|]. intros i Hi; apply H; right; exact Hi.
Qed.

Lemma supl_zero : forall {I} (l : list I) v, supl l v <= 0 -> forall i, In i l -> v i = 0.
Proof.
  intros I l v H i Hi. pose proof (supl_ge l v i Hi). pose proof (Rabs_pos (v i)).
  destruct (Req_dec (v i) 0) as [E|E]; [exact E|].
  pose proof (Rabs_pos_lt (v i) E). lra.
Qed.

Lemma ssum_minus : forall n f g, ssum n f - ssum n g = ssum n (fun j => f j - g j).
Proof. induction n as [|n IH]; intros f g; simpl; [lra|]. rewrite <- IH; ring. Qed.

Lemma ssum_scale : forall n f c, c * ssum n f = ssum n (fun j => c * f j).
Proof. induction n as [|n IH]; intros f c; simpl; [ring|]. rewrite <- IH; ring. Qed.

Lemma ssum_ext : forall n f g, (forall j, (j < n)%nat -> f j = g j) -> ssum n f = ssum n g.
Proof.
  induction n as [|n IH]; intros f g H; simpl; [reflexivity|].
  rewrite (IH f g); [rewrite (H n); [reflexivity | auto]|]. intros j Hj; apply H; auto.
Qed.

(* A convex combination of values bounded by d is bounded by d times the total weight. *)
Lemma ssum_weighted_bound : forall n p x d,
  (forall j, (j < n)%nat -> 0 <= p j) -> (forall j, (j < n)%nat -> Rabs (x j) <= d) ->
  Rabs (ssum n (fun j => p j * x j)) <= d * ssum n p.
Proof.
  induction n as [|n IH]; intros p x d Hp Hx; simpl.
  - rewrite Rabs_R0; lra.
  - eapply Rle_trans; [apply Rabs_triang|].
    rewrite Rabs_mult, (Rabs_pos_eq (p n)) by (apply Hp; auto).
    assert (Rabs (ssum n (fun j => p j * x j)) <= d * ssum n p) by
      (apply IH; intros; [apply Hp | apply Hx]; auto).
    assert (p n * Rabs (x n) <= p n * d) by
      (apply Rmult_le_compat_l; [apply Hp; auto | apply Hx; auto]).
    lra.
Qed.

Lemma Rmax_diff_le : forall a b c e d,
  Rabs (a - c) <= d -> Rabs (b - e) <= d -> Rabs (Rmax a b - Rmax c e) <= d.
Proof.
  intros a b c e d H1 H2. apply abs_le_iff in H1, H2. apply abs_le_iff.
  unfold Rmax; destruct (Rle_dec a b), (Rle_dec c e); lra.
Qed.

Lemma amax_diff_le : forall k f g d,
  (forall j, (j <= k)%nat -> Rabs (f j - g j) <= d) -> Rabs (amax k f - amax k g) <= d.
Proof.
  induction k as [|k IH]; intros f g d H; simpl; [apply H; auto|].
  apply Rmax_diff_le; [apply IH; intros; apply H; auto | apply H; auto].
Qed.

(* Non-strict monotonicity of ln and exp, which the standard library states only strictly. *)
Lemma ln_le : forall x y, 0 < x -> x <= y -> ln x <= ln y.
Proof. intros x y Hx [H|H]; [left; apply ln_increasing; auto | subst; lra]. Qed.

Lemma exp_le : forall x y, x <= y -> exp x <= exp y.
Proof. intros x y [H|H]; [left; apply exp_increasing; auto | subst; lra]. Qed.

Lemma div_nonneg : forall a b, 0 <= a -> 0 < b -> 0 <= a / b.
Proof. intros a b Ha Hb. unfold Rdiv. apply Rmult_le_pos; [exact Ha | left; apply Rinv_0_lt_compat; exact Hb]. Qed.

(* 1/2 < ln 2 <= 1, from e <= 3 < 4 and 2 <= e, without floating-point tactics. *)
Lemma ln2_bounds : / 2 < ln 2 <= 1.
Proof.
  split.
  - rewrite <- (ln_exp (/ 2)). apply ln_increasing; [apply exp_pos|].
    assert (Hsq : exp (/ 2) * exp (/ 2) = exp 1) by (rewrite <- exp_plus; f_equal; field).
    pose proof exp_le_3. pose proof (exp_pos (/ 2)). nra.
  - rewrite <- (ln_exp 1). apply ln_le; [lra|]. pose proof (exp_ineq1_le 1). lra.
Qed.

Lemma supl_ext : forall {I} (l : list I) u v, (forall i, In i l -> u i = v i) -> supl l u = supl l v.
Proof.
  induction l as [|i t IH]; intros u v H; simpl; [reflexivity|].
  rewrite (H i) by (left; reflexivity). rewrite (IH u v); [reflexivity|]. intros j Hj; apply H; right; exact Hj.
Qed.

(* max (c f 0, ..., c f k) = c max (f 0, ..., f k) for c >= 0. *)
Lemma amax_scale : forall k f c, 0 <= c -> amax k (fun j => c * f j) = c * amax k f.
Proof. induction k as [|k IH]; intros f c Hc; simpl; [reflexivity|]. rewrite IH by exact Hc. apply RmaxRmult; exact Hc. Qed.

Lemma amax_ext : forall k f g, (forall j, (j <= k)%nat -> f j = g j) -> amax k f = amax k g.
Proof.
  induction k as [|k IH]; intros f g H; simpl; [apply H; auto|].
  rewrite (IH f g) by (intros; apply H; auto). rewrite (H (S k)) by auto. reflexivity.
Qed.

Lemma supl_app_one : forall {I} (l : list I) x v, supl (l ++ [x]) v = Rmax (supl l v) (Rabs (v x)).
Proof.
  induction l as [|i t IH]; intros x v; simpl.
  - rewrite Rmax_left, Rmax_right by (apply Rabs_pos || (pose proof (Rabs_pos (v x)); lra)). reflexivity.
  - rewrite IH. apply Rmax_assoc.
Qed.

(* The sup over 0 .. k is the maximum of the k+1 absolute values. *)
Lemma supl_seq : forall k v, supl (seq 0 (S k)) v = amax k (fun j => Rabs (v j)).
Proof.
  induction k as [|k IH]; intros v.
  - simpl. rewrite Rmax_left by apply Rabs_pos. reflexivity.
  - rewrite seq_S, supl_app_one, IH. reflexivity.
Qed.

Lemma supl_map : forall {I J} (g : I -> J) l v, supl (map g l) v = supl l (fun i => v (g i)).
Proof. intros I J g; induction l as [|i t IH]; intros v; simpl; [reflexivity | rewrite IH; reflexivity]. Qed.

Lemma supl_app : forall {I} (l1 l2 : list I) v, supl (l1 ++ l2) v = Rmax (supl l1 v) (supl l2 v).
Proof.
  induction l1 as [|i t IH]; intros l2 v; simpl.
  - rewrite Rmax_right by apply supl_nonneg. reflexivity.
  - rewrite IH. apply Rmax_assoc.
Qed.

(* A sup over a product of index lists is a sup of sups. *)
Lemma supl_prod : forall {I J} (l1 : list I) (l2 : list J) v,
  supl (list_prod l1 l2) v = supl l1 (fun i => supl l2 (fun j => v (i, j))).
Proof.
  induction l1 as [|i t IH]; intros l2 v; simpl; [reflexivity|].
  rewrite supl_app, supl_map, IH, (Rabs_pos_eq (supl l2 _)) by apply supl_nonneg. reflexivity.
Qed.

Lemma supl_abs : forall {I} (l : list I) v, supl l (fun i => Rabs (v i)) = supl l v.
Proof. intros I l v. induction l as [|i t IH]; simpl; [reflexivity|]. rewrite Rabs_Rabsolu, IH. reflexivity. Qed.

Lemma ssum_le : forall n f g, (forall j, (j < n)%nat -> f j <= g j) -> ssum n f <= ssum n g.
Proof.
  induction n as [|n IH]; intros f g H; simpl; [lra|].
  apply Rplus_le_compat; [apply IH; intros; apply H; auto | apply H; auto].
Qed.

(* Summing in the other order. *)
Lemma ssum_first : forall n f, ssum (S n) f = f O + ssum n (fun j => f (S j)).
Proof.
  induction n as [|n IH]; intros f; [simpl; ring|].
  change (ssum (S (S n)) f) with (ssum (S n) f + f (S n)). rewrite IH. simpl. ring.
Qed.

Lemma ssum_rev : forall n f, ssum n (fun k => f (n - 1 - k)%nat) = ssum n f.
Proof.
  induction n as [|n IH]; intros f; [reflexivity|].
  change (ssum (S n) (fun k => f (S n - 1 - k)%nat)) with (ssum n (fun k => f (S n - 1 - k)%nat) + f (S n - 1 - n)%nat).
  rewrite ssum_first. replace (S n - 1 - n)%nat with O by lia.
  rewrite <- (IH (fun j => f (S j))). rewrite (ssum_ext _ _ (fun k => f (S (n - 1 - k)))) by (intros; f_equal; lia).
  ring.
Qed.
