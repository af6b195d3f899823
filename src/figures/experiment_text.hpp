// How an experiment's files name and print things: shared by its tables, CSVs and figures
// (experiment_output.cpp, experiment_figures.cpp). Private to src/figures/.
#pragma once
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ttql/documents/experiment_document.hpp"
#include "ttql/sim/experiment.hpp"

namespace ttql::experiment_text {

inline std::string dat_name(const Curve& c) { return "plot-" + (c.panel == "all" ? "" : c.panel + "-") + label_token(c.label) + ".dat"; }

inline std::string num(double x) {
  std::ostringstream o;
  o << std::setprecision(17) << x;
  return o.str();
}

// Four significant digits, rounded to nearest: the table and the legends print numbers alike.
inline std::string short_num(double x) {
  std::ostringstream o;
  o << std::setprecision(4) << x;
  return o.str();
}

inline std::string band_note(const ExperimentResult& r) {
  const std::size_t T = r.config.targets, K = r.config.seeds;
  if (T == 1 && K == 1) return "one run, no band";
  return "mean, 95% t-band over " + (T > 1 ? std::to_string(T) + " targets (each the mean of " + std::to_string(K) + " seeds)"
                                          : std::to_string(K) + " seeds");
}

// The figures of the run (gnuplot SVGs, the script and the .dat files it plots), appended to `files`.
void render_figures(const ExperimentResult& r, std::vector<std::pair<std::string, std::string>>& files);

}  // namespace ttql::experiment_text
