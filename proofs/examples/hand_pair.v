(* The per-pair development of examples/hand-pair.json, the model of what the generator is to write
   (docs/coq.md, Per-pair developments): the data once, each Q* within a computed radius, Delta
   and every prop1 / prop1.chain / prop1.step verdict of the certificates as a statement about
   Qstar of the MDPs these data denote (proofs/Chain.v).  The only numbers copied are the data (from
   the pair file) and the Q-tables (the certificates witnesses); radii, Delta and norms are computed. *)
From Coq Require Import Reals QArith ZArith List.
From TTQL Require Import Bellman Existence Prop1 Data Chain.
Import ListNotations.
Open Scope Z_scope.

Definition P1 : list (list row) := [
  [mkrow 1 [1; 0];
   mkrow 1 [0; 1]];
  [mkrow 1 [0; 1];
   mkrow 2 [1; 1]]].
Definition r1 : list row := [
  mkrow 1 [1; 0];
  mkrow 2 [0; 1]].
Definition P2 : list (list row) := [
  [mkrow 1 [1; 0];
   mkrow 1 [0; 1]];
  [mkrow 1 [0; 1];
   mkrow 5 [3; 2]]].
Definition r2 : list row := [
  mkrow 10 [9; 0];
  mkrow 2 [0; 1]].
