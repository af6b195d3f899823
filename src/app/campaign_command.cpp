// ttql-certify campaign: a family of pairs certified into one directory (docs/campaign.md).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <sstream>

#include "ttql/app/command_line.hpp"
#include "ttql/campaign/campaign_dir.hpp"
#include "ttql/campaign/campaign_report.hpp"
#include "ttql/campaign/campaign_run.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/core/parallel.hpp"
#include "ttql/output/output_file.hpp"
#include "ttql/report/checker_run.hpp"

namespace ttql {
namespace {

struct CampaignArgs {
  std::string spec, shard = "0/1", merge_out;
  std::vector<std::string> merge_dirs;
  OutputOptions output;
  unsigned jobs = 0;
  CLI::App *merge = nullptr, *report = nullptr;
  std::string report_dir, checker;
  OutputOptions report_output;
};

// The spec's options as the main job parses them (a PAIR placeholder first): refused ones are
// named with their place in the spec before any work.
void check_task_options(const std::vector<std::string>& options) {
  CLI::App root{"", "ttql-certify"};
  std::ostringstream sink;
  // Kept while parsing: the options write into the arguments it owns (freed, a --rates-n value
  // was written into released memory).
  const Command certify = add_certify_command(root, sink, sink);
  std::vector<std::string> args{"PAIR.json"};
  args.insert(args.end(), options.begin(), options.end());
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    root.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw InputError("/options", std::string("the main job refuses them: ") + e.what());
  }
}

std::pair<std::size_t, std::size_t> shard_option(const std::string& text) {
  const std::size_t slash = text.find('/');
  auto whole = [&](const std::string& t) {
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos)
      throw UsageError("--shard must be I/N with 0 <= I < N, not '" + excerpt(text) + "'");
    return static_cast<std::size_t>(std::stoul(t));
  };
  if (slash == std::string::npos) whole("");
  const std::size_t i = whole(text.substr(0, slash)), n = whole(text.substr(slash + 1));
  if (n == 0 || i >= n) whole("");
  return {i, n};
}

int campaign(CampaignArgs& a, std::ostream& out, std::ostream& err) {
  std::ostream* progress = a.output.quiet ? nullptr : &err;
  if (a.report->parsed()) {
    const CampaignRecord record = read_campaign_record(a.report_dir);
    FileOutputRequest request;
    request.path = a.report_output.out.empty() ? record.spec.name + "-campaign.html" : a.report_output.out;
    request.force = a.report_output.force;
    request.program = "ttql-certify campaign report";
    request.own_mark = kCampaignReportMark;
    check_output_file(request);
    const std::filesystem::path checker = find_checker(a.checker, std::filesystem::read_symlink("/proc/self/exe"));
    const std::string page = campaign_report_html(a.report_dir, checker, std::filesystem::absolute(request.path).parent_path());
    write_output_file(request, page);
    out << "report: " << request.path.string() << "\n";
    return kExitDecided;
  }
  if (a.merge->parsed()) {
    std::vector<std::filesystem::path> dirs(a.merge_dirs.begin(), a.merge_dirs.end());
    const int code = merge_campaigns(a.merge_out, dirs, progress);
    out << "campaign: " << a.merge_out << "\n";
    return code;
  }
  if (a.spec.empty()) throw UsageError("give the campaign spec, SPEC.json (or 'merge OUT DIR...'); see --help");
  std::string text;
  try {
    text = read_file_limited(a.spec, std::size_t{64} << 20);
  } catch (const InputError& e) {
    throw InputError::file(e.reason);
  }
  const CampaignSpec spec = read_campaign_spec(text, std::filesystem::path(a.spec).parent_path());
  check_task_options(spec.options);
  CampaignRun run;
  run.out = a.output.out.empty() ? std::filesystem::path(spec.name + "-campaign") : std::filesystem::path(a.output.out);
  run.tool = std::filesystem::read_symlink("/proc/self/exe");
  run.spec_file = a.spec;
  std::tie(run.shard, run.shards) = shard_option(a.shard);
  run.workers = a.jobs;
  run.progress = progress;
  // Under mpirun or srun: the MPI engine, if this build has one; else rank 0 alone runs locally.
  const int rank = launcher_rank();
  const CampaignEngine* engine = campaign_engine();
  if (rank >= 0 && engine) return engine->run(spec, run, out);
  if (rank > 0) {
    if (progress) err << "ttql-certify campaign: built without MPI: rank " << rank << " leaves the campaign to rank 0\n";
    return kExitDecided;
  }
  // srun -n N without an MPI plugin: N processes, none knowing the others; all but task 0 leave
  // (else they would wait for each other on the directory's lock, with no speed-up).
  if (const int task = slurm_task_rank(); rank < 0 && task > 0) {
    if (progress)
      err << "ttql-certify campaign: srun task " << task << " without an MPI rank (use srun --mpi=pmix): it leaves the "
          << "campaign to task 0\n";
    return kExitDecided;
  }
  if (progress)
    err << "ttql-certify campaign: " << (engine ? "not started by mpirun or srun" : "built without MPI") << ": running locally on "
        << (a.jobs ? a.jobs : default_workers()) << " workers\n";
  const int code = run_campaign(spec, run);
  out << "campaign: " << run.out.string() << "\n";
  return code;
}

}  // namespace

