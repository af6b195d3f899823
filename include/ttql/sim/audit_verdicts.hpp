// The statistics of a Theorem 1 audit, per bound (printed, corrected) and row (n), from the
// counts: H0 "P(violation) <= delta" for the runs satisfying the hypothesis. A row's
// p-value is P(X >= k), X ~ Binomial(hypothesis_holds, delta), exact. The family of one
// bound is the rows of one audit with hypothesis_holds > 0; Holm's step-down at level alpha
// decides it. Undecided runs make k an interval [violations, violations + undecided]; Holm
// is monotone in the p-values, so the verdict is
//   violated     Holm rejects with k = violations (every run in doubt counted as within),
//   not-refuted  Holm does not reject even with k = violations + undecided,
//   supported    not-refuted and the one-sided upper confidence limit (the upper end of the
//                two-sided Clopper-Pearson interval, confidence 1 - alpha/2 one-sided) of the
//                violation probability for k = violations + undecided is at most delta,
//   undecided    otherwise; no-runs if no run satisfies the hypothesis.
// "supported" is a per-row statement at confidence 1 - alpha/2, not family-wise.
#pragma once
#include <vector>

#include "ttql/sim/audit.hpp"

namespace ttql {

// Fills rate, p_value and verdict of the test `which` (&AuditRow::printed or ::corrected) in
// every row from its counts, for the audit's delta and alpha.
void decide_audit_verdicts(std::vector<AuditRow>& rows, BoundTest AuditRow::*which, const Rational& delta,
                           const Rational& alpha);

}  // namespace ttql
