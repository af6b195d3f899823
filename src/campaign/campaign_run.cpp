#include "ttql/campaign/campaign_run.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <mutex>

#include "ttql/campaign/campaign_dir.hpp"
#include "ttql/campaign/campaign_summary.hpp"
#include "ttql/campaign/campaign_task_run.hpp"
#include "ttql/core/errors.hpp"
#include "ttql/core/input_error.hpp"
#include "ttql/core/parallel.hpp"
#include "ttql/core/sha256.hpp"

namespace ttql {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> task_ids(const CampaignSpec& spec) {
  std::vector<std::string> ids;
  for (const auto& t : spec.tasks) ids.push_back(t.id);
  return ids;
}

void create_layout(const fs::path& out) {
  std::error_code ec;
  for (const fs::path& p : {out, out / "pairs", out / "tasks"})
    if (fs::create_directories(p, ec); ec) throw UsageError("cannot create " + p.string() + ": " + ec.message());
}

// Writes the summary once every task is done; returns whether it did, and the exit code.
std::pair<bool, int> finish(const CampaignSpec& spec, const std::vector<std::string>& sha, const fs::path& out) {
  for (const auto& t : spec.tasks)
    if (!task_directory_done(out / "tasks" / t.id, sha[t.index])) return {false, 0};
  const std::string text = campaign_summary_text(spec, out);
  write_file_atomically(out / kCampaignSummaryName, text);
  return {true, text.find("\"undecided\": [\n") != std::string::npos ? kExitUndecided : kExitDecided};
}

}  // namespace

std::string seconds(std::chrono::steady_clock::time_point since) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f s", std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count());
  return b;
}

PreparedCampaign prepare_campaign(const CampaignSpec& spec, const CampaignRun& run) {
  check_campaign_directory(run.out, spec.sha256, task_ids(spec), run.spec_file);
  // The options as the main job itself judges them, before anything is written.
  if (std::string refused = probe_task_options(run.tool, spec.options); !refused.empty()) {
    while (!refused.empty() && refused.back() == '\n') refused.pop_back();
    throw InputError("/options", "the main job refuses them: " + refused);
  }
  PreparedCampaign p;
  p.pair_sha256.resize(spec.tasks.size());
  std::vector<std::size_t> mine;
  for (const auto& t : spec.tasks)
    if (t.index % run.shards == run.shard) mine.push_back(t.index);
  // Every pair is made (campaign.json names each one's hash) and dropped: memory holds one pair
  // per thread, whatever the campaign's size. The shard's are made again to be written.
  parallel_for(spec.tasks.size(), default_workers(), [&](std::size_t i) { p.pair_sha256[i] = sha256_hex(task_pair_bytes(spec.tasks[i])); });
  // Under the directory's lock, checked again: another run may have written it meanwhile.
  std::error_code ec;
  if (fs::create_directories(run.out, ec); ec) throw UsageError("cannot create " + run.out.string() + ": " + ec.message());
  p.lock = std::make_shared<CampaignLock>(run.out, run.progress);
  check_campaign_directory(run.out, spec.sha256, task_ids(spec), run.spec_file);
  create_layout(run.out);
  const fs::path cj = run.out / kCampaignJsonName;
  const std::string record = campaign_json_text(spec, p.pair_sha256);
  if (fs::exists(cj) && read_file_limited(cj.string(), std::size_t{1} << 30) != record)
    throw UsageError(cj.string() + " lists other pairs than the spec now makes (a listed pair file changed?)");
  parallel_for(mine.size(), default_workers(), [&](std::size_t k) {
    const CampaignTask& t = spec.tasks[mine[k]];
    const fs::path file = run.out / "pairs" / (t.id + ".json");
    std::error_code e;
    if (fs::is_regular_file(fs::symlink_status(file, e)) && sha256_hex(read_file_limited(file.string(), std::size_t{1} << 40)) == p.pair_sha256[t.index])
      return;  // written by an earlier run
    const std::string bytes = task_pair_bytes(t);
    if (sha256_hex(bytes) != p.pair_sha256[t.index]) throw UsageError("the pair of task " + t.id + " changed while the campaign started");
    write_file_atomically(file, bytes);
  });
  write_file_atomically(cj, record);
  for (std::size_t i : mine)
    if (!task_directory_done(run.out / "tasks" / spec.tasks[i].id, p.pair_sha256[i])) p.todo.push_back(i);
  p.in_shard = mine.size();
  return p;
}

void say_plan(const CampaignSpec& spec, const CampaignRun& run, const PreparedCampaign& p, const std::string& where) {
  if (run.progress)
    *run.progress << "ttql-certify campaign: " << spec.name << ": " << spec.tasks.size() << " tasks"
                  << (run.shards > 1 ? ", shard " + std::to_string(run.shard) + "/" + std::to_string(run.shards) + " has " + std::to_string(p.in_shard) : "")
                  << ", " << p.in_shard - p.todo.size() << " done already, " << p.todo.size() << " to run on " << where << "\n";
}

