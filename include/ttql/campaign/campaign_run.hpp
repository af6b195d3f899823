// Running a campaign into its directory, a shard of it, and merging shards (docs/campaign.md).
#pragma once
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "ttql/campaign/campaign_spec.hpp"

namespace ttql {

struct CampaignRun {
  std::filesystem::path out;         // the campaign directory
  std::filesystem::path tool;        // the ttql-certify executable each task runs
  std::filesystem::path spec_file;   // the spec's path ("" for none): never inside out
  std::size_t shard = 0, shards = 1; // this run does the tasks with index % shards == shard
  unsigned workers = 0;              // tasks at once (0: one per core)
  std::ostream* progress = nullptr;  // one line per task, or nullptr
};

// Checks the directory (check_campaign_directory), writes every pair file of the shard and
// campaign.json, runs each task of the shard that is not done (task_directory_done) on a pool
// of `workers` that hands tasks out one at a time, and, once every task of the campaign is
// done, writes campaign-summary.json. Tasks already done are not run again; the directory of a
// task that is not done is removed whole before its task runs (tasks/ is the campaign's alone). Returns 0 (3 if
// some pair has an undecided instance); throws UsageError (exit 2) for a refused directory or
// a task whose options the main job refused, std::runtime_error for a task that failed
// otherwise (its stderr quoted; the finished tasks stay).
int run_campaign(const CampaignSpec& spec, const CampaignRun& run, std::ostream& err);

// Copies into `out` every task that one of `dirs` (campaign directories of one campaign, with
// byte-equal campaign.json) holds done and `out` does not, then writes the summary if every
// task is done: the same bytes as one unsharded run. Throws UsageError on directories of
// different campaigns or a task directory of `out` that is not done (rerun the campaign there).
int merge_campaigns(const std::filesystem::path& out, const std::vector<std::filesystem::path>& dirs, std::ostream* progress,
                    std::ostream& err);

}  // namespace ttql
