(* Proposition 1 as printed is false, proven on two explicit MDP pairs (the data of
   examples/omega-counterexample.json and examples/entrywise-counterexample.json).  Q* of
   each MDP is proven exactly (a rational table with zero Bellman residual, Data.v), so Delta
   is computed from [Qstar] itself, not assumed.
   - "for all (gamma', gamma'', r', r'') in Omega": with gamma' = gamma1 and r'' = r1 the
     right-hand side is 1 while Delta = 10.  No order of the proof's chain uses gamma' = gamma1
     together with r'' = r1 (Prop1.v, choice_of).
   - The entrywise reading of ||P1 - P2||: the bound is 1/2 for every choice and every order,
     while Delta = 1.  With the induced (row-sum) norm it holds (prop1_ordered). *)
From Coq Require Import Reals Lra QArith ZArith List.
From TTQL Require Import Bellman Existence Prop1 Data Chain.
Import ListNotations.
Open Scope Z_scope.

(* --- examples/omega-counterexample.json: one state, one action. --- *)

Definition omega_source : mdpZ := {| z_states := 1; z_actions := 1;
  z_trans := [[mkrow 1 [1]]]; z_reward := [mkrow 1 [0]]; z_discount := 0 |}.
Definition omega_target : mdpZ := {| z_states := 1; z_actions := 1;
  z_trans := [[mkrow 1 [1]]]; z_reward := [mkrow 1 [1]]; z_discount := 9 # 10 |}.
Definition omega_q1 : tableZ := {| t_den := 1; t_rows := [[0]] |}.   (* Q1* = 0 *)
Definition omega_q2 : tableZ := {| t_den := 1; t_rows := [[10]] |}.  (* Q2* = 1/(1 - 0.9) = 10 *)

(* gamma' = gamma1 and r'' = r1 (gamma'' and r' do not matter here: P1 = P2). *)
Definition omega_choice : choice := {| gamma_p := Source; gamma_pp := Source; r_p := Source; r_pp := Source |}.

Lemma omega_enclosure : pair_enclosure omega_source omega_target 10 10 (pair_normsZ omega_source omega_target).
Proof. apply (pair_enclosure_of _ _ omega_q1 omega_q2 0 0); vm_compute; reflexivity. Qed.

Theorem omega_values :
  Delta (mdp_ofZ omega_source) (mdp_ofZ omega_target) = 10%R /\
  prop1_rhs Induced (mdp_ofZ omega_source) (mdp_ofZ omega_target) omega_choice = 1%R.
Proof.
  pose proof (pair_enclosure_delta _ _ _ _ _ omega_enclosure) as H. rewrite Q2R_make in H. split.
  - simpl in H. lra.
  - rewrite <- (prop1_rhsN_spec _ _ _ _ _ _ _ omega_enclosure). vm_compute. field.
Qed.

Theorem prop1_forall_omega_false : ~ (forall m1 m2 (c : choice), same_shape m1 m2 ->
  well_formed m1 -> well_formed m2 -> (Delta m1 m2 <= prop1_rhs Induced m1 m2 c)%R).
Proof.
  intro H. destruct omega_values as [Hd Hr].
  pose proof (H (mdp_ofZ omega_source) (mdp_ofZ omega_target) omega_choice) as H'.
  rewrite Hd, Hr in H'.
  assert (10 <= 1)%R; [|lra].
  apply H'; [split; reflexivity | apply check_wfZ_sound; vm_compute; reflexivity ..].
Qed.

(* --- examples/entrywise-counterexample.json: 9 states, 1 action, gamma = 1/2. --- *)

(* From state 0 the source moves uniformly to the rewarding absorbing states 1..4, the target
   to the non-rewarding absorbing states 5..8. *)
Definition absorbing (s : nat) : row := mkrow 1 (map (fun j => if Nat.eqb j s then 1 else 0) (seq 0 9)).
Definition entry_rewards : list row := map (fun s => mkrow 1 [if andb (Nat.leb 1 s) (Nat.leb s 4) then 1 else 0]) (seq 0 9).
Definition entry_source : mdpZ := {| z_states := 9; z_actions := 1;
  z_trans := [mkrow 4 [0; 1; 1; 1; 1; 0; 0; 0; 0]] :: map (fun s => [absorbing s]) (seq 1 8);
  z_reward := entry_rewards; z_discount := 1 # 2 |}.
Definition entry_target : mdpZ := {| z_states := 9; z_actions := 1;
  z_trans := [mkrow 4 [0; 0; 0; 0; 0; 1; 1; 1; 1]] :: map (fun s => [absorbing s]) (seq 1 8);
  z_reward := entry_rewards; z_discount := 1 # 2 |}.
(* Q* = r + gamma max Q*(next): 2 on the rewarding states, 0 on the others, 1 (source) or 0
   (target) at state 0. *)
Definition entry_q1 : tableZ := {| t_den := 1; t_rows := [[1]; [2]; [2]; [2]; [2]; [0]; [0]; [0]; [0]] |}.
Definition entry_q2 : tableZ := {| t_den := 1; t_rows := [[0]; [2]; [2]; [2]; [2]; [0]; [0]; [0]; [0]] |}.

Lemma entry_enclosure : pair_enclosure entry_source entry_target 1 1 (pair_normsZ entry_source entry_target).
Proof. apply (pair_enclosure_of _ _ entry_q1 entry_q2 0 0); vm_compute; reflexivity. Qed.

(* Delta = 1, and the entrywise bound is 1/2 for every choice of (gamma', gamma'', r', r''). *)
Theorem entrywise_values : forall c,
  Delta (mdp_ofZ entry_source) (mdp_ofZ entry_target) = 1%R /\
  prop1_rhs Entrywise (mdp_ofZ entry_source) (mdp_ofZ entry_target) c = (1 / 2)%R.
Proof.
  intros c. pose proof (pair_enclosure_delta _ _ _ _ _ entry_enclosure) as H. rewrite Q2R_make in H. split.
  - simpl in H. lra.
  - rewrite <- (prop1_rhsN_spec _ _ _ _ _ _ _ entry_enclosure).
    destruct c as [[|] [|] [|] [|]]; vm_compute; field.
Qed.

(* Even the corrected, ordered Proposition 1 fails under the entrywise reading. *)
Theorem prop1_entrywise_false : ~ (forall m1 m2 (o : order), same_shape m1 m2 ->
  well_formed m1 -> well_formed m2 -> (Delta m1 m2 <= prop1_rhs Entrywise m1 m2 (choice_of o))%R).
Proof.
  intro H. destruct (entrywise_values (choice_of r_P_gamma)) as [Hd Hr].
  pose proof (H (mdp_ofZ entry_source) (mdp_ofZ entry_target) r_P_gamma) as H'.
  rewrite Hd, Hr in H'.
  assert (1 <= 1 / 2)%R; [|lra].
  apply H'; [split; reflexivity | apply check_wfZ_sound; vm_compute; reflexivity ..].
Qed.
