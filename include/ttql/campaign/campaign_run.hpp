// Running a campaign into its directory, a shard of it, and merging shards (docs/campaign.md).
#pragma once
#include <chrono>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "ttql/campaign/campaign_dir.hpp"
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
int run_campaign(const CampaignSpec& spec, const CampaignRun& run);

// run_campaign's steps, for an engine that hands tasks out itself (campaign_mpi.cpp).
struct PreparedCampaign {
  std::vector<std::string> pair_sha256;  // per task
  std::vector<std::size_t> todo;         // the shard's tasks that are not done, in order
  std::size_t in_shard = 0;
  std::shared_ptr<CampaignLock> lock;    // the directory's, held until the run ends
};
// The directory checked, the options tried on a one-state pair (InputError at /options if the
// main job refuses them), the shard's pair files and campaign.json written, the tasks to do.
PreparedCampaign prepare_campaign(const CampaignSpec& spec, const CampaignRun& run);
// "demo: 12 tasks, 4 done already, 8 to run on WHERE" on run.progress.
void say_plan(const CampaignSpec& spec, const CampaignRun& run, const PreparedCampaign& p, const std::string& where);
// One task run (its directory replaced whole): the exit code and a progress line, or, when
// task_failed, the message raise_task_failure throws (UsageError for exit 2, else runtime_error).
struct TaskOutcome {
  int code = 0;
  std::string message;
};
TaskOutcome run_campaign_task(const CampaignSpec& spec, const CampaignRun& run, std::size_t index);
bool task_failed(const TaskOutcome& o);
[[noreturn]] void raise_task_failure(const TaskOutcome& o);
// The summary, once every task is done; returns run_campaign's exit code.
int finish_campaign(const CampaignSpec& spec, const CampaignRun& run, const PreparedCampaign& p);
// "1.2 s" since `since`.
std::string seconds(std::chrono::steady_clock::time_point since);

// A distributed engine, linked into ttql-certify when it is built with MPI (campaign_mpi.cpp
// registers itself at start-up); nullptr otherwise.
struct CampaignEngine {
  const char* name;  // "MPI"
  int (*run)(const CampaignSpec& spec, const CampaignRun& run, std::ostream& out);
};
void register_campaign_engine(const CampaignEngine* engine);
const CampaignEngine* campaign_engine();
// The rank an MPI launcher (mpirun, srun) gave this process, from its environment
// (OMPI_COMM_WORLD_RANK, PMIX_RANK, PMI_RANK), or -1 if none started it.
int launcher_rank();
// The task number srun gave this process (SLURM_PROCID), or -1: set also when srun starts
// processes without an MPI plugin, which then have no launcher_rank.
int slurm_task_rank();

// Copies into `out` every task that one of `dirs` (campaign directories of one campaign, with
// byte-equal campaign.json) holds done and `out` does not, then writes the summary if every
// task is done: the same bytes as one unsharded run. Throws UsageError on directories of
// different campaigns or a task directory of `out` that is not done (rerun the campaign there).
int merge_campaigns(const std::filesystem::path& out, const std::vector<std::filesystem::path>& dirs, std::ostream* progress);

}  // namespace ttql
