// The campaign summary (campaign-summary.json, docs/campaign.md), derived from the tasks'
// summary.json files alone, so that it is the same bytes whoever ran which task.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ttql/core/rational.hpp"

#include "ttql/campaign/campaign_spec.hpp"

namespace ttql {

inline constexpr const char* kCampaignSummaryName = "campaign-summary.json";

// The summary's text for `spec` over `dir`/tasks/<id>/summary.json (every task must be done).
// Per cell: the pairs' verdicts (violated if one of the pair's own instances is, else undecided
// if one is, else holds), the instances per result id and verdict, the summed counts, and
// Proposition 1's tightness t = Delta / min over the 6 orders of the proof's chain (induced
// norm) of its right-hand side, enclosed as [lo(Delta) / hi(rhs), hi(Delta) / lo(rhs)] in exact
// rationals, with min, median (the lower one) and max by hi (ties: the earlier task) and the
// task each comes from; a pair whose min rhs has lo 0 has no tightness. Then the extremes over
// all cells. Throws InputError naming the file if a task's summary.json is unreadable.
std::string campaign_summary_text(const CampaignSpec& spec, const std::filesystem::path& dir);

// Each task's tightness enclosure as the summary computes it (nullopt: none), in task order.
struct TaskTightness {
  Rational lo, hi;
};
std::vector<std::optional<TaskTightness>> task_tightness(const CampaignSpec& spec, const std::filesystem::path& dir);

}  // namespace ttql
