// Files of an experiment: CSVs, the table of final errors, results.json and gnuplot figures.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "experiment_text.hpp"
#include "ttql/figures/experiment_output.hpp"
#include "ttql/documents/certificate.hpp"
#include "ttql/documents/experiment_document.hpp"
#include "ttql/core/rational.hpp"

namespace ttql {
namespace {

using namespace experiment_text;

std::string curve_csv(const Curve& c) {
  std::ostringstream o;
  o << "step,mean,lo,hi,mean_error_lower,runs_transferred,runs_beta_above_1\n";
  for (std::size_t n = 0; n < c.error.steps(); ++n)
    o << n << ',' << num(c.error.mean(n)) << ',' << num(c.error.lo(n)) << ',' << num(c.error.hi(n)) << ','
      << num(c.mean_error_lower[n]) << ',' << c.runs_transferred[n] << ',' << c.runs_beta_above_1[n] << '\n';
  return o.str();
}

std::string runs_csv(const ExperimentResult& r) {
  std::ostringstream o;
  o << "panel,curve,rule,step_size,target_seed,sampling_seed,delta_lower,delta_upper,final_error_lower,final_error_upper,"
       "transfers,beta_above_1,beta_maybe_above_1\n";
  for (const auto& c : r.curves)
    for (const auto& run : c.runs)
      o << c.panel << ",\"" << c.label << "\"," << rule_name(c.rule) << ',' << step_size_name(c.step_size) << ','
        << run.target_seed << ',' << run.sampling_seed << ',' << num(run.delta.lower) << ',' << num(run.delta.upper) << ','
        << num(run.final_error.lower) << ',' << num(run.final_error.upper) << ',' << run.transfers.transfers << ','
        << run.transfers.beta_above_1 << ',' << run.transfers.beta_maybe_above_1 << '\n';
  return o.str();
}

// E_N against Delta for every curve that has a source, and from which step its mean stays above Q-learning's.
std::string delta_sweep_csv(const ExperimentResult& r) {
  std::ostringstream o;
  const std::size_t N = r.config.steps;
  o << "panel,source,curve_kind,rule,delta_mean,final_mean,final_lo,final_hi,above_q_learning_from\n";
  for (const auto& c : r.curves) {
    if (c.source.empty()) continue;
    o << c.panel << ",\"" << c.source << "\"," << c.kind << ',' << rule_name(c.rule) << ',' << num(c.delta_mean()) << ','
      << num(c.error.mean(N)) << ',' << num(c.error.lo(N)) << ',' << num(c.error.hi(N)) << ',' << above_from(c, r.curves[0])
      << '\n';
  }
  return o.str();
}

}  // namespace

std::string experiment_table(const ExperimentResult& r) {
  std::ostringstream o;
  const std::size_t N = r.config.steps, tenth = std::max<std::size_t>(1, N / 10);
  const Curve& ql = r.curves[0];
  o << std::left << std::setw(6) << "panel" << std::setw(48) << "curve" << std::setw(10) << "Delta" << std::setw(11)
    << ("E_" + std::to_string(tenth)) << std::setw(34) << ("E_" + std::to_string(N) + " [95% band]") << std::setw(13)
    << "transfers" << std::setw(14) << "beta>1 (max)" << "above QL from\n";
  for (const auto& c : r.curves) {
    const TransferCounts t = total_transfers(c);
    const std::string band = short_num(c.error.mean(N)) +
                             (c.error.units() > 1 ? " [" + short_num(c.error.lo(N)) + ", " + short_num(c.error.hi(N)) + "]" : "");
    const std::size_t runs = std::max<std::size_t>(1, c.runs.size());
    std::ostringstream per_run;
    per_run << std::setprecision(6) << static_cast<double>(t.transfers) / static_cast<double>(runs);
    const std::size_t above = &c == &ql ? 0 : above_from(c, ql);
    o << std::setw(6) << c.panel << std::setw(48) << c.label << std::setw(10) << (c.source.empty() ? std::string("-") : short_num(c.delta_mean()))
      << std::setw(11) << short_num(c.error.mean(tenth)) << std::setw(34) << band << std::setw(13) << per_run.str()
      << std::setw(14)
      << (c.kind == "rule" ? std::to_string(t.beta_above_1) + " (" + std::to_string(t.beta_above_1 + t.beta_maybe_above_1) + ")"
                           : std::string("-"))
      << (&c == &ql ? std::string("-") : above ? std::to_string(above) : std::string("never")) << "\n";
  }
  o << "E_n: certified upper bounds on max |Q_n - Q*| for the simulated Q_n, " << band_note(r) << "; Delta: mean over targets.\n"
    << "transfers: per run (updates from Q_0..Q_{N-1} with Q_source as target); beta>1: total over runs of transfers with\n"
    << "beta_n = Delta/E_n certainly above 1 (in brackets: possibly above 1); above QL from: the step from which the mean\n"
    << "stays above Q-learning's. Targets: generator seeds " << r.config.target.seed << ".." << r.config.target.seed + r.config.targets - 1
    << "; sampling seeds " << r.config.seed << ".." << r.config.seed + r.config.seeds - 1
    << " (one stream per seed, shared by every curve); step size " << step_size_name(r.config.step_size) << "\n";
  return o.str();
}

std::vector<std::pair<std::string, std::string>> experiment_files(const ExperimentResult& r, bool plots) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& c : r.curves) files.emplace_back(curve_csv_name(c), curve_csv(c));
  files.emplace_back("results.json", dump_document(experiment_results_json(r)));
  files.emplace_back("table.txt", experiment_table(r));
  files.emplace_back("runs.csv", runs_csv(r));
  files.emplace_back("delta-sweep.csv", delta_sweep_csv(r));
  if (plots) render_figures(r, files);
  return files;
}

}  // namespace ttql
