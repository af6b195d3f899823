(* The residual lemma behind every enclosure certificate, for any gamma-contraction in the
   sup norm on a finite index set, and uniqueness of its fixed point. *)
From Coq Require Import Reals Lra List.
From TTQL Require Import Finite.
Open Scope R_scope.

Section Contraction.
Variable I : Type.
Variable idx : list I.                      (* the finite index set *)
Variable T : (I -> R) -> (I -> R).
Variable gamma : R.

Definition sup_dist (u v : I -> R) : R := supl idx (fun i => u i - v i).

Definition is_contraction : Prop :=
  forall u v, sup_dist (T u) (T v) <= gamma * sup_dist u v.

Definition is_fixed_point (q : I -> R) : Prop := forall i, In i idx -> T q i = q i.

Hypothesis gamma_range : 0 <= gamma < 1.
Hypothesis contraction : is_contraction.

(* ||q - q*|| <= ||T q - q|| / (1 - gamma). *)
Theorem residual_bound : forall q qstar, is_fixed_point qstar ->
  sup_dist q qstar <= sup_dist (T q) q / (1 - gamma).
Proof.
  intros q qs Hfix.
  set (D := sup_dist q qs). set (eps := sup_dist (T q) q).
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
        apply contraction. }
  apply Rmult_le_reg_r with (1 - gamma); [lra|].
  unfold Rdiv; rewrite Rmult_assoc, Rinv_l, Rmult_1_r by lra. nra.
Qed.

(* Two fixed points agree on the whole index set. *)
Theorem fixed_point_unique : forall q1 q2, is_fixed_point q1 -> is_fixed_point q2 ->
  forall i, In i idx -> q1 i = q2 i.
Proof.
  intros q1 q2 H1 H2 i Hi.
  assert (Hz : sup_dist (T q1) q1 <= 0).
  { apply supl_le; [lra|]. intros j Hj; rewrite H1 by exact Hj.
    replace (q1 j - q1 j) with 0 by ring; rewrite Rabs_R0; lra. }
  pose proof (residual_bound q1 q2 H2) as Hr.
  assert (sup_dist q1 q2 <= 0).
  { assert (Hinv : 0 < / (1 - gamma)) by (apply Rinv_0_lt_compat; lra).
    unfold Rdiv in Hr. nra. }
  pose proof (supl_zero idx (fun j => q1 j - q2 j) H i Hi) as E. simpl in E. lra.
Qed.
End Contraction.