TaskOutcome run_campaign_task(const CampaignSpec& spec, const CampaignRun& run, std::size_t index) {
  const CampaignTask& t = spec.tasks.at(index);
  const auto begun = std::chrono::steady_clock::now();
  // tasks/ is the campaign's alone: a task directory that does not verify (a killed run's, an
  // edited one) is replaced whole, not written beside.
  std::error_code ec;
  std::filesystem::remove_all(run.out / "tasks" / t.id, ec);
  const TaskExit e = run_task_process(run.tool, run.out / "pairs" / (t.id + ".json"), run.out / "tasks" / t.id, spec.options);
  TaskOutcome o{e.code, t.id + ": exit " + std::to_string(e.code) + " in " + seconds(begun)};
  if (e.code == kExitBadInput) o.message = "task " + t.id + " was refused (exit 2):\n" + e.stderr_text;
  else if (e.code != kExitDecided && e.code != kExitViolated && e.code != kExitUndecided)
    o.message = "task " + t.id + " failed (exit " + std::to_string(e.code) + "):\n" + e.stderr_text;
  return o;
}

bool task_failed(const TaskOutcome& o) { return o.code != kExitDecided && o.code != kExitViolated && o.code != kExitUndecided; }

void raise_task_failure(const TaskOutcome& o) {
  if (o.code == kExitBadInput) throw UsageError(o.message);
  throw std::runtime_error(o.message);
}

int finish_campaign(const CampaignSpec& spec, const CampaignRun& run, const PreparedCampaign& p) {
  const auto [complete, code] = finish(spec, p.pair_sha256, run.out);
  if (run.progress)
    *run.progress << "ttql-certify campaign: "
                  << (complete ? "every task done; wrote " + std::string(kCampaignSummaryName)
                               : "this shard's tasks done; the summary is written once every shard is (ttql-certify campaign merge)")
                  << "\n";
  return code;
}

int run_campaign(const CampaignSpec& spec, const CampaignRun& run) {
  const PreparedCampaign p = prepare_campaign(spec, run);
  const unsigned workers = run.workers ? run.workers : default_workers();
  say_plan(spec, run, p, std::to_string(std::min<std::size_t>(workers, std::max<std::size_t>(p.todo.size(), 1))) + " local workers");
  std::mutex lock;
  std::size_t finished = 0;
  parallel_for(p.todo.size(), workers, [&](std::size_t k) {
    const TaskOutcome o = run_campaign_task(spec, run, p.todo[k]);
    std::lock_guard<std::mutex> g(lock);
    if (task_failed(o)) raise_task_failure(o);  // parallel_for hands out no further task
    if (run.progress) *run.progress << "ttql-certify campaign: [" << ++finished << "/" << p.todo.size() << "] " << o.message << "\n";
  });
  return finish_campaign(spec, run, p);
}

int merge_campaigns(const fs::path& out, const std::vector<fs::path>& dirs, std::ostream* progress) {
  if (dirs.empty()) throw UsageError("give the campaign directories to merge");
  const CampaignRecord first = read_campaign_record(dirs.front());
  for (const auto& d : dirs)
    if (read_campaign_record(d).text != first.text)
      throw UsageError(d.string() + " is of another campaign than " + dirs.front().string() + " (campaign.json differs)");
  const CampaignSpec& spec = first.spec;
  check_campaign_directory(out, spec.sha256, task_ids(spec), "");
  std::error_code ec;
  if (fs::create_directories(out, ec); ec) throw UsageError("cannot create " + out.string() + ": " + ec.message());
  const CampaignLock lock(out, progress);
  check_campaign_directory(out, spec.sha256, task_ids(spec), "");
  std::vector<std::size_t> copy;
  for (const auto& t : spec.tasks) {
    const fs::path mine = out / "tasks" / t.id;
    if (task_directory_done(mine, first.pair_sha256[t.index])) continue;
    if (fs::exists(fs::symlink_status(mine, ec)))
      throw UsageError(mine.string() + " holds an unfinished task; rerun the campaign into " + out.string() + " first");
    copy.push_back(t.index);
  }
  create_layout(out);
  write_file_atomically(out / kCampaignJsonName, first.text);
  std::size_t copied = 0;
  for (std::size_t i : copy) {
    const CampaignTask& t = spec.tasks[i];
    for (const auto& d : dirs) {
      const fs::path from = d / "tasks" / t.id, pair = d / "pairs" / (t.id + ".json");
      if (fs::equivalent(d, out, ec) || !task_directory_done(from, first.pair_sha256[i]) || !fs::is_regular_file(pair, ec)) continue;
      const std::string pair_bytes = read_file_limited(pair.string(), std::size_t{1} << 40);
      if (sha256_hex(pair_bytes) != first.pair_sha256[i]) continue;
      write_file_atomically(out / "pairs" / (t.id + ".json"), pair_bytes);
      const fs::path staging = out / "tasks" / (".tmp-" + t.id + "-" + std::to_string(::getpid()));
      fs::create_directory(staging, ec);
      for (const auto& e : fs::directory_iterator(from))
        if (!ec) fs::copy_file(e.path(), staging / e.path().filename(), ec);
      if (!ec) fs::rename(staging, out / "tasks" / t.id, ec);
      if (ec) throw UsageError("cannot write " + (out / "tasks" / t.id).string() + ": " + ec.message());
      ++copied;
      break;
    }
  }
  const auto [complete, code] = finish(spec, first.pair_sha256, out);
  if (progress)
    *progress << "ttql-certify campaign merge: copied " << copied << " tasks; " << (complete ? "every task done; wrote " + std::string(kCampaignSummaryName) : "some tasks are in none of the directories: no summary yet") << "\n";
  return complete ? code : kExitDecided;
}

}  // namespace ttql
