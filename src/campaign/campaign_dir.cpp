#include "ttql/campaign/campaign_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <ostream>
#include <set>

#include "ttql/campaign/campaign_summary.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/documents/certificate.hpp"

namespace ttql {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const fs::path& p, const std::string& why) {
  throw UsageError(p.string() + ": " + why);
}

// The entries of a campaign's subfolder: `<id><suffix>` of the given kind; stale ".tmp-" ones removed.
void check_entries(const fs::path& sub, const std::set<std::string>& ids, const std::string& suffix, bool dirs) {
  std::error_code ec;
  const auto st = fs::symlink_status(sub, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) refuse(sub, "is not a directory; a campaign directory's " + sub.filename().string() + " is one");
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(sub)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".tmp-", 0) == 0) {
      stale.push_back(e.path());
      continue;
    }
    const bool kind = dirs ? fs::is_directory(e.symlink_status()) : fs::is_regular_file(e.symlink_status());
    const bool known = name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
                       ids.count(name.substr(0, name.size() - suffix.size()));
    if (!kind || !known)
      refuse(e.path(), std::string("is not ") + (dirs ? "the directory" : "the pair file") + " of a task of this campaign; remove it or use another --out");
  }
  for (const auto& p : stale) fs::remove_all(p, ec);
}

}  // namespace

std::string campaign_json_text(const CampaignSpec& spec, const std::vector<std::string>& pair_sha256) {
  Json tasks = Json::array();
  for (const auto& t : spec.tasks) {
    Json params = Json::object();
    for (const auto& [k, v] : t.params) params[k] = v;
    tasks.push_back(Json{{"index", t.index},
                         {"id", t.id},
                         {"cell", spec.cells[t.cell]},
                         {"params", params},
                         {"pair", "pairs/" + t.id + ".json"},
                         {"pair_sha256", pair_sha256.at(t.index)},
                         {"dir", "tasks/" + t.id}});
  }
  return dump_document(Json{{"format", kCampaignDirFormat},
                            {"name", spec.name},
                            {"spec_sha256", spec.sha256},
                            {"spec", spec.text},
                            {"options", spec.options},
                            {"summary", kCampaignSummaryName},
                            {"tasks", tasks}});
}

void check_campaign_directory(const fs::path& dir, const std::string& spec_sha256, const std::vector<std::string>& ids,
                              const fs::path& input) {
  std::error_code ec;
  const auto st = fs::symlink_status(dir, ec);
  if (fs::is_symlink(st)) refuse(dir, "is a link; give the directory itself");
  // Not inside another campaign: its resume would replace a task directory whole, and with it
  // whatever was written there.
  for (fs::path p = fs::weakly_canonical(dir, ec).parent_path(); !p.empty(); p = p.parent_path()) {
    if (fs::is_regular_file(fs::symlink_status(p / kCampaignJsonName, ec)))
      refuse(dir, "is inside the campaign directory " + p.string() + "; give a directory outside it");
    if (p == p.root_path()) break;
  }
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) refuse(dir, "is not a directory");
  if (!input.empty()) {
    const fs::path in = fs::weakly_canonical(input, ec), d = fs::weakly_canonical(dir, ec);
    for (fs::path p = in.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
      if (p == d) refuse(input, "is inside the output directory; a campaign directory never holds its own spec");
  }
  if (fs::is_empty(dir, ec)) return;
  const fs::path cj = dir / kCampaignJsonName;
  if (!fs::is_regular_file(fs::symlink_status(cj, ec))) refuse(dir, "is not empty and holds no campaign.json: not a campaign directory");
  const CampaignRecord record = read_campaign_record(dir);
  if (record.spec.sha256 != spec_sha256)
    refuse(cj, "is of another spec (SHA-256 " + record.spec.sha256.substr(0, 12) + "...); a campaign directory holds one campaign");
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const bool file = fs::is_regular_file(e.symlink_status()), folder = fs::is_directory(e.symlink_status());
    if (file && (name.rfind(std::string(".tmp-") + kCampaignJsonName + "-", 0) == 0 ||
                 name.rfind(std::string(".tmp-") + kCampaignSummaryName + "-", 0) == 0)) {
      fs::remove(e.path(), ec);  // a killed run's, half-written
      continue;
    }
    if (!((file && (name == kCampaignJsonName || name == kCampaignSummaryName)) || (folder && (name == "pairs" || name == "tasks"))))
      refuse(e.path(), "is not part of a campaign directory; remove it or use another --out");
  }
  const std::set<std::string> known(ids.begin(), ids.end());
  check_entries(dir / "pairs", known, ".json", false);
  check_entries(dir / "tasks", known, "", true);
}

CampaignLock::CampaignLock(const fs::path& dir, std::ostream* progress) {
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) refuse(dir, "cannot be opened to lock it");
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  if (progress) *progress << "ttql-certify campaign: " << dir.string() << ": another run writes it; waiting for it to end\n";
  while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
  }
}

CampaignLock::~CampaignLock() {
  if (fd_ >= 0) ::close(fd_);
}

CampaignRecord read_campaign_record(const fs::path& dir) {
  CampaignRecord r;
  const fs::path cj = dir / kCampaignJsonName;
  try {
    r.text = read_file_limited(cj.string(), std::size_t{1} << 30);
    const JsonValue doc = read_json_strict(r.text);
    const JsonValue *format = doc.kind == JsonValue::Kind::object ? doc.find("format") : nullptr, *spec = nullptr, *tasks = nullptr;
    if (!format || format->text != kCampaignDirFormat || !(spec = doc.find("spec")) || !(tasks = doc.find("tasks")) ||
        tasks->kind != JsonValue::Kind::array)
      refuse(cj, std::string("is not a ") + kCampaignDirFormat + " file");
    r.spec = read_campaign_spec(spec->text, dir);
    if (tasks->items.size() != r.spec.tasks.size()) refuse(cj, "lists other tasks than its spec makes");
    for (std::size_t i = 0; i < tasks->items.size(); ++i) {
      const JsonValue& t = tasks->items[i];
      const JsonValue *id = t.kind == JsonValue::Kind::object ? t.find("id") : nullptr, *sha = id ? t.find("pair_sha256") : nullptr;
      if (!sha || id->text != r.spec.tasks[i].id) refuse(cj, "lists other tasks than its spec makes (at /tasks/" + std::to_string(i) + ")");
      r.pair_sha256.push_back(sha->text);
    }
    if (campaign_json_text(r.spec, r.pair_sha256) != r.text) refuse(cj, "was changed since ttql-certify wrote it");
  } catch (const InputError& e) {
    refuse(cj, "is not a campaign.json this tool wrote: " + std::string(e.what()));
  }
  return r;
}

}  // namespace ttql
