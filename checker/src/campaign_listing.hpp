// A campaign directory's task list as the checker re-derives it from the spec (campaign.hpp),
// and the summary its tasks' summary.json files give.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "json_doc.hpp"

namespace chk {

struct Listing {
  std::string name, spec_sha256;
  std::vector<std::string> cells;                     // in the spec's order
  std::vector<std::string> ids, cell_of, pair_sha256;  // per task, in order
  bool generated = false;                              // a `generate` spec (else listed pair files)
  std::vector<std::vector<std::pair<std::string, std::string>>> params;  // per task: the spec's (key, text)
  std::vector<std::string> options;                    // the spec's options, as written
};

// campaign-summary.json as it must be (docs/certificate-spec.md, "Campaigns"), built from
// dir/tasks/<id>/summary.json in the checker's own exact arithmetic. Throws Failure.
Node expected_summary(const std::filesystem::path& dir, const Listing& l);

}  // namespace chk