Definition D1 : mdpZ := {| z_states := 2; z_actions := 2; z_trans := P1; z_reward := r1; z_discount := (1 # 2)%Q |}.
Definition D2 : mdpZ := {| z_states := 2; z_actions := 2; z_trans := P2; z_reward := r2; z_discount := (3 # 5)%Q |}.

(* The source and target MDPs, and the auxiliary corner (P_p, r_r, gamma_g) of the proof. *)
Definition M1 : mdp := mdp_ofZ D1.
Definition M2 : mdp := mdp_ofZ D2.
Definition C (p r g : side) : mdpZ := cornerZ D1 D2 p r g.

(* P1,r1,g2: exact witness from qstar-P1-r1-g2.json. *)
Definition q_P1_r1_g2 : tableZ := {| t_den := 14; t_rows := [
  [35; 15];
  [15; 25]] |}.
Definition rho_P1_r1_g2 : Q := Eval vm_compute in radiusZ (C Source Source Target) q_P1_r1_g2.
Lemma encl_P1_r1_g2 : qstar_within (C Source Source Target) q_P1_r1_g2 rho_P1_r1_g2 = true.
Proof. vm_cast_no_check (eq_refl true). Qed.  (* the kernel computes the residual once, at Qed *)
Theorem qstar_P1_r1_g2 : forall s a, (s < 2)%nat -> (a < 2)%nat -> Qstar (mdp_ofZ (C Source Source Target)) (s, a) = qfunZ q_P1_r1_g2 (s, a).
Proof. apply (qstar_exactZ (C Source Source Target) q_P1_r1_g2). vm_compute. reflexivity. Qed.

(* P1,r2,g1: exact witness from qstar-P1-r2-g1.json. *)
Definition q_P1_r2_g1 : tableZ := {| t_den := 30; t_rows := [
  [54; 19];
  [19; 38]] |}.
Definition rho_P1_r2_g1 : Q := Eval vm_compute in radiusZ (C Source Target Source) q_P1_r2_g1.
Lemma encl_P1_r2_g1 : qstar_within (C Source Target Source) q_P1_r2_g1 rho_P1_r2_g1 = true.
Proof. vm_cast_no_check (eq_refl true). Qed.  (* the kernel computes the residual once, at Qed *)
Theorem qstar_P1_r2_g1 : forall s a, (s < 2)%nat -> (a < 2)%nat -> Qstar (mdp_ofZ (C Source Target Source)) (s, a) = qfunZ q_P1_r2_g1 (s, a).
Proof. apply (qstar_exactZ (C Source Target Source) q_P1_r2_g1). vm_compute. reflexivity. Qed.

(* P1,r2,g2: exact witness from qstar-P1-r2-g2.json. *)
Definition q_P1_r2_g2 : tableZ := {| t_den := 140; t_rows := [
  [315; 141];
  [141; 235]] |}.
Definition rho_P1_r2_g2 : Q := Eval vm_compute in radiusZ (C Source Target Target) q_P1_r2_g2.
Lemma encl_P1_r2_g2 : qstar_within (C Source Target Target) q_P1_r2_g2 rho_P1_r2_g2 = true.
Proof. vm_cast_no_check (eq_refl true). Qed.  (* the kernel computes the residual once, at Qed *)
Theorem qstar_P1_r2_g2 : forall s a, (s < 2)%nat -> (a < 2)%nat -> Qstar (mdp_ofZ (C Source Target Target)) (s, a) = qfunZ q_P1_r2_g2 (s, a).
Proof. apply (qstar_exactZ (C Source Target Target) q_P1_r2_g2). vm_compute. reflexivity. Qed.

(* P2,r1,g1: exact witness from qstar-P2-r1-g1.json. *)
Definition q_P2_r1_g1 : tableZ := {| t_den := 16; t_rows := [
  [32; 11];
  [11; 22]] |}.
Definition rho_P2_r1_g1 : Q := Eval vm_compute in radiusZ (C Target Source Source) q_P2_r1_g1.
Lemma encl_P2_r1_g1 : qstar_within (C Target Source Source) q_P2_r1_g1 rho_P2_r1_g1 = true.
Proof. vm_cast_no_check (eq_refl true). Qed.  (* the kernel computes the residual once, at Qed *)
Theorem qstar_P2_r1_g1 : forall s a, (s < 2)%nat -> (a < 2)%nat -> Qstar (mdp_ofZ (C Target Source Source)) (s, a) = qfunZ q_P2_r1_g1 (s, a).
Proof. apply (qstar_exactZ (C Target Source Source) q_P2_r1_g1). vm_compute. reflexivity. Qed.

(* P2,r1,g2: exact witness from qstar-P2-r1-g2.json. *)
Definition q_P2_r1_g2 : tableZ := {| t_den := 38; t_rows := [
  [95; 42];
  [42; 70]] |}.
Definition rho_P2_r1_g2 : Q := Eval vm_compute in radiusZ (C Target Source Target) q_P2_r1_g2.
Lemma encl_P2_r1_g2 : qstar_within (C Target Source Target) q_P2_r1_g2 rho_P2_r1_g2 = true.
Proof. vm_cast_no_check (eq_refl true). Qed.  (* the kernel computes the residual once, at Qed *)
Theorem qstar_P2_r1_g2 : forall s a, (s < 2)%nat -> (a < 2)%nat -> Qstar (mdp_ofZ (C Target Source Target)) (s, a) = qfunZ q_P2_r1_g2 (s, a).
Proof. apply (qstar_exactZ (C Target Source Target) q_P2_r1_g2). vm_compute. reflexivity. Qed.

(* P2,r2,g1: exact witness from qstar-P2-r2-g1.json. *)
Definition q_P2_r2_g1 : tableZ := {| t_den := 20; t_rows := [
  [36; 13];
  [13; 26]] |}.
Definition rho_P2_r2_g1 : Q := Eval vm_compute in radiusZ (C Target Target Source) q_P2_r2_g1.
Lemma encl_P2_r2_g1 : qstar_within (C Target Target Source) q_P2_r2_g1 rho_P2_r2_g1 = true.
Proof. vm_cast_no_check (eq_refl true). Qed.  (* the kernel computes the residual once, at Qed *)
Theorem qstar_P2_r2_g1 : forall s a, (s < 2)%nat -> (a < 2)%nat -> Qstar (mdp_ofZ (C Target Target Source)) (s, a) = qfunZ q_P2_r2_g1 (s, a).
Proof. apply (qstar_exactZ (C Target Target Source) q_P2_r2_g1). vm_compute. reflexivity. Qed.

(* P1,r1,g1: exact witness from qstar-source.json. *)
Definition q_P1_r1_g1 : tableZ := {| t_den := 3; t_rows := [
  [6; 2];
  [2; 4]] |}.
Definition rho_P1_r1_g1 : Q := Eval vm_compute in radiusZ D1 q_P1_r1_g1.
Lemma encl_P1_r1_g1 : qstar_within D1 q_P1_r1_g1 rho_P1_r1_g1 = true.
Proof. vm_cast_no_check (eq_refl true). Qed.  (* the kernel computes the residual once, at Qed *)
Theorem qstar_P1_r1_g1 : forall s a, (s < 2)%nat -> (a < 2)%nat -> Qstar (mdp_ofZ D1) (s, a) = qfunZ q_P1_r1_g1 (s, a).
Proof. apply (qstar_exactZ D1 q_P1_r1_g1). vm_compute. reflexivity. Qed.

(* P2,r2,g2: exact witness from qstar-target.json. *)
Definition q_P2_r2_g2 : tableZ := {| t_den := 380; t_rows := [
  [855; 393];
  [393; 655]] |}.
Definition rho_P2_r2_g2 : Q := Eval vm_compute in radiusZ D2 q_P2_r2_g2.
Lemma encl_P2_r2_g2 : qstar_within D2 q_P2_r2_g2 rho_P2_r2_g2 = true.
Proof. vm_cast_no_check (eq_refl true). Qed.  (* the kernel computes the residual once, at Qed *)
Theorem qstar_P2_r2_g2 : forall s a, (s < 2)%nat -> (a < 2)%nat -> Qstar (mdp_ofZ D2) (s, a) = qfunZ q_P2_r2_g2 (s, a).
Proof. apply (qstar_exactZ D2 q_P2_r2_g2). vm_compute. reflexivity. Qed.

(* Delta(M1, M2) = ||Qstar M1 - Qstar M2||, the norms and distances, from the data. *)
Definition norms_pair : pair_norms := Eval vm_compute in pair_normsZ D1 D2.
Definition lo_pair : Q := Eval vm_compute in delta_loZ D1 q_P1_r1_g1 q_P2_r2_g2 rho_P1_r1_g1 rho_P2_r2_g2.
Definition hi_pair : Q := Eval vm_compute in delta_hiZ D1 q_P1_r1_g1 q_P2_r2_g2 rho_P1_r1_g1 rho_P2_r2_g2.
Lemma ok_pair : pair_enclosure D1 D2 lo_pair hi_pair norms_pair.
Proof.
  apply (pair_enclosure_of D1 D2 q_P1_r1_g1 q_P2_r2_g2 rho_P1_r1_g1 rho_P2_r2_g2); [exact encl_P1_r1_g1 | exact encl_P2_r2_g2 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_pair) | vm_cast_no_check (eq_refl hi_pair) | vm_cast_no_check (eq_refl norms_pair)].
Qed.
Theorem delta_enclosed : (Q2R lo_pair <= Delta M1 M2 <= Q2R hi_pair)%R.
Proof. exact (pair_enclosure_delta _ _ _ _ _ ok_pair). Qed.
Theorem delta_interval_nonempty : (lo_pair <= hi_pair)%Q.
Proof. exact (pair_enclosure_lo_le_hi _ _ _ _ _ ok_pair). Qed.

Theorem prop1_g1_g1_r1_r1_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Source; gamma_pp := Source; r_p := Source; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g1_r1_r1_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Source; gamma_pp := Source; r_p := Source; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g1_r1_r2_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Source; gamma_pp := Source; r_p := Source; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g1_r1_r2_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Source; gamma_pp := Source; r_p := Source; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g1_r2_r1_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Source; gamma_pp := Source; r_p := Target; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g1_r2_r1_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Source; gamma_pp := Source; r_p := Target; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g1_r2_r2_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Source; gamma_pp := Source; r_p := Target; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g1_r2_r2_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Source; gamma_pp := Source; r_p := Target; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g2_r1_r1_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Source; gamma_pp := Target; r_p := Source; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g2_r1_r1_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Source; gamma_pp := Target; r_p := Source; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g2_r1_r2_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Source; gamma_pp := Target; r_p := Source; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g2_r1_r2_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Source; gamma_pp := Target; r_p := Source; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g2_r2_r1_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Source; gamma_pp := Target; r_p := Target; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g2_r2_r1_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Source; gamma_pp := Target; r_p := Target; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g2_r2_r2_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Source; gamma_pp := Target; r_p := Target; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g1_g2_r2_r2_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Source; gamma_pp := Target; r_p := Target; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g1_r1_r1_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Target; gamma_pp := Source; r_p := Source; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g1_r1_r1_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Target; gamma_pp := Source; r_p := Source; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g1_r1_r2_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Target; gamma_pp := Source; r_p := Source; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g1_r1_r2_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Target; gamma_pp := Source; r_p := Source; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g1_r2_r1_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Target; gamma_pp := Source; r_p := Target; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g1_r2_r1_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Target; gamma_pp := Source; r_p := Target; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g1_r2_r2_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Target; gamma_pp := Source; r_p := Target; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g1_r2_r2_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Target; gamma_pp := Source; r_p := Target; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g2_r1_r1_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Target; gamma_pp := Target; r_p := Source; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g2_r1_r1_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Target; gamma_pp := Target; r_p := Source; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g2_r1_r2_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Target; gamma_pp := Target; r_p := Source; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g2_r1_r2_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Target; gamma_pp := Target; r_p := Source; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g2_r2_r1_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Target; gamma_pp := Target; r_p := Target; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g2_r2_r1_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Target; gamma_pp := Target; r_p := Target; r_pp := Source |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g2_r2_r2_entrywise : (Delta M1 M2 <= prop1_rhs Entrywise M1 M2 {| gamma_p := Target; gamma_pp := Target; r_p := Target; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_g2_g2_r2_r2_induced : (Delta M1 M2 <= prop1_rhs Induced M1 M2 {| gamma_p := Target; gamma_pp := Target; r_p := Target; r_pp := Target |})%R.
Proof. apply (prop1_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_chain_P_gamma_r_entrywise : (Delta M1 M2 <= chain_bound Entrywise M1 M2 P_gamma_r)%R.
Proof. apply (chain_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_chain_P_gamma_r_induced : (Delta M1 M2 <= chain_bound Induced M1 M2 P_gamma_r)%R.
Proof. apply chain_holds_induced; vm_compute; reflexivity. Qed.  (* prop1_ordered: no Q* needed *)
Theorem prop1_chain_P_r_gamma_entrywise : (Delta M1 M2 <= chain_bound Entrywise M1 M2 P_r_gamma)%R.
Proof. apply (chain_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_chain_P_r_gamma_induced : (Delta M1 M2 <= chain_bound Induced M1 M2 P_r_gamma)%R.
Proof. apply chain_holds_induced; vm_compute; reflexivity. Qed.  (* prop1_ordered: no Q* needed *)
Theorem prop1_chain_gamma_P_r_entrywise : (Delta M1 M2 <= chain_bound Entrywise M1 M2 gamma_P_r)%R.
Proof. apply (chain_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_chain_gamma_P_r_induced : (Delta M1 M2 <= chain_bound Induced M1 M2 gamma_P_r)%R.
Proof. apply chain_holds_induced; vm_compute; reflexivity. Qed.  (* prop1_ordered: no Q* needed *)
Theorem prop1_chain_gamma_r_P_entrywise : (Delta M1 M2 <= chain_bound Entrywise M1 M2 gamma_r_P)%R.
Proof. apply (chain_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_chain_gamma_r_P_induced : (Delta M1 M2 <= chain_bound Induced M1 M2 gamma_r_P)%R.
Proof. apply chain_holds_induced; vm_compute; reflexivity. Qed.  (* prop1_ordered: no Q* needed *)
Theorem prop1_chain_r_P_gamma_entrywise : (Delta M1 M2 <= chain_bound Entrywise M1 M2 r_P_gamma)%R.
Proof. apply (chain_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_chain_r_P_gamma_induced : (Delta M1 M2 <= chain_bound Induced M1 M2 r_P_gamma)%R.
Proof. apply chain_holds_induced; vm_compute; reflexivity. Qed.  (* prop1_ordered: no Q* needed *)
Theorem prop1_chain_r_gamma_P_entrywise : (Delta M1 M2 <= chain_bound Entrywise M1 M2 r_gamma_P)%R.
Proof. apply (chain_holds_of _ _ _ _ _ _ _ ok_pair). vm_compute. reflexivity. Qed.
Theorem prop1_chain_r_gamma_P_induced : (Delta M1 M2 <= chain_bound Induced M1 M2 r_gamma_P)%R.
Proof. apply chain_holds_induced; vm_compute; reflexivity. Qed.  (* prop1_ordered: no Q* needed *)
Definition norms_P_P1_r1_g1_entrywise : pair_norms := Eval vm_compute in pair_normsZ D1 (C Target Source Source).
Definition lo_P_P1_r1_g1_entrywise : Q := Eval vm_compute in delta_loZ D1 q_P1_r1_g1 q_P2_r1_g1 rho_P1_r1_g1 rho_P2_r1_g1.
Definition hi_P_P1_r1_g1_entrywise : Q := Eval vm_compute in delta_hiZ D1 q_P1_r1_g1 q_P2_r1_g1 rho_P1_r1_g1 rho_P2_r1_g1.
Lemma ok_P_P1_r1_g1_entrywise : pair_enclosure D1 (C Target Source Source) lo_P_P1_r1_g1_entrywise hi_P_P1_r1_g1_entrywise norms_P_P1_r1_g1_entrywise.
Proof.
  apply (pair_enclosure_of D1 (C Target Source Source) q_P1_r1_g1 q_P2_r1_g1 rho_P1_r1_g1 rho_P2_r1_g1); [exact encl_P1_r1_g1 | exact encl_P2_r1_g1 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_P_P1_r1_g1_entrywise) | vm_cast_no_check (eq_refl hi_P_P1_r1_g1_entrywise) | vm_cast_no_check (eq_refl norms_P_P1_r1_g1_entrywise)].
Qed.
Theorem prop1_step_P_P1_r1_g1_entrywise : (Delta (mdp_ofZ D1) (mdp_ofZ (C Target Source Source)) <= step_bound Entrywise Comp_P (mdp_ofZ D1) (mdp_ofZ (C Target Source Source)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_P_P1_r1_g1_entrywise). vm_compute. reflexivity. Qed.
Theorem prop1_step_P_P1_r1_g1_induced : (Delta (mdp_ofZ D1) (mdp_ofZ (C Target Source Source)) <= step_bound Induced Comp_P (mdp_ofZ D1) (mdp_ofZ (C Target Source Source)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_P_P1_r1_g1_entrywise). vm_compute. reflexivity. Qed.
Definition norms_P_P1_r1_g2_entrywise : pair_norms := Eval vm_compute in pair_normsZ (C Source Source Target) (C Target Source Target).
Definition lo_P_P1_r1_g2_entrywise : Q := Eval vm_compute in delta_loZ (C Source Source Target) q_P1_r1_g2 q_P2_r1_g2 rho_P1_r1_g2 rho_P2_r1_g2.
Definition hi_P_P1_r1_g2_entrywise : Q := Eval vm_compute in delta_hiZ (C Source Source Target) q_P1_r1_g2 q_P2_r1_g2 rho_P1_r1_g2 rho_P2_r1_g2.
Lemma ok_P_P1_r1_g2_entrywise : pair_enclosure (C Source Source Target) (C Target Source Target) lo_P_P1_r1_g2_entrywise hi_P_P1_r1_g2_entrywise norms_P_P1_r1_g2_entrywise.
Proof.
  apply (pair_enclosure_of (C Source Source Target) (C Target Source Target) q_P1_r1_g2 q_P2_r1_g2 rho_P1_r1_g2 rho_P2_r1_g2); [exact encl_P1_r1_g2 | exact encl_P2_r1_g2 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_P_P1_r1_g2_entrywise) | vm_cast_no_check (eq_refl hi_P_P1_r1_g2_entrywise) | vm_cast_no_check (eq_refl norms_P_P1_r1_g2_entrywise)].
Qed.
Theorem prop1_step_P_P1_r1_g2_entrywise : (Delta (mdp_ofZ (C Source Source Target)) (mdp_ofZ (C Target Source Target)) <= step_bound Entrywise Comp_P (mdp_ofZ (C Source Source Target)) (mdp_ofZ (C Target Source Target)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_P_P1_r1_g2_entrywise). vm_compute. reflexivity. Qed.
Theorem prop1_step_P_P1_r1_g2_induced : (Delta (mdp_ofZ (C Source Source Target)) (mdp_ofZ (C Target Source Target)) <= step_bound Induced Comp_P (mdp_ofZ (C Source Source Target)) (mdp_ofZ (C Target Source Target)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_P_P1_r1_g2_entrywise). vm_compute. reflexivity. Qed.
Definition norms_P_P1_r2_g1_entrywise : pair_norms := Eval vm_compute in pair_normsZ (C Source Target Source) (C Target Target Source).
Definition lo_P_P1_r2_g1_entrywise : Q := Eval vm_compute in delta_loZ (C Source Target Source) q_P1_r2_g1 q_P2_r2_g1 rho_P1_r2_g1 rho_P2_r2_g1.
Definition hi_P_P1_r2_g1_entrywise : Q := Eval vm_compute in delta_hiZ (C Source Target Source) q_P1_r2_g1 q_P2_r2_g1 rho_P1_r2_g1 rho_P2_r2_g1.
Lemma ok_P_P1_r2_g1_entrywise : pair_enclosure (C Source Target Source) (C Target Target Source) lo_P_P1_r2_g1_entrywise hi_P_P1_r2_g1_entrywise norms_P_P1_r2_g1_entrywise.
Proof.
  apply (pair_enclosure_of (C Source Target Source) (C Target Target Source) q_P1_r2_g1 q_P2_r2_g1 rho_P1_r2_g1 rho_P2_r2_g1); [exact encl_P1_r2_g1 | exact encl_P2_r2_g1 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_P_P1_r2_g1_entrywise) | vm_cast_no_check (eq_refl hi_P_P1_r2_g1_entrywise) | vm_cast_no_check (eq_refl norms_P_P1_r2_g1_entrywise)].
Qed.
Theorem prop1_step_P_P1_r2_g1_entrywise : (Delta (mdp_ofZ (C Source Target Source)) (mdp_ofZ (C Target Target Source)) <= step_bound Entrywise Comp_P (mdp_ofZ (C Source Target Source)) (mdp_ofZ (C Target Target Source)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_P_P1_r2_g1_entrywise). vm_compute. reflexivity. Qed.
Theorem prop1_step_P_P1_r2_g1_induced : (Delta (mdp_ofZ (C Source Target Source)) (mdp_ofZ (C Target Target Source)) <= step_bound Induced Comp_P (mdp_ofZ (C Source Target Source)) (mdp_ofZ (C Target Target Source)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_P_P1_r2_g1_entrywise). vm_compute. reflexivity. Qed.
Definition norms_P_P1_r2_g2_entrywise : pair_norms := Eval vm_compute in pair_normsZ (C Source Target Target) D2.
Definition lo_P_P1_r2_g2_entrywise : Q := Eval vm_compute in delta_loZ (C Source Target Target) q_P1_r2_g2 q_P2_r2_g2 rho_P1_r2_g2 rho_P2_r2_g2.
Definition hi_P_P1_r2_g2_entrywise : Q := Eval vm_compute in delta_hiZ (C Source Target Target) q_P1_r2_g2 q_P2_r2_g2 rho_P1_r2_g2 rho_P2_r2_g2.
Lemma ok_P_P1_r2_g2_entrywise : pair_enclosure (C Source Target Target) D2 lo_P_P1_r2_g2_entrywise hi_P_P1_r2_g2_entrywise norms_P_P1_r2_g2_entrywise.
Proof.
  apply (pair_enclosure_of (C Source Target Target) D2 q_P1_r2_g2 q_P2_r2_g2 rho_P1_r2_g2 rho_P2_r2_g2); [exact encl_P1_r2_g2 | exact encl_P2_r2_g2 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_P_P1_r2_g2_entrywise) | vm_cast_no_check (eq_refl hi_P_P1_r2_g2_entrywise) | vm_cast_no_check (eq_refl norms_P_P1_r2_g2_entrywise)].
Qed.
Theorem prop1_step_P_P1_r2_g2_entrywise : (Delta (mdp_ofZ (C Source Target Target)) (mdp_ofZ D2) <= step_bound Entrywise Comp_P (mdp_ofZ (C Source Target Target)) (mdp_ofZ D2))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_P_P1_r2_g2_entrywise). vm_compute. reflexivity. Qed.
Theorem prop1_step_P_P1_r2_g2_induced : (Delta (mdp_ofZ (C Source Target Target)) (mdp_ofZ D2) <= step_bound Induced Comp_P (mdp_ofZ (C Source Target Target)) (mdp_ofZ D2))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_P_P1_r2_g2_entrywise). vm_compute. reflexivity. Qed.
Definition norms_gamma_P1_r1_g1 : pair_norms := Eval vm_compute in pair_normsZ D1 (C Source Source Target).
Definition lo_gamma_P1_r1_g1 : Q := Eval vm_compute in delta_loZ D1 q_P1_r1_g1 q_P1_r1_g2 rho_P1_r1_g1 rho_P1_r1_g2.
Definition hi_gamma_P1_r1_g1 : Q := Eval vm_compute in delta_hiZ D1 q_P1_r1_g1 q_P1_r1_g2 rho_P1_r1_g1 rho_P1_r1_g2.
Lemma ok_gamma_P1_r1_g1 : pair_enclosure D1 (C Source Source Target) lo_gamma_P1_r1_g1 hi_gamma_P1_r1_g1 norms_gamma_P1_r1_g1.
Proof.
  apply (pair_enclosure_of D1 (C Source Source Target) q_P1_r1_g1 q_P1_r1_g2 rho_P1_r1_g1 rho_P1_r1_g2); [exact encl_P1_r1_g1 | exact encl_P1_r1_g2 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_gamma_P1_r1_g1) | vm_cast_no_check (eq_refl hi_gamma_P1_r1_g1) | vm_cast_no_check (eq_refl norms_gamma_P1_r1_g1)].
Qed.
Theorem prop1_step_gamma_P1_r1_g1 : (Delta (mdp_ofZ D1) (mdp_ofZ (C Source Source Target)) <= step_bound Induced Comp_gamma (mdp_ofZ D1) (mdp_ofZ (C Source Source Target)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_gamma_P1_r1_g1). vm_compute. reflexivity. Qed.
Definition norms_gamma_P1_r2_g1 : pair_norms := Eval vm_compute in pair_normsZ (C Source Target Source) (C Source Target Target).
Definition lo_gamma_P1_r2_g1 : Q := Eval vm_compute in delta_loZ (C Source Target Source) q_P1_r2_g1 q_P1_r2_g2 rho_P1_r2_g1 rho_P1_r2_g2.
Definition hi_gamma_P1_r2_g1 : Q := Eval vm_compute in delta_hiZ (C Source Target Source) q_P1_r2_g1 q_P1_r2_g2 rho_P1_r2_g1 rho_P1_r2_g2.
Lemma ok_gamma_P1_r2_g1 : pair_enclosure (C Source Target Source) (C Source Target Target) lo_gamma_P1_r2_g1 hi_gamma_P1_r2_g1 norms_gamma_P1_r2_g1.
Proof.
  apply (pair_enclosure_of (C Source Target Source) (C Source Target Target) q_P1_r2_g1 q_P1_r2_g2 rho_P1_r2_g1 rho_P1_r2_g2); [exact encl_P1_r2_g1 | exact encl_P1_r2_g2 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_gamma_P1_r2_g1) | vm_cast_no_check (eq_refl hi_gamma_P1_r2_g1) | vm_cast_no_check (eq_refl norms_gamma_P1_r2_g1)].
Qed.
Theorem prop1_step_gamma_P1_r2_g1 : (Delta (mdp_ofZ (C Source Target Source)) (mdp_ofZ (C Source Target Target)) <= step_bound Induced Comp_gamma (mdp_ofZ (C Source Target Source)) (mdp_ofZ (C Source Target Target)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_gamma_P1_r2_g1). vm_compute. reflexivity. Qed.
Definition norms_gamma_P2_r1_g1 : pair_norms := Eval vm_compute in pair_normsZ (C Target Source Source) (C Target Source Target).
Definition lo_gamma_P2_r1_g1 : Q := Eval vm_compute in delta_loZ (C Target Source Source) q_P2_r1_g1 q_P2_r1_g2 rho_P2_r1_g1 rho_P2_r1_g2.
Definition hi_gamma_P2_r1_g1 : Q := Eval vm_compute in delta_hiZ (C Target Source Source) q_P2_r1_g1 q_P2_r1_g2 rho_P2_r1_g1 rho_P2_r1_g2.
Lemma ok_gamma_P2_r1_g1 : pair_enclosure (C Target Source Source) (C Target Source Target) lo_gamma_P2_r1_g1 hi_gamma_P2_r1_g1 norms_gamma_P2_r1_g1.
Proof.
  apply (pair_enclosure_of (C Target Source Source) (C Target Source Target) q_P2_r1_g1 q_P2_r1_g2 rho_P2_r1_g1 rho_P2_r1_g2); [exact encl_P2_r1_g1 | exact encl_P2_r1_g2 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_gamma_P2_r1_g1) | vm_cast_no_check (eq_refl hi_gamma_P2_r1_g1) | vm_cast_no_check (eq_refl norms_gamma_P2_r1_g1)].
Qed.
Theorem prop1_step_gamma_P2_r1_g1 : (Delta (mdp_ofZ (C Target Source Source)) (mdp_ofZ (C Target Source Target)) <= step_bound Induced Comp_gamma (mdp_ofZ (C Target Source Source)) (mdp_ofZ (C Target Source Target)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_gamma_P2_r1_g1). vm_compute. reflexivity. Qed.
Definition norms_gamma_P2_r2_g1 : pair_norms := Eval vm_compute in pair_normsZ (C Target Target Source) D2.
Definition lo_gamma_P2_r2_g1 : Q := Eval vm_compute in delta_loZ (C Target Target Source) q_P2_r2_g1 q_P2_r2_g2 rho_P2_r2_g1 rho_P2_r2_g2.
Definition hi_gamma_P2_r2_g1 : Q := Eval vm_compute in delta_hiZ (C Target Target Source) q_P2_r2_g1 q_P2_r2_g2 rho_P2_r2_g1 rho_P2_r2_g2.
Lemma ok_gamma_P2_r2_g1 : pair_enclosure (C Target Target Source) D2 lo_gamma_P2_r2_g1 hi_gamma_P2_r2_g1 norms_gamma_P2_r2_g1.
Proof.
  apply (pair_enclosure_of (C Target Target Source) D2 q_P2_r2_g1 q_P2_r2_g2 rho_P2_r2_g1 rho_P2_r2_g2); [exact encl_P2_r2_g1 | exact encl_P2_r2_g2 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_gamma_P2_r2_g1) | vm_cast_no_check (eq_refl hi_gamma_P2_r2_g1) | vm_cast_no_check (eq_refl norms_gamma_P2_r2_g1)].
Qed.
Theorem prop1_step_gamma_P2_r2_g1 : (Delta (mdp_ofZ (C Target Target Source)) (mdp_ofZ D2) <= step_bound Induced Comp_gamma (mdp_ofZ (C Target Target Source)) (mdp_ofZ D2))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_gamma_P2_r2_g1). vm_compute. reflexivity. Qed.
Definition norms_r_P1_r1_g1 : pair_norms := Eval vm_compute in pair_normsZ D1 (C Source Target Source).
Definition lo_r_P1_r1_g1 : Q := Eval vm_compute in delta_loZ D1 q_P1_r1_g1 q_P1_r2_g1 rho_P1_r1_g1 rho_P1_r2_g1.
Definition hi_r_P1_r1_g1 : Q := Eval vm_compute in delta_hiZ D1 q_P1_r1_g1 q_P1_r2_g1 rho_P1_r1_g1 rho_P1_r2_g1.
Lemma ok_r_P1_r1_g1 : pair_enclosure D1 (C Source Target Source) lo_r_P1_r1_g1 hi_r_P1_r1_g1 norms_r_P1_r1_g1.
Proof.
  apply (pair_enclosure_of D1 (C Source Target Source) q_P1_r1_g1 q_P1_r2_g1 rho_P1_r1_g1 rho_P1_r2_g1); [exact encl_P1_r1_g1 | exact encl_P1_r2_g1 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_r_P1_r1_g1) | vm_cast_no_check (eq_refl hi_r_P1_r1_g1) | vm_cast_no_check (eq_refl norms_r_P1_r1_g1)].
Qed.
Theorem prop1_step_r_P1_r1_g1 : (Delta (mdp_ofZ D1) (mdp_ofZ (C Source Target Source)) <= step_bound Induced Comp_r (mdp_ofZ D1) (mdp_ofZ (C Source Target Source)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_r_P1_r1_g1). vm_compute. reflexivity. Qed.
Definition norms_r_P1_r1_g2 : pair_norms := Eval vm_compute in pair_normsZ (C Source Source Target) (C Source Target Target).
Definition lo_r_P1_r1_g2 : Q := Eval vm_compute in delta_loZ (C Source Source Target) q_P1_r1_g2 q_P1_r2_g2 rho_P1_r1_g2 rho_P1_r2_g2.
Definition hi_r_P1_r1_g2 : Q := Eval vm_compute in delta_hiZ (C Source Source Target) q_P1_r1_g2 q_P1_r2_g2 rho_P1_r1_g2 rho_P1_r2_g2.
Lemma ok_r_P1_r1_g2 : pair_enclosure (C Source Source Target) (C Source Target Target) lo_r_P1_r1_g2 hi_r_P1_r1_g2 norms_r_P1_r1_g2.
Proof.
  apply (pair_enclosure_of (C Source Source Target) (C Source Target Target) q_P1_r1_g2 q_P1_r2_g2 rho_P1_r1_g2 rho_P1_r2_g2); [exact encl_P1_r1_g2 | exact encl_P1_r2_g2 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_r_P1_r1_g2) | vm_cast_no_check (eq_refl hi_r_P1_r1_g2) | vm_cast_no_check (eq_refl norms_r_P1_r1_g2)].
Qed.
Theorem prop1_step_r_P1_r1_g2 : (Delta (mdp_ofZ (C Source Source Target)) (mdp_ofZ (C Source Target Target)) <= step_bound Induced Comp_r (mdp_ofZ (C Source Source Target)) (mdp_ofZ (C Source Target Target)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_r_P1_r1_g2). vm_compute. reflexivity. Qed.
Definition norms_r_P2_r1_g1 : pair_norms := Eval vm_compute in pair_normsZ (C Target Source Source) (C Target Target Source).
Definition lo_r_P2_r1_g1 : Q := Eval vm_compute in delta_loZ (C Target Source Source) q_P2_r1_g1 q_P2_r2_g1 rho_P2_r1_g1 rho_P2_r2_g1.
Definition hi_r_P2_r1_g1 : Q := Eval vm_compute in delta_hiZ (C Target Source Source) q_P2_r1_g1 q_P2_r2_g1 rho_P2_r1_g1 rho_P2_r2_g1.
Lemma ok_r_P2_r1_g1 : pair_enclosure (C Target Source Source) (C Target Target Source) lo_r_P2_r1_g1 hi_r_P2_r1_g1 norms_r_P2_r1_g1.
Proof.
  apply (pair_enclosure_of (C Target Source Source) (C Target Target Source) q_P2_r1_g1 q_P2_r2_g1 rho_P2_r1_g1 rho_P2_r2_g1); [exact encl_P2_r1_g1 | exact encl_P2_r2_g1 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_r_P2_r1_g1) | vm_cast_no_check (eq_refl hi_r_P2_r1_g1) | vm_cast_no_check (eq_refl norms_r_P2_r1_g1)].
Qed.
Theorem prop1_step_r_P2_r1_g1 : (Delta (mdp_ofZ (C Target Source Source)) (mdp_ofZ (C Target Target Source)) <= step_bound Induced Comp_r (mdp_ofZ (C Target Source Source)) (mdp_ofZ (C Target Target Source)))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_r_P2_r1_g1). vm_compute. reflexivity. Qed.
Definition norms_r_P2_r1_g2 : pair_norms := Eval vm_compute in pair_normsZ (C Target Source Target) D2.
Definition lo_r_P2_r1_g2 : Q := Eval vm_compute in delta_loZ (C Target Source Target) q_P2_r1_g2 q_P2_r2_g2 rho_P2_r1_g2 rho_P2_r2_g2.
Definition hi_r_P2_r1_g2 : Q := Eval vm_compute in delta_hiZ (C Target Source Target) q_P2_r1_g2 q_P2_r2_g2 rho_P2_r1_g2 rho_P2_r2_g2.
Lemma ok_r_P2_r1_g2 : pair_enclosure (C Target Source Target) D2 lo_r_P2_r1_g2 hi_r_P2_r1_g2 norms_r_P2_r1_g2.
Proof.
  apply (pair_enclosure_of (C Target Source Target) D2 q_P2_r1_g2 q_P2_r2_g2 rho_P2_r1_g2 rho_P2_r2_g2); [exact encl_P2_r1_g2 | exact encl_P2_r2_g2 | vm_compute; reflexivity |
    vm_cast_no_check (eq_refl lo_r_P2_r1_g2) | vm_cast_no_check (eq_refl hi_r_P2_r1_g2) | vm_cast_no_check (eq_refl norms_r_P2_r1_g2)].
Qed.
Theorem prop1_step_r_P2_r1_g2 : (Delta (mdp_ofZ (C Target Source Target)) (mdp_ofZ D2) <= step_bound Induced Comp_r (mdp_ofZ (C Target Source Target)) (mdp_ofZ D2))%R.
Proof. apply (step_holds_of _ _ _ _ _ _ _ ok_r_P2_r1_g2). vm_compute. reflexivity. Qed.

Definition all_rows := (delta_enclosed, delta_interval_nonempty, prop1_g1_g1_r1_r1_entrywise, prop1_g1_g1_r1_r1_induced, prop1_g1_g1_r1_r2_entrywise, prop1_g1_g1_r1_r2_induced, prop1_g1_g1_r2_r1_entrywise, prop1_g1_g1_r2_r1_induced, prop1_g1_g1_r2_r2_entrywise, prop1_g1_g1_r2_r2_induced, prop1_g1_g2_r1_r1_entrywise, prop1_g1_g2_r1_r1_induced, prop1_g1_g2_r1_r2_entrywise, prop1_g1_g2_r1_r2_induced, prop1_g1_g2_r2_r1_entrywise, prop1_g1_g2_r2_r1_induced, prop1_g1_g2_r2_r2_entrywise, prop1_g1_g2_r2_r2_induced, prop1_g2_g1_r1_r1_entrywise, prop1_g2_g1_r1_r1_induced, prop1_g2_g1_r1_r2_entrywise, prop1_g2_g1_r1_r2_induced, prop1_g2_g1_r2_r1_entrywise, prop1_g2_g1_r2_r1_induced, prop1_g2_g1_r2_r2_entrywise, prop1_g2_g1_r2_r2_induced, prop1_g2_g2_r1_r1_entrywise, prop1_g2_g2_r1_r1_induced, prop1_g2_g2_r1_r2_entrywise, prop1_g2_g2_r1_r2_induced, prop1_g2_g2_r2_r1_entrywise, prop1_g2_g2_r2_r1_induced, prop1_g2_g2_r2_r2_entrywise, prop1_g2_g2_r2_r2_induced, prop1_chain_P_gamma_r_entrywise, prop1_chain_P_gamma_r_induced, prop1_chain_P_r_gamma_entrywise, prop1_chain_P_r_gamma_induced, prop1_chain_gamma_P_r_entrywise, prop1_chain_gamma_P_r_induced, prop1_chain_gamma_r_P_entrywise, prop1_chain_gamma_r_P_induced, prop1_chain_r_P_gamma_entrywise, prop1_chain_r_P_gamma_induced, prop1_chain_r_gamma_P_entrywise, prop1_chain_r_gamma_P_induced, prop1_step_P_P1_r1_g1_entrywise, prop1_step_P_P1_r1_g1_induced, prop1_step_P_P1_r1_g2_entrywise, prop1_step_P_P1_r1_g2_induced, prop1_step_P_P1_r2_g1_entrywise, prop1_step_P_P1_r2_g1_induced, prop1_step_P_P1_r2_g2_entrywise, prop1_step_P_P1_r2_g2_induced, prop1_step_gamma_P1_r1_g1, prop1_step_gamma_P1_r2_g1, prop1_step_gamma_P2_r1_g1, prop1_step_gamma_P2_r2_g1, prop1_step_r_P1_r1_g1, prop1_step_r_P1_r1_g2, prop1_step_r_P2_r1_g1, prop1_step_r_P2_r1_g2).
