// `ttql-certify report DIR... [--mdp PAIR.json]... [--out FILE] [--format html|md]`: the
// reviewer's report (docs/report.md).
#pragma once
#include <ostream>

namespace ttql {

// argv[0] is "report". Exit codes: 0 written; 2 usage error, a directory that is not a
// ttql-certify run, or one that ttql-check does not verify (nothing written then).
int run_report_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace ttql
