// The directories a reviewer's report is made from, read once into memory (a snapshot), so
// that what the checker verifies and what the report shows are the same bytes.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ttql/documents/certificate.hpp"

namespace ttql {

enum class RunKind {
  pair,        // ttql-certify PAIR.json: summary.json with `input`
  rates,       // ttql-certify rates: summary.json without `input`
  audit,       // ttql-certify audit: thm1.audit certificates, no summary.json
  experiment,  // ttql-certify experiment: results.json (ttql-experiment-result/1) and CSVs
};
const char* run_kind_name(RunKind k);  // "pair", "rates", "audit", "experiment"

struct RunDirectory {
  std::filesystem::path path;                  // as given
  RunKind kind = RunKind::pair;
  std::map<std::string, std::string> files;    // name -> bytes: every file the report uses
  std::map<std::string, Json> documents;       // the JSON files among them, parsed
  std::vector<std::string> certificates;       // names of the ttql-cert/1 files ttql-check must verify
  std::string pair_name, pair_sha256;          // pair runs: summary.json's `input`
};

// Reads one directory. Throws UsageError (exit 2), naming the file and the reason, if `dir` is
// not a directory written by ttql-certify PAIR.json, rates, audit or experiment, or if a file it
// needs is missing, unreadable, larger than 256 MiB, not strict JSON (duplicate keys included),
// or of the wrong format. For an experiment, every file used must be listed in the directory's
// ttql-manifest.json with its SHA-256 (an experiment has no certificates: the manifest is
// the only check that its files are the ones ttql-certify wrote).
RunDirectory read_run_directory(const std::filesystem::path& dir);

}  // namespace ttql
