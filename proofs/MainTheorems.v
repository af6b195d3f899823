(* The theorems that scripts/check-coq.sh passes to Print Assumptions (allowlist:
   proofs/assumptions-allowlist.txt). *)
From TTQL Require Import Residual Bellman MneMnbe SumInt Theorem3 QBellman.
Print Assumptions residual_bound.
Print Assumptions fixed_point_unique.
Print Assumptions bellman_contraction.
Print Assumptions bellman_residual_bound.
Print Assumptions bellman_fixed_point_unique.
Print Assumptions mne_le_mnbe.
Print Assumptions sumint.
Print Assumptions sumint_fails_2_1.
Print Assumptions thm3_middle.
Print Assumptions thm3_final.
Print Assumptions thm3_middle_fails_n1.
Print Assumptions thm3_middle_fails_n2.
Print Assumptions thm3_middle_c0_small.
Print Assumptions qstar_certified.
