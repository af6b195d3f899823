(* The shape checks reject data whose lists are longer or shorter than the index set says:
   without them an extra column in a row of P would be ignored and the data would not be what
   the certificate claims.  Compiled by tests/coq_scripts.sh through scripts/check-coq.sh. *)
From Coq Require Import QArith ZArith List.
From TTQL Require Import QBellman Data.
Import ListNotations.

(* 2 states, 1 action: P(.|0) = (1, 0), P(.|1) = (0, 1), r = (1, 0), gamma = 1/2, Q* = (2, 0). *)
Definition good : mdpQ := {| q_states := 2; q_actions := 1;
  q_trans := [[[1; 0]]; [[0; 1]]]; q_reward := [[1]; [0]]; q_discount := 1 # 2 |}.
Definition extra_column : mdpQ := {| q_states := 2; q_actions := 1;
  q_trans := [[[1; 0; 0]]; [[0; 1]]]; q_reward := [[1]; [0]]; q_discount := 1 # 2 |}.
Definition missing_row : mdpQ := {| q_states := 2; q_actions := 1;
  q_trans := [[[1; 0]]]; q_reward := [[1]; [0]]; q_discount := 1 # 2 |}.
Definition extra_action : mdpQ := {| q_states := 2; q_actions := 1;
  q_trans := [[[1; 0]; [0; 1]]; [[0; 1]]]; q_reward := [[1]; [0]]; q_discount := 1 # 2 |}.
Definition extra_reward : mdpQ := {| q_states := 2; q_actions := 1;
  q_trans := [[[1; 0]]; [[0; 1]]]; q_reward := [[1; 5]; [0]]; q_discount := 1 # 2 |}.

Example good_is_well_formed : check_well_formed good = true. Proof. vm_compute. reflexivity. Qed.
Example extra_column_rejected : check_well_formed extra_column = false. Proof. vm_compute. reflexivity. Qed.
Example missing_row_rejected : check_well_formed missing_row = false. Proof. vm_compute. reflexivity. Qed.
Example extra_action_rejected : check_well_formed extra_action = false. Proof. vm_compute. reflexivity. Qed.
Example extra_reward_rejected : check_well_formed extra_reward = false. Proof. vm_compute. reflexivity. Qed.
Example witness_ok : check_bellman_fixed good [[2]; [0]] = true. Proof. vm_compute. reflexivity. Qed.
Example witness_extra_column_rejected : check_bellman_fixed good [[2; 9]; [0]] = false. Proof. vm_compute. reflexivity. Qed.

(* The same for the integer-row data of the per-pair developments. *)
Open Scope Z_scope.
Definition goodZ : mdpZ := {| z_states := 2; z_actions := 1;
  z_trans := [[mkrow 1 [1; 0]]; [mkrow 1 [0; 1]]]; z_reward := [mkrow 1 [1]; mkrow 1 [0]]; z_discount := (1 # 2)%Q |}.
Definition extra_columnZ : mdpZ := {| z_states := 2; z_actions := 1;
  z_trans := [[mkrow 1 [1; 0; 0]]; [mkrow 1 [0; 1]]]; z_reward := [mkrow 1 [1]; mkrow 1 [0]]; z_discount := (1 # 2)%Q |}.
Definition extra_rewardZ : mdpZ := {| z_states := 2; z_actions := 1;
  z_trans := [[mkrow 1 [1; 0]]; [mkrow 1 [0; 1]]]; z_reward := [mkrow 1 [1; 5]; mkrow 1 [0]]; z_discount := (1 # 2)%Q |}.
Definition not_summing_to_oneZ : mdpZ := {| z_states := 2; z_actions := 1;
  z_trans := [[mkrow 2 [1; 0]]; [mkrow 1 [0; 1]]]; z_reward := [mkrow 1 [1]; mkrow 1 [0]]; z_discount := (1 # 2)%Q |}.

Example goodZ_is_well_formed : check_wfZ goodZ = true. Proof. vm_compute. reflexivity. Qed.
Example extra_columnZ_rejected : check_wfZ extra_columnZ = false. Proof. vm_compute. reflexivity. Qed.
Example extra_rewardZ_rejected : check_wfZ extra_rewardZ = false. Proof. vm_compute. reflexivity. Qed.
Example not_summing_to_oneZ_rejected : check_wfZ not_summing_to_oneZ = false. Proof. vm_compute. reflexivity. Qed.
(* The exact Q* (2, 0) has radius 0; the table (2, 1) does not. *)
Example exact_witness : qstar_within goodZ {| t_den := 1; t_rows := [[2]; [0]] |} 0%Q = true.
Proof. vm_compute. reflexivity. Qed.
Example wrong_witness : qstar_within goodZ {| t_den := 1; t_rows := [[2]; [1]] |} 0%Q = false.
Proof. vm_compute. reflexivity. Qed.
