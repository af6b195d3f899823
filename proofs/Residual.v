(* The residual lemma behind every enclosure certificate, for any gamma-contraction in the
   sup norm on a finite index set, and uniqueness of its fixed point.  Every statement
   quantifies over the index type I, the finite index list idx, the map T and the factor
   gamma explicitly (no section), so nothing is left open. *)
From Coq Require Import Reals Lra List.
From TTQL Require Import Finite.
Open Scope R_scope.

(* ||u - v|| over the finite index list idx. *)
Definition sup_dist (I : Type) (idx : list I) (u v : I -> R) : R := supl idx (fun i => u i - v i).

Definition is_contraction (I : Type) (idx : list I) (T : (I -> R) -> (I -> R)) (gamma : R) : Prop :=
  forall u v, sup_dist I idx (T u) (T v) <= gamma * sup_dist I idx u v.

Definition is_fixed_point (I : Type) (idx : list I) (T : (I -> R) -> (I -> R)) (q : I -> R) : Prop :=
  forall i, In i idx -> T q i = q i.

Lemma sup_dist_nonneg : forall I idx u v, 0 <= sup_dist I idx u v.
Proof. intros; apply supl_nonneg. Qed.

Lemma sup_dist_sym : forall I idx u v, sup_dist I idx u v = sup_dist I idx v u.
Proof.
  intros I idx u v. unfold sup_dist. induction idx as [|i t IH]; simpl; [reflexivity|].
  rewrite IH, Rabs_minus_sym. reflexivity.
Qed.

Lemma sup_dist_triangle : forall I idx u v w,
  sup_dist I idx u w <= sup_dist I idx u v + sup_dist I idx v w.
Proof.
  intros I idx u v w. apply supl_le.
  - pose proof (sup_dist_nonneg I idx u v). pose proof (sup_dist_nonneg I idx v w). lra.
  - intros i Hi. replace (u i - w i) with ((u i - v i) + (v i - w i)) by ring.
    eapply Rle_trans; [apply Rabs_triang|].
    apply Rplus_le_compat; [apply (supl_ge idx (fun j => u j - v j)) | apply (supl_ge idx (fun j => v j - w j))]; exact Hi.
Qed.

(* Functions that agree on idx are at the same distances. *)
Lemma sup_dist_ext : forall I idx u u' v v',
  (forall i, In i idx -> u i = u' i) -> (forall i, In i idx -> v i = v' i) ->
  sup_dist I idx u v = sup_dist I idx u' v'.
Proof.
  intros I idx u u' v v' Hu Hv. unfold sup_dist.
  induction idx as [|i t IH]; simpl; [reflexivity|].
  rewrite Hu, Hv by (left; reflexivity).
  rewrite IH; [reflexivity | |]; intros j Hj; [apply Hu | apply Hv]; right; exact Hj.
Qed.

(* ||q - q*|| <= ||T q - q|| / (1 - gamma). *)
Theorem residual_bound : forall I idx T gamma, 0 <= gamma < 1 -> is_contraction I idx T gamma ->
  forall q qstar, is_fixed_point I idx T qstar ->
  sup_dist I idx q qstar <= sup_dist I idx (T q) q / (1 - gamma).
Proof.
  intros I idx T gamma Hg Hc q qs Hfix.
  set (D := sup_dist I idx q qs). set (eps := sup_dist I idx (T q) q).
  assert (HD : D <= eps + gamma * D).
  { apply supl_le.
    - pose proof (supl_nonneg idx (fun i => T q i - q i)).
      pose proof (supl_nonneg idx (fun i => q i - qs i)).
      unfold eps, D, sup_dist in *. nra.
    - intros i Hi.
      replace (q i - qs i) with ((q i - T q i) + (T q i - T qs i)) by (rewrite Hfix; [ring | exact Hi]).
      eapply Rle_trans; [apply Rabs_triang|].
      apply Rplus_le_compat.
      + rewrite Rabs_minus_sym. apply (supl_ge idx (fun i => T q i - q i)); exact Hi.
      + eapply Rle_trans; [apply (supl_ge idx (fun i => T q i - T qs i)); exact Hi|].
        apply Hc. }
  apply Rmult_le_reg_r with (1 - gamma); [lra|].
  unfold Rdiv; rewrite Rmult_assoc, Rinv_l, Rmult_1_r by lra. nra.
Qed.

(* Two fixed points agree on the whole index set. *)
Theorem fixed_point_unique : forall I idx T gamma, 0 <= gamma < 1 -> is_contraction I idx T gamma ->
  forall q1 q2, is_fixed_point I idx T q1 -> is_fixed_point I idx T q2 ->
  forall i, In i idx -> q1 i = q2 i.
Proof.
  intros I idx T gamma Hg Hc q1 q2 H1 H2 i Hi.
  assert (Hz : sup_dist I idx (T q1) q1 <= 0).
  { apply supl_le; [lra|]. intros j Hj; rewrite H1 by exact Hj.
    replace (q1 j - q1 j) with 0 by ring; rewrite Rabs_R0; lra. }
  pose proof (residual_bound I idx T gamma Hg Hc q1 q2 H2) as Hr.
  assert (sup_dist I idx q1 q2 <= 0).
  { assert (Hinv : 0 < / (1 - gamma)) by (apply Rinv_0_lt_compat; lra).
    unfold Rdiv in Hr. nra. }
  pose proof (supl_zero idx (fun j => q1 j - q2 j) H i Hi) as E. simpl in E. lra.
Qed.
