// results.json of an experiment run (ttql-certify experiment; docs/experiments.md): its
// configuration, seeds, band method and one entry per curve.
#pragma once
#include <string>

#include "ttql/core/json.hpp"
#include "ttql/sim/experiment.hpp"

namespace ttql {

// A curve's label as a file name part: its letters and digits, every other run as one '-'.
std::string label_token(const std::string& label);

// "curve-<panel>-<label>.csv": the CSV file of a curve's steps, which results.json names.
std::string curve_csv_name(const Curve& c);

// The configuration as a ttql-experiment/1 document: parse_experiment_config reads it back.
Json experiment_config_json(const ExperimentConfig& c);

Json experiment_results_json(const ExperimentResult& r);

}  // namespace ttql
