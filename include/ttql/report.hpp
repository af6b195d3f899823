// The human-readable verdict table printed on stdout.
#pragma once
#include <ostream>
#include <vector>

#include "ttql/certificate.hpp"
#include "ttql/rates_instances.hpp"

namespace ttql {

// An enclosure shown with `digits` significant digits, rounded outward so that the text
// still encloses the value: "0.1" for a point that is exactly 1/10, "[0.3333, 0.3334]".
std::string display_interval(const RatInterval& x, int digits = 6);

// One row per instance (theorem, parameters, lhs, rhs, verdict) and a count line.
void print_table(std::ostream& out, const std::vector<Instance>& instances);

// One line per rates series: its label and the n runs of each verdict.
void print_rate_runs(std::ostream& out, const std::vector<std::string>& labels,
                     const std::vector<std::vector<VerdictRun>>& runs);

}  // namespace ttql
