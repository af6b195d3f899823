// The report's plots: bound and actual of the rates series, Figure 1 from an experiment run's
// CSV files, and the Theorem 1 audit's violation rates.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ttql/report/report_model.hpp"

namespace ttql {

// Appends to m.plots the plots of every run that has some; an audit's group carries the
// warning of each of its pairs outside the assumptions (`unit_rewards`, by SHA-256).
void add_report_plots(const std::vector<RunDirectory>& runs, const std::map<std::string, UnitRewards>& unit_rewards, ReportModel& m);

// A pair run's summary.json `assumptions` (rewards_in_unit_interval), or nullopt without one.
std::optional<UnitRewards> summary_unit_rewards(const Json& summary);

// The warning for Theorem 1 on the pair `pair` whose rewards are `r` ("Assumption fails: pair P
// has rewards outside [0, 1] (in its target), ...: Theorem 1 does not cover this pair", no final
// stop), or "" when they lie in [0, 1]: with `source_used` false (a Q-learning audit) only the
// target's rewards count.
std::string thm1_assumption_warning(const std::string& pair, const UnitRewards& r, bool source_used = true);

// The warning of Theorem 1's audit certificate `doc` (its input's SHA-256 looked up in
// `unit_rewards`; a pair not found there gives ""): thm1_assumption_warning for its pair and
// rule, saying that its rows are not counted; or "".
std::string audit_assumption_warning(const Json& doc, const std::map<std::string, UnitRewards>& unit_rewards);

// Q* tables and Delta of a pair run, for the report.
PairSection pair_section(const RunDirectory& run, const ReportContext& ctx);

}  // namespace ttql
