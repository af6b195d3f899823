// A campaign spec (`ttql-campaign/1`, docs/campaign.md): a family of MDP pairs, each certified
// by the main job with the same options, enumerated in one documented, deterministic order.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ttql/mdp/random_mdp.hpp"

namespace ttql {

inline constexpr const char* kCampaignFormat = "ttql-campaign/1";
inline constexpr std::size_t kMaxCampaignTasks = 1000000;

// One task: a pair (generated, or a listed file) and its place in the campaign.
struct CampaignTask {
  std::size_t index = 0;   // position in the enumeration order
  std::string id;          // stable: made of the task's parameters (or the file's name), never of its index
  std::size_t cell = 0;    // index into CampaignSpec::cells
  std::optional<RandomPairSpec> generated;  // the generator's arguments, name = id
  std::vector<std::pair<std::string, std::string>> params;  // key -> text, for campaign.json
  std::filesystem::path file;  // a listed pair file (as given, resolved against the spec's folder)
};

struct CampaignSpec {
  std::string name;
  std::string text;    // the spec's bytes
  std::string sha256;  // of text
  std::vector<std::string> options;  // main-job options for every task
  std::vector<std::string> cells;    // "states=5,actions=2,...": every key but seed; "pairs" for a list
  std::vector<CampaignTask> tasks;
};

// Reads a spec. Generated: "generate" holds lists for states, actions, successors, gamma,
// differ, distance (absent: the generator's default, one value) and "seed", a range "A..B"
// (or "A"). Tasks are the Cartesian product in that key order, the first key outermost and
// the seed innermost; a cell is one setting of every key but the seed. Listed: "pairs", a list
// of ttql-mdp-pair/1 files (relative to `spec_dir`), one cell, in list order; a task's id is the
// file's stem. Throws InputError (a JSON pointer and the reason; an unknown key names the
// nearest known one) on anything else: a wrong kind, an empty list, a value twice in a list, a
// value the generator refuses, an option that is the campaign's own (--out, --force, --json,
// -q, a PAIR argument), more than kMaxCampaignTasks tasks, or two tasks with one id.
CampaignSpec read_campaign_spec(const std::string& text, const std::filesystem::path& spec_dir);

// The pair file's bytes of a generated task (exactly what ttql-gen-pair writes for its
// arguments), or a listed file's bytes. Throws InputError::file if a listed file is unreadable.
std::string task_pair_bytes(const CampaignTask& task);

}  // namespace ttql
