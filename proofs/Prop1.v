(* Proposition 1 of the paper: Delta(M1, M2) = ||Q1* - Q2*|| against the components of two
   finite MDPs on the same S x A.  The three one-component bounds the proof cites (reward,
   transition with the induced row-sum norm, discount), and the corrected proposition: the
   chain of the proof, along any of the 6 orders of changing r, P and gamma, supports
   exactly one choice of (gamma', gamma'', r', r''), and for that choice the bound holds for
   every pair.  The statement "for all of Omega" is refuted in Prop1Refuted.v. *)
From Coq Require Import Reals Lra Lia List.
From TTQL Require Import Finite Residual Bellman Existence.
Import ListNotations.
Open Scope R_scope.

(* --- The quantities of the proposition. --- *)

(* Delta(M1, M2) = max_{s,a} |Q1*(s,a) - Q2*(s,a)|. *)
Definition Delta (m1 m2 : mdp) : R := sup_dist _ (pairs m1) (Qstar m1) (Qstar m2).

Definition reward_norm (m : mdp) : R := supl (pairs m) (fun sa => reward m (fst sa) (snd sa)).

Definition reward_dist (m1 m2 : mdp) : R :=
  supl (pairs m1) (fun sa => reward m1 (fst sa) (snd sa) - reward m2 (fst sa) (snd sa)).

