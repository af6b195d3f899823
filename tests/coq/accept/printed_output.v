(* A script whose commands print: coqc's output is never parsed, so none of it can be read as
   an axiom (the old Print Assumptions scan rejected Extraction's lines, which start with a letter). *)
From Coq Require Import QArith Extraction.
Definition two : Q := 1 + 1.
Compute two.
Time Eval vm_compute in two.
Print two.
About two.
Theorem two_pos : (0 < two)%Q.
Proof. reflexivity. Qed.
Print Assumptions two_pos.
Extraction two.