Command add_campaign_command(CLI::App& root, std::ostream& out, std::ostream& err) {
  auto a = std::make_shared<CampaignArgs>();
  CLI::App* app = root.add_subcommand("campaign", "a family of pairs (a ttql-campaign/1 spec) certified into one directory");
  app->footer(
      "\nttql-certify campaign SPEC.json --out DIR: runs the main job (with the spec's options) on every\n"
      "pair of the spec, generated (the Cartesian product of ttql-gen-pair's settings) or listed, each\n"
      "into DIR/tasks/<id>/ with its pair file DIR/pairs/<id>.json, then writes DIR/campaign.json and\n"
      "DIR/campaign-summary.json. Rerunning it does only what is missing. --shard I/N does the tasks\n"
      "with index % N == I; 'campaign merge OUT DIR...' combines shards into the same bytes as one run.\n"
      "Under mpirun or srun (a build with MPI) rank 0 hands the tasks out to the ranks. 'ttql-check\n"
      "campaign DIR' verifies the directory as a whole; 'campaign report DIR' writes its page.\n"
      "docs/campaign.md describes the spec, the order of the tasks and the directory.");
  app->add_option("SPEC.json", a->spec, "the campaign spec (ttql-campaign/1)");
  add_output_options(*app, a->output, {.out = "campaign directory (default ./<name>-campaign)", .quiet = "stdout names the directory only"});
  app->remove_option(app->get_option("--force"));  // a campaign directory holds nothing but the campaign
  app->add_option("--shard", a->shard, "I/N: run only the tasks whose index is I modulo N (default 0/1)");
  app->add_option("--jobs", a->jobs, "tasks run at once (default: one per core)")->check(CLI::Range(1u, 4096u));
  a->merge = app->add_subcommand("merge", "combine campaign directories (shards) of one campaign into OUT");
  a->merge->add_option("OUT", a->merge_out, "the merged campaign directory")->required();
  a->merge->add_option("DIR", a->merge_dirs, "the campaign directories to merge")->required();
  a->merge->add_flag("-q,--quiet", a->output.quiet, "no progress on stderr");
  a->report = app->add_subcommand("report", "the campaign's page: per-cell table, tightness histogram, extreme pairs (after ttql-check campaign verifies it)");
  a->report->add_option("DIR", a->report_dir, "the campaign directory")->required();
  a->report->add_option("--checker", a->checker, "the ttql-check to run (default: the one beside ttql-certify)");
  add_output_options(*a->report, a->report_output, {.out = "the page (default ./<name>-campaign.html), written whole or not at all",
                                                    .force = "replace a file this command did not write"});
  return Command{app, "ttql-certify campaign", [a, &out, &err] { return campaign(*a, out, err); }, [a] { return a->spec; }};
}

}  // namespace ttql