(* All ((s, a), s'). *)
Definition triples (m : mdp) : list ((nat * nat) * nat) := list_prod (pairs m) (seq 0 (n_states m)).

(* The two readings of ||P1 - P2||_inf: the induced (row-sum) norm max_{s,a} sum_s' |P1 - P2|,
   which the proof needs, and the entrywise max_{s,a,s'} |P1 - P2|, under which it fails. *)
Inductive norm := Induced | Entrywise.

Definition trans_dist (nrm : norm) (m1 m2 : mdp) : R :=
  match nrm with
  | Induced => supl (pairs m1) (fun sa =>
      ssum (n_states m1) (fun s' => Rabs (trans m1 (fst sa) (snd sa) s' - trans m2 (fst sa) (snd sa) s')))
  | Entrywise => supl (triples m1) (fun t =>
      trans m1 (fst (fst t)) (snd (fst t)) (snd t) - trans m2 (fst (fst t)) (snd (fst t)) (snd t))
  end.

(* A choice (gamma', gamma'', r', r'') in Omega: each is the source's or the target's. *)
Inductive side := Source | Target.
Record choice := { gamma_p : side; gamma_pp : side; r_p : side; r_pp : side }.

Definition pick (sd : side) (m1 m2 : mdp) : mdp := match sd with Source => m1 | Target => m2 end.

Definition reward_term (m1 m2 : mdp) (gp : side) : R :=
  reward_dist m1 m2 / (1 - discount (pick gp m1 m2)).
Definition trans_term (nrm : norm) (m1 m2 : mdp) (gpp rp : side) : R :=
  discount (pick gpp m1 m2) * reward_norm (pick rp m1 m2) /
  ((1 - discount (pick gpp m1 m2)) * (1 - discount (pick gpp m1 m2))) * trans_dist nrm m1 m2.
Definition gamma_term (m1 m2 : mdp) (rpp : side) : R :=
  Rabs (discount m1 - discount m2) / ((1 - discount m1) * (1 - discount m2)) * reward_norm (pick rpp m1 m2).

(* The right-hand side of Proposition 1 for a choice c:
   ||r1 - r2||/(1 - gamma') + gamma''||r'||/(1 - gamma'')^2 ||P1 - P2|| + |g1 - g2|/((1 - g1)(1 - g2)) ||r''||. *)
Definition prop1_rhs (nrm : norm) (m1 m2 : mdp) (c : choice) : R :=
  reward_term m1 m2 (gamma_p c) + trans_term nrm m1 m2 (gamma_pp c) (r_p c) + gamma_term m1 m2 (r_pp c).

(* The 6 orders in which the proof's chain can switch the components from M1's to M2's. *)
Inductive order := r_P_gamma | r_gamma_P | P_r_gamma | P_gamma_r | gamma_r_P | gamma_P_r.

(* The choice an order supports: gamma' is the discount when r changes, gamma'' and r' the
   discount and reward when P changes, r'' the reward when gamma changes.  The paper's proof
   uses r_P_gamma: (gamma1, gamma1, r2, r2). *)
Definition choice_of (o : order) : choice :=
  match o with
  | r_P_gamma => {| gamma_p := Source; gamma_pp := Source; r_p := Target; r_pp := Target |}
  | r_gamma_P => {| gamma_p := Source; gamma_pp := Target; r_p := Target; r_pp := Target |}
  | P_r_gamma => {| gamma_p := Source; gamma_pp := Source; r_p := Source; r_pp := Target |}
  | P_gamma_r => {| gamma_p := Target; gamma_pp := Source; r_p := Source; r_pp := Source |}
  | gamma_r_P => {| gamma_p := Target; gamma_pp := Target; r_p := Target; r_pp := Source |}
  | gamma_P_r => {| gamma_p := Target; gamma_pp := Target; r_p := Source; r_pp := Source |}
  end.

(* The auxiliary MDP (P_p, r_r, gamma_g) of the proof, on M1's S x A. *)
Definition corner (m1 m2 : mdp) (p r g : side) : mdp :=
  Build_mdp (n_states m1) (n_actions m1) (trans (pick p m1 m2)) (reward (pick r m1 m2)) (discount (pick g m1 m2)).

Definition same_shape (m1 m2 : mdp) : Prop := n_states m1 = n_states m2 /\ n_actions m1 = n_actions m2.

(* --- General tools. --- *)

Lemma pairs_same : forall m1 m2, same_shape m1 m2 -> pairs m1 = pairs m2.
Proof. intros m1 m2 [Hs Ha]. unfold pairs. rewrite Hs, Ha. reflexivity. Qed.

Lemma delta_nonneg : forall m1 m2, 0 <= Delta m1 m2.
Proof. intros; apply sup_dist_nonneg. Qed.

Lemma delta_triangle : forall m1 m2 m3, same_shape m1 m2 ->
  Delta m1 m3 <= Delta m1 m2 + Delta m2 m3.
Proof.
  intros m1 m2 m3 H. unfold Delta. rewrite <- (pairs_same m1 m2 H). apply sup_dist_triangle.
Qed.

Lemma ssum_abs_weighted : forall n a x d, (forall j, (j < n)%nat -> Rabs (x j) <= d) ->
  Rabs (ssum n (fun j => a j * x j)) <= d * ssum n (fun j => Rabs (a j)).
Proof.
  induction n as [|n IH]; intros a x d Hx; simpl; [rewrite Rabs_R0; lra|].
  eapply Rle_trans; [apply Rabs_triang|]. rewrite Rabs_mult.
  assert (Rabs (ssum n (fun j => a j * x j)) <= d * ssum n (fun j => Rabs (a j))) by (apply IH; intros; apply Hx; lia).
  assert (Rabs (a n) * Rabs (x n) <= Rabs (a n) * d) by (apply Rmult_le_compat_l; [apply Rabs_pos | apply Hx; lia]).
  lra.
Qed.

(* The perturbation lemma behind all three steps: ||Q1* - Q2*|| <= ||T2 Q1* - T1 Q1*|| / (1 - gamma2). *)
Lemma qstar_perturb : forall m1 m2, well_formed m1 -> well_formed m2 -> same_shape m1 m2 ->
  Delta m1 m2 <= sup_dist _ (pairs m1) (bellman m2 (Qstar m1)) (bellman m1 (Qstar m1)) / (1 - discount m2).
Proof.
  intros m1 m2 H1 H2 Hsh. unfold Delta. rewrite (pairs_same m1 m2 Hsh).
  eapply Rle_trans; [apply qstar_residual_bound; exact H2|].
  rewrite <- (pairs_same m1 m2 Hsh).
  rewrite (sup_dist_ext _ _ (bellman m2 (Qstar m1)) (bellman m2 (Qstar m1)) (Qstar m1) (bellman m1 (Qstar m1)));
    [right; reflexivity | reflexivity |].
  intros i Hi. symmetry. apply qstar_fixed_point; assumption.
Qed.

(* Bounding a sup distance entry by entry. *)
Lemma sup_dist_le : forall m u v d, 0 <= d ->
  (forall s a, (s < n_states m)%nat -> (a < n_actions m)%nat -> Rabs (u (s, a) - v (s, a)) <= d) ->
  sup_dist _ (pairs m) u v <= d.
Proof.
  intros m u v d Hd H. apply supl_le; [exact Hd|]. intros [s a] Hin. apply in_pairs in Hin as [Hs Ha]. apply H; auto.
Qed.

Lemma div_le_compat : forall a b c, a <= b -> 0 < c -> a / c <= b / c.
Proof. intros a b c H Hc. unfold Rdiv. apply Rmult_le_compat_r; [left; apply Rinv_0_lt_compat|]; assumption. Qed.

(* |max_a Q*(s', a)| <= ||r|| / (1 - gamma). *)
Lemma vmax_qstar_bound : forall m s, well_formed m -> (s < n_states m)%nat ->
  Rabs (vmax m (Qstar m) s) <= reward_norm m / (1 - discount m).
Proof.
  intros m s Hwf Hs. eapply Rle_trans; [apply vmax_abs_le; [apply Hwf | exact Hs]|]. apply qstar_norm_bound; exact Hwf.
Qed.

Lemma reward_norm_nonneg : forall m, 0 <= reward_norm m.
Proof. intros; apply supl_nonneg. Qed.

(* --- The three one-component bounds the proof cites (Csaji 2008). --- *)

(* Rewards differ: ||Q*(P,r1,g) - Q*(P,r2,g)|| <= ||r1 - r2|| / (1 - g).  Well-formedness does
   not involve r, so one hypothesis covers both MDPs. *)
Theorem prop1_reward_step : forall nS nA P r1 r2 g,
  well_formed (Build_mdp nS nA P r1 g) ->
  Delta (Build_mdp nS nA P r1 g) (Build_mdp nS nA P r2 g) <=
  reward_dist (Build_mdp nS nA P r1 g) (Build_mdp nS nA P r2 g) / (1 - g).
Proof.
  intros nS nA P r1 r2 g H1. set (m1 := Build_mdp nS nA P r1 g). set (m2 := Build_mdp nS nA P r2 g).
  assert (H2 : well_formed m2) by exact H1.
  eapply Rle_trans; [apply qstar_perturb; auto; split; reflexivity|]. simpl discount.
  pose proof H1 as (_ & Hg & _). apply div_le_compat; [|simpl in Hg; lra].
  apply sup_dist_le; [apply supl_nonneg|]. intros s a Hs Ha.
  unfold bellman; simpl. replace (r2 s a + g * ssum nS (fun s' => P s a s' * vmax m2 (Qstar m1) s') -
    (r1 s a + g * ssum nS (fun s' => P s a s' * vmax m1 (Qstar m1) s'))) with (-(r1 s a - r2 s a))
    by (unfold vmax; simpl; ring).
  rewrite Rabs_Ropp. apply (supl_ge (pairs m1) (fun sa => r1 (fst sa) (snd sa) - r2 (fst sa) (snd sa)) (s, a)).
  apply in_pairs; auto.
Qed.

(* Transitions differ: ||Q*(P1,r,g) - Q*(P2,r,g)|| <= g ||r|| / (1 - g)^2 * ||P1 - P2||_induced. *)
Theorem prop1_transition_step : forall nS nA P1 P2 r g,
  well_formed (Build_mdp nS nA P1 r g) -> well_formed (Build_mdp nS nA P2 r g) ->
  Delta (Build_mdp nS nA P1 r g) (Build_mdp nS nA P2 r g) <=
  g * reward_norm (Build_mdp nS nA P1 r g) / ((1 - g) * (1 - g)) *
  trans_dist Induced (Build_mdp nS nA P1 r g) (Build_mdp nS nA P2 r g).
Proof.
  intros nS nA P1 P2 r g H1 H2. set (m1 := Build_mdp nS nA P1 r g). set (m2 := Build_mdp nS nA P2 r g).
  pose proof H1 as (HA & Hg & _). simpl in HA, Hg.
  set (B := reward_norm m1 / (1 - g)). set (TD := trans_dist Induced m1 m2).
  assert (HB : 0 <= B) by (apply div_nonneg; [apply reward_norm_nonneg | lra]).
  assert (HTD : 0 <= TD) by apply supl_nonneg.
  eapply Rle_trans; [apply qstar_perturb; auto; split; reflexivity|]. simpl discount.
  replace (g * reward_norm m1 / ((1 - g) * (1 - g)) * TD) with (g * B * TD / (1 - g)) by (unfold B; field; lra).
  apply div_le_compat; [|lra].
  apply sup_dist_le; [apply Rmult_le_pos; [apply Rmult_le_pos|]; lra|]. intros s a Hs Ha.
  unfold bellman; simpl.
  replace (r s a + g * ssum nS (fun s' => P2 s a s' * vmax m2 (Qstar m1) s') -
    (r s a + g * ssum nS (fun s' => P1 s a s' * vmax m1 (Qstar m1) s')))
    with (g * ssum nS (fun s' => (P2 s a s' - P1 s a s') * vmax m1 (Qstar m1) s')).
  2:{ unfold vmax; simpl. rewrite <- (ssum_ext _ (fun s' => P2 s a s' * amax (nA - 1) (fun a0 => Qstar m1 (s', a0)) -
        P1 s a s' * amax (nA - 1) (fun a0 => Qstar m1 (s', a0)))) by (intros; ring).
      rewrite <- ssum_minus. ring. }
  rewrite Rabs_mult, (Rabs_pos_eq g) by lra. rewrite Rmult_assoc. apply Rmult_le_compat_l; [lra|].
  eapply Rle_trans; [apply (ssum_abs_weighted _ _ _ B)|].
  - intros s' Hs'. apply vmax_qstar_bound; [exact H1 | exact Hs'].
  - apply Rmult_le_compat_l; [exact HB|].
    eapply Rle_trans; [|apply (supl_ge (pairs m1) _ (s, a)); apply in_pairs; auto]. simpl.
    rewrite Rabs_pos_eq.
    + right. apply ssum_ext. intros j _. apply Rabs_minus_sym.
    + clear. induction nS as [|n IH]; simpl; [lra|]. pose proof (Rabs_pos (P1 s a n - P2 s a n)). lra.
Qed.

(* Discounts differ: ||Q*(P,r,g1) - Q*(P,r,g2)|| <= |g1 - g2| / ((1 - g1)(1 - g2)) * ||r||. *)
Theorem prop1_discount_step : forall nS nA P r g1 g2,
  well_formed (Build_mdp nS nA P r g1) -> well_formed (Build_mdp nS nA P r g2) ->
  Delta (Build_mdp nS nA P r g1) (Build_mdp nS nA P r g2) <=
  Rabs (g1 - g2) / ((1 - g1) * (1 - g2)) * reward_norm (Build_mdp nS nA P r g1).
Proof.
  intros nS nA P r g1 g2 H1 H2. set (m1 := Build_mdp nS nA P r g1). set (m2 := Build_mdp nS nA P r g2).
  pose proof H1 as (HA & Hg1 & HP & Hsum). pose proof H2 as (_ & Hg2 & _). simpl in *.
  set (B := reward_norm m1 / (1 - g1)).
  assert (HB : 0 <= B) by (apply div_nonneg; [apply reward_norm_nonneg | lra]).
  eapply Rle_trans; [apply qstar_perturb; auto; split; reflexivity|]. simpl discount.
  replace (Rabs (g1 - g2) / ((1 - g1) * (1 - g2)) * reward_norm m1) with (Rabs (g1 - g2) * B / (1 - g2))
    by (unfold B; field; lra).
  apply div_le_compat; [|lra].
  apply sup_dist_le; [apply Rmult_le_pos; [apply Rabs_pos | exact HB]|]. intros s a Hs Ha.
  unfold bellman; simpl.
  replace (r s a + g2 * ssum nS (fun s' => P s a s' * vmax m2 (Qstar m1) s') -
    (r s a + g1 * ssum nS (fun s' => P s a s' * vmax m1 (Qstar m1) s')))
    with ((g2 - g1) * ssum nS (fun s' => P s a s' * vmax m1 (Qstar m1) s')) by (unfold vmax; simpl; ring).
  rewrite Rabs_mult, Rabs_minus_sym. apply Rmult_le_compat_l; [apply Rabs_pos|].
  rewrite <- (Rmult_1_r B), <- (Hsum s a Hs Ha). apply ssum_weighted_bound.
  - intros; apply HP; auto.
  - intros s' Hs'. apply vmax_qstar_bound; [exact H1 | exact Hs'].
Qed.

(* --- The corrected Proposition 1. --- *)

(* Well-formedness only involves P and gamma (and |A| >= 1): a corner built from a
   well-formed MDP's P and another's gamma is well formed. *)
Lemma wf_mix : forall nS nA P r g P' r' g' r'',
  well_formed (Build_mdp nS nA P r g) -> well_formed (Build_mdp nS nA P' r' g') ->
  well_formed (Build_mdp nS nA P r'' g').
Proof. intros nS nA P r g P' r' g' r'' (HA & _ & HP & HS) (_ & Hg & _). repeat split; auto; apply Hg. Qed.

Lemma chain3 : forall a b c d x y z, same_shape a b -> same_shape b c ->
  Delta a b <= x -> Delta b c <= y -> Delta c d <= z -> Delta a d <= x + y + z.
Proof.
  intros a b c d x y z Hab Hbc H1 H2 H3.
  assert (same_shape a c) by (destruct Hab, Hbc; split; congruence).
  pose proof (delta_triangle a b d Hab). pose proof (delta_triangle b c d Hbc). lra.
Qed.

(* Proposition 1, corrected: for every pair of well-formed finite MDPs on the same S x A and
   every order o of the proof's chain, Delta(M1, M2) <= the right-hand side with the
   (gamma', gamma'', r', r'') = choice_of o that this order supports, with the induced norm. *)
Theorem prop1_ordered : forall m1 m2 (o : order), same_shape m1 m2 -> well_formed m1 -> well_formed m2 ->
  Delta m1 m2 <= prop1_rhs Induced m1 m2 (choice_of o).
Proof.
  intros [nS nA P1 r1 g1] [nS' nA' P2 r2 g2] o [Hs Ha] H1 H2. simpl in Hs, Ha. subst nS' nA'.
  assert (W : forall P r g, In P [P1; P2] -> In g [g1; g2] -> well_formed (Build_mdp nS nA P r g)).
  { intros P r g HP Hg. simpl in HP, Hg.
    destruct HP as [<-|[<-|[]]], Hg as [<-|[<-|[]]]; eapply wf_mix; eassumption. }
  assert (Sh : forall P r g P' r' g', same_shape (Build_mdp nS nA P r g) (Build_mdp nS nA P' r' g'))
    by (intros; split; reflexivity).
  (* Along an order: the two intermediate corners b and c, then one step theorem per edge. *)
  destruct o;
    [ eapply Rle_trans; [apply (chain3 _ (Build_mdp nS nA P1 r2 g1) (Build_mdp nS nA P2 r2 g1)); try apply Sh|]
    | eapply Rle_trans; [apply (chain3 _ (Build_mdp nS nA P1 r2 g1) (Build_mdp nS nA P1 r2 g2)); try apply Sh|]
    | eapply Rle_trans; [apply (chain3 _ (Build_mdp nS nA P2 r1 g1) (Build_mdp nS nA P2 r2 g1)); try apply Sh|]
    | eapply Rle_trans; [apply (chain3 _ (Build_mdp nS nA P2 r1 g1) (Build_mdp nS nA P2 r1 g2)); try apply Sh|]
    | eapply Rle_trans; [apply (chain3 _ (Build_mdp nS nA P1 r1 g2) (Build_mdp nS nA P1 r2 g2)); try apply Sh|]
    | eapply Rle_trans; [apply (chain3 _ (Build_mdp nS nA P1 r1 g2) (Build_mdp nS nA P2 r1 g2)); try apply Sh|] ];
    try (apply prop1_reward_step; apply W; simpl; tauto);
    try (apply prop1_transition_step; apply W; simpl; tauto);
    try (apply prop1_discount_step; apply W; simpl; tauto).
  all: unfold prop1_rhs, reward_term, trans_term, gamma_term, reward_dist, reward_norm, trans_dist, pairs; simpl; lra.
Qed.

(* --- The proof's chain, step by step (what the prop1.chain and prop1.step certificates state). --- *)

Inductive component := Comp_r | Comp_P | Comp_gamma.

(* The bound the proof cites for one step from MDP a to MDP b that differ in component k only,
   with the discount and rewards of a. *)
Definition step_bound (nrm : norm) (k : component) (a b : mdp) : R :=
  match k with
  | Comp_r => reward_dist a b / (1 - discount a)
  | Comp_P => discount a * reward_norm a / ((1 - discount a) * (1 - discount a)) * trans_dist nrm a b
  | Comp_gamma => Rabs (discount a - discount b) / ((1 - discount a) * (1 - discount b)) * reward_norm a
  end.

(* The sum of the three step bounds along an order, from M1 = corner S S S to M2 = corner T T T. *)
Definition chain_bound (nrm : norm) (m1 m2 : mdp) (o : order) : R :=
  let C := corner m1 m2 in
  match o with
  | r_P_gamma => step_bound nrm Comp_r (C Source Source Source) (C Source Target Source) +
                 step_bound nrm Comp_P (C Source Target Source) (C Target Target Source) +
                 step_bound nrm Comp_gamma (C Target Target Source) (C Target Target Target)
  | r_gamma_P => step_bound nrm Comp_r (C Source Source Source) (C Source Target Source) +
                 step_bound nrm Comp_gamma (C Source Target Source) (C Source Target Target) +
                 step_bound nrm Comp_P (C Source Target Target) (C Target Target Target)
  | P_r_gamma => step_bound nrm Comp_P (C Source Source Source) (C Target Source Source) +
                 step_bound nrm Comp_r (C Target Source Source) (C Target Target Source) +
                 step_bound nrm Comp_gamma (C Target Target Source) (C Target Target Target)
  | P_gamma_r => step_bound nrm Comp_P (C Source Source Source) (C Target Source Source) +
                 step_bound nrm Comp_gamma (C Target Source Source) (C Target Source Target) +
                 step_bound nrm Comp_r (C Target Source Target) (C Target Target Target)
  | gamma_r_P => step_bound nrm Comp_gamma (C Source Source Source) (C Source Source Target) +
                 step_bound nrm Comp_r (C Source Source Target) (C Source Target Target) +
                 step_bound nrm Comp_P (C Source Target Target) (C Target Target Target)
  | gamma_P_r => step_bound nrm Comp_gamma (C Source Source Source) (C Source Source Target) +
                 step_bound nrm Comp_P (C Source Source Target) (C Target Source Target) +
                 step_bound nrm Comp_r (C Target Source Target) (C Target Target Target)
  end.

(* The chain's sum is the right-hand side of Proposition 1 for the order's choice. *)
Lemma chain_bound_rhs : forall nrm m1 m2 o, same_shape m1 m2 ->
  chain_bound nrm m1 m2 o = prop1_rhs nrm m1 m2 (choice_of o).
Proof.
  intros nrm [nS nA P1 r1 g1] [nS' nA' P2 r2 g2] o [Hs Ha]. simpl in Hs, Ha. subst nS' nA'.
  destruct o, nrm;
    unfold chain_bound, step_bound, prop1_rhs, reward_term, trans_term, gamma_term, reward_dist, reward_norm,
      trans_dist, triples, pairs; simpl; ring.
Qed.

Lemma delta_refl : forall m, Delta m m = 0.
Proof.
  intros m. unfold Delta, sup_dist. apply Rle_antisym; [|apply supl_nonneg].
  apply supl_le; [lra|]. intros i _. rewrite Rminus_diag_eq, Rabs_R0 by reflexivity. lra.
Qed.
