(* What Coq proves about "Target Transfer Q-Learning and Its Convergence Analysis" (AAAI 2019),
   result by result in the paper's numbering.  Each theorem below restates a library theorem in
   full and is proven by it; scripts/check-coq.sh runs Print Assumptions on each (only the four
   axioms of the standard library's classical reals may appear) and tests/coq_paper_names.sh
   checks that this file defines exactly these theorems.

   Notation.  An MDP [m : mdp] (Bellman.v) has |S| = n_states m, |A| = n_actions m, P(s'|s,a) =
   trans m s a s', r(s,a) = reward m s a, gamma = discount m; [well_formed m] is |A| >= 1,
   0 <= gamma < 1 and every P(.|s,a) a probability vector.  Q-functions are nat * nat -> R,
   compared on S x A = pairs m; ||.|| is the sup norm (sup_dist, supl).  [bellman m] is the
   optimality operator (T q)(s,a) = r(s,a) + gamma sum_s' P(s'|s,a) max_a' q(s',a').
   [Qstar m] is the limit of value iteration (Existence.v), [Delta m1 m2] = ||Qstar m1 - Qstar m2||.
   In Theorems 1-3, c_i = gamma beta_i and c = gamma beta*; alpha_n, w_k and S_n = sum_k w_k^2
   are the paper's products (RatesDefs.v). *)
From Coq Require Import Reals List.
From TTQL Require Import Finite Residual Bellman Existence MneMnbe Prop1 Prop1Refuted SumInt RatesDefs
  Theorem1 Theorem2 Theorem3.
Open Scope R_scope.

(* ===== Background: Q* exists and is unique. =====
   The paper takes the fixed point for granted ("by contraction mapping theorem").  Proven: for
   every well-formed finite MDP, value iteration converges to a fixed point of T, and every
   fixed point equals it on S x A. *)
Theorem qstar_exists : forall m, well_formed m ->
  is_fixed_point _ (pairs m) (bellman m) (Qstar m) /\
  forall q, is_fixed_point _ (pairs m) (bellman m) q ->
    forall s a, (s < n_states m)%nat -> (a < n_actions m)%nat -> q (s, a) = Qstar m (s, a).
Proof. exact Existence.qstar_exists. Qed.

(* ===== Proposition 1: Delta(M1, M2) against the components of the two MDPs. =====
   The three one-component bounds the proof cites from Csaji (2008), with ||P1 - P2|| read as
   the induced (row-sum) norm max_{s,a} sum_s' |P1(s'|s,a) - P2(s'|s,a)|: proven. *)
Theorem prop1_reward_step : forall nS nA P r1 r2 g,
  well_formed (Build_mdp nS nA P r1 g) ->
  Delta (Build_mdp nS nA P r1 g) (Build_mdp nS nA P r2 g) <=
  reward_dist (Build_mdp nS nA P r1 g) (Build_mdp nS nA P r2 g) / (1 - g).
Proof. exact Prop1.prop1_reward_step. Qed.

Theorem prop1_transition_step : forall nS nA P1 P2 r g,
  well_formed (Build_mdp nS nA P1 r g) -> well_formed (Build_mdp nS nA P2 r g) ->
  Delta (Build_mdp nS nA P1 r g) (Build_mdp nS nA P2 r g) <=
  g * reward_norm (Build_mdp nS nA P1 r g) / ((1 - g) * (1 - g)) *
  trans_dist Induced (Build_mdp nS nA P1 r g) (Build_mdp nS nA P2 r g).
Proof. exact Prop1.prop1_transition_step. Qed.

Theorem prop1_discount_step : forall nS nA P r g1 g2,
  well_formed (Build_mdp nS nA P r g1) -> well_formed (Build_mdp nS nA P r g2) ->
  Delta (Build_mdp nS nA P r g1) (Build_mdp nS nA P r g2) <=
  Rabs (g1 - g2) / ((1 - g1) * (1 - g2)) * reward_norm (Build_mdp nS nA P r g1).
Proof. exact Prop1.prop1_discount_step. Qed.

(* Proposition 1 corrected.  The paper claims the bound
     ||r1 - r2||/(1 - gamma') + gamma'' ||r'||/(1 - gamma'')^2 ||P1 - P2|| + |g1 - g2|/((1 - g1)(1 - g2)) ||r''||
   "for all (gamma', gamma'', r', r'') in Omega".  Its proof changes r, P and gamma one at a
   time; along each of the 6 orders o the triangle inequality and the three steps give the
   bound for exactly one choice, choice_of o (Prop1.v): gamma' is the discount when r
   changes, gamma'' and r' the discount and reward when P changes, r'' the reward when gamma
   changes.  Proven for every pair of well-formed finite MDPs on the same S x A. *)
Theorem prop1_ordered : forall m1 m2 (o : order), same_shape m1 m2 -> well_formed m1 -> well_formed m2 ->
  Delta m1 m2 <= prop1_rhs Induced m1 m2 (choice_of o).
Proof. exact Prop1.prop1_ordered. Qed.

(* Refuted: the bound for all of Omega.  The pair of examples/omega-counterexample.json (one
   state, one action; gamma1 = 0, r1 = 0; gamma2 = 0.9, r2 = 1) with gamma' = gamma1 and
   r'' = r1: Delta = 10 > 1 = the right-hand side (Prop1Refuted.omega_values).  The proof's
   "without loss of generality gamma1 <= gamma2, ||r2|| <= ||r1||" does not cover it. *)
Theorem prop1_forall_omega_false : ~ (forall m1 m2 (c : choice), same_shape m1 m2 ->
  well_formed m1 -> well_formed m2 -> Delta m1 m2 <= prop1_rhs Induced m1 m2 c).
Proof. exact Prop1Refuted.prop1_forall_omega_false. Qed.

(* Refuted: the entrywise reading ||P1 - P2|| = max_{s,a,s'} |P1 - P2|, even for the ordered
   choices.  The pair of examples/entrywise-counterexample.json has Delta = 1 while the bound
   is 1/2 for every choice (Prop1Refuted.entrywise_values). *)
Theorem prop1_entrywise_false : ~ (forall m1 m2 (o : order), same_shape m1 m2 ->
  well_formed m1 -> well_formed m2 -> Delta m1 m2 <= prop1_rhs Entrywise m1 m2 (choice_of o)).
Proof. exact Prop1Refuted.prop1_entrywise_false. Qed.

(* ===== Lemma 1 (weighted Hoeffding inequality). =====
   Probabilistic; not formalized.  The project's audit (docs/experiments.md) finds Theorem 1
   violated because this step drops Hoeffding's range (b - a)^2 and a union bound over (s, a). *)

(* ===== Theorem 1: E_n <= alpha_n E_1 + sqrt(ln(1/delta) S_n / 2) with probability 1 - delta. =====
   Its deterministic part, proven: for the proof's recursion
     Q_(n+1)(s,a) = n/(n+1) Q_n(s,a) + 1/(n+1) (r(s,a) + gamma max_a' Q'_n(s'_n, a'))
   with targets MNE(Q'_n) <= beta_n E_n, 0 <= beta_n (the paper's 0 <= beta_n <= 1 implies it),
     E_n <= alpha_n E_1 + sum_{k=0}^{n-2} w_k ||noise_(n-1-k)||,
   noise_j(s,a) = gamma max Q*(s'_j) - gamma E_s' max Q*(s'), the paper's x(s') - E x(s'). *)
Theorem thm1_unrolled : forall (m : mdp) (Q Qt : nat -> nat * nat -> R) (next : nat -> nat * nat -> nat) (beta : nat -> R),
  well_formed m ->
  (forall j sa, In sa (pairs m) -> (next j sa < n_states m)%nat) ->
  (forall j, (1 <= j)%nat -> forall sa, In sa (pairs m) -> Q (S j) sa = ttql_update m j (Q j) (Qt j) (next j) sa) ->
  (forall j, (1 <= j)%nat -> 0 <= beta j /\ mne m (Qstar m) (Qt j) <= beta j * mne m (Qstar m) (Q j)) ->
  forall n, (1 <= n)%nat ->
    mne m (Qstar m) (Q n) <=
    alpha (fun i => discount m * beta i) n * mne m (Qstar m) (Q 1%nat) +
    ssum (n - 1) (fun k => w (fun i => discount m * beta i) n k * supl (pairs m) (noise m next (n - 1 - k))).
Proof. exact Theorem1.thm1_unrolled. Qed.

(* ===== Theorem 2: the bound on S_n = sum_{k=0}^{n-1} w_k^2. =====
   For gamma beta* <> 1/2 the printed bound holds for every n >= 1 and every 0 <= c_i <= c,
   although the proof's intermediate bound (its step (d)) is false at n = 2, 3; the library
   proves it termwise instead (Theorem2.v). *)
Theorem thm2_printed : forall cs c n, (1 <= n)%nat -> c <> / 2 -> (forall i, 0 <= cs i <= c) ->
  sum_w2 cs n <= thm2_printed_rhs c n.
Proof. exact Theorem2.thm2_printed. Qed.

(* Refuted: the gamma beta* = 1/2 branch, S_n <= (n-2)^(2c)/n^2 e^(2c) (1 + ln n), at n = 1, 2, 3
   (c_i = 1/2 for all i: S_1 = 1, S_2 = 13/16, S_3 = 389/576).  As 2c = 1, (n-2)^(2c) is the
   integer power, -1 at n = 1; the second part uses the library's reading rpow, which agrees at
   n = 2, 3.  With n^(2c) in place of (n-2)^(2c) the branch holds for every n
   (Theorem2.thm2_half_corrected). *)
Theorem thm2_c_half_false :
  (forall n, (1 <= n <= 3)%nat ->
     (INR n - 2) ^ 1 / (INR n * INR n) * exp 1 * (1 + ln (INR n)) < sum_w2 (fun _ => / 2) n) /\
  (forall n, (2 <= n <= 3)%nat -> thm2_printed_rhs_half (/ 2) n < sum_w2 (fun _ => / 2) n).
Proof. exact Theorem2.thm2_c_half_false. Qed.

(* ===== Lemma 2 ("sumint"): sum_{i=a}^{b} 1/i <= 1/a + ln b - ln a. =====
   The paper asks a < b; proven for all integers 1 <= a <= b (a = b included).  It is false
   for b < a (SumInt.sumint_fails_2_1), where the proof of Theorem 3 uses it at n = 2. *)
Theorem sumint : forall a b, (1 <= a)%nat -> (a <= b)%nat ->
  harmonic a b <= / INR a + ln (INR b) - ln (INR a).
Proof. exact SumInt.sumint. Qed.

(* ===== Theorem 3: the bound on alpha_n. =====
   Middle form alpha_n <= (n-1)^c / n (1 + c) e^((1/2 - ln 2) c): proven for n >= 3 ... *)
Theorem thm3_middle : forall cs c n, (3 <= n)%nat -> 0 <= c -> (forall i, 0 <= cs i <= c) ->
  alpha cs n <= thm3_middle_rhs c n.
Proof. exact Theorem3.thm3_middle. Qed.

(* ... and refuted at n = 1 for every c > 0 (right-hand side 0 < alpha_1 = 1; also at n = 2,
   Theorem3.thm3_middle_fails_n2): the proof pulls out the factor (1 + c) that alpha_1 lacks
   and applies Lemma 2 to the empty range i = 2 .. n - 1. *)
Theorem thm3_middle_false_n1 : forall cs c, 0 < c -> ~ (alpha cs 1 <= thm3_middle_rhs c 1).
Proof. exact Theorem3.thm3_middle_fails_n1. Qed.

(* Final form alpha_n <= C / n^(1-c), C = (1 + c) e^((1/2 - ln 2) c): proven for every n >= 1
   and 0 <= c <= 1. *)
Theorem thm3_final : forall cs c n, (1 <= n)%nat -> 0 <= c <= 1 -> (forall i, 0 <= cs i <= c) ->
  alpha cs n <= thm3_final_rhs c n.
Proof. exact Theorem3.thm3_final. Qed.

(* ===== Theorem 4 and Corollary 1: orders of growth. =====
   Statements about n -> infinity (O(.)) built from Theorems 1-3; not formalized as such.  The
   explicit bounds they rest on are thm2_printed (c <> 1/2, every n), Theorem2.thm2_half_corrected
   (c = 1/2) and thm3_final; the c = 1/2 order of the Corollary follows from the corrected branch,
   not from the printed one. *)

(* ===== Discussion, error ratio safe condition: MNE(Q) <= MNBE(Q) / (1 - gamma). =====
   Proven for the usual operator r + gamma E max Q; the paper's proof writes r - gamma E max Q,
   for which the argument does not go through. *)
Theorem mne_le_mnbe : forall m q, well_formed m -> mne m (Qstar m) q <= mnbe m q / (1 - discount m).
Proof. exact MneMnbe.mne_le_mnbe. Qed.
