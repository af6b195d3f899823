// A campaign directory (docs/campaign.md): campaign.json, campaign-summary.json, pairs/<id>.json
// and tasks/<id>/ (one ordinary pair directory per task), nothing else.
#pragma once
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "ttql/campaign/campaign_spec.hpp"

namespace ttql {

inline constexpr const char* kCampaignJsonName = "campaign.json";
inline constexpr const char* kCampaignDirFormat = "ttql-campaign-dir/1";

// campaign.json's text: the format, the spec's name, text and SHA-256, its options, and each
// task in order: index, id, cell, params, pair file and its SHA-256 (`pair_sha256[i]`), dir.
std::string campaign_json_text(const CampaignSpec& spec, const std::vector<std::string>& pair_sha256);

// Run before any work; changes nothing but the stale ".tmp-" entries a killed run leaves (in
// pairs/ and tasks/, and of campaign.json and the summary). Throws UsageError, naming the entry and the reason, unless `dir` is missing, an
// empty directory, or a campaign directory of the spec with SHA-256 `spec_sha256` holding
// only the entries above for the spec's task ids (`ids`), and unless `input` (the spec file,
// "" for none) lies outside it. Not a link.
void check_campaign_directory(const std::filesystem::path& dir, const std::string& spec_sha256, const std::vector<std::string>& ids,
                              const std::filesystem::path& input);

// Two runs into one campaign directory serialize: an flock of the directory (which must exist),
// held while the object lives; the second run says on `progress` that it waits.
class CampaignLock {
 public:
  CampaignLock(const std::filesystem::path& dir, std::ostream* progress);
  ~CampaignLock();
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;

 private:
  int fd_ = -1;
};

// A campaign directory's campaign.json: the spec it embeds (read again) and the pairs' hashes.
// Throws UsageError naming the directory if it has none or it is not one this tool wrote.
struct CampaignRecord {
  std::string text;  // campaign.json's bytes
  CampaignSpec spec;
  std::vector<std::string> pair_sha256;
};
CampaignRecord read_campaign_record(const std::filesystem::path& dir);

}  // namespace ttql
