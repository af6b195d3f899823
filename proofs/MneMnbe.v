(* Section "Discussion for Error Ratio Safe Condition": MNE(Q) <= MNBE(Q) / (1 - gamma).
   The paper writes the Bellman operator as r - gamma E max Q; the proof only works with the
   usual r + gamma E max Q, which is what [bellman] is. *)
From Coq Require Import Reals Lra List.
From TTQL Require Import Finite Residual Bellman Existence.
Open Scope R_scope.

Definition mne (m : mdp) (qstar q : nat * nat -> R) : R :=
  supl (pairs m) (fun sa => q sa - qstar sa).

Definition mnbe (m : mdp) (q : nat * nat -> R) : R :=
  supl (pairs m) (fun sa => q sa - bellman m q sa).

(* The same inequality for any fixed point qstar of the operator. *)
Theorem mne_le_mnbe_fixed : forall m qstar q, well_formed m ->
  is_fixed_point _ (pairs m) (bellman m) qstar ->
  mne m qstar q <= mnbe m q / (1 - discount m).
Proof.
  intros m qs q Hwf Hfix.
  assert (E : mnbe m q = sup_dist _ (pairs m) (bellman m q) q).
  { unfold mnbe, sup_dist. clear Hfix Hwf. induction (pairs m) as [|i t IH]; simpl; [reflexivity|].
    rewrite IH, Rabs_minus_sym. reflexivity. }
  rewrite E. apply bellman_residual_bound; assumption.
Qed.

(* MNE(Q) = ||Q - Q*|| <= MNBE(Q) / (1 - gamma) for every well-formed finite MDP and every Q. *)
Theorem mne_le_mnbe : forall m q, well_formed m -> mne m (Qstar m) q <= mnbe m q / (1 - discount m).
Proof. intros m q Hwf. apply mne_le_mnbe_fixed; [exact Hwf | apply qstar_fixed_point; exact Hwf]. Qed.
