// The checks of docs/certificate-spec.md, shared by the per-theorem files.
#pragma once
#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "json_doc.hpp"
#include "mdp_file.hpp"

namespace chk {

// A corner (P_i, r_j, gamma_k) of the auxiliary-MDP cube; 0 = source, 1 = target.
struct Corner {
  int p, r, g;
  bool operator==(const Corner&) const = default;
};
std::string label(Corner c);                    // "P1,r2,g1"
const std::array<Corner, 8>& all_corners();     // P outermost, gamma innermost
Mdp corner_mdp(const PairFile& pair, Corner c);
bool same_mdp(const PairFile& pair, Corner a, Corner b);  // equal as data, component by component

struct QStar {
  std::vector<Corner> same;  // corners whose MDP this certificate solves
  std::vector<Interval> q;   // S*A enclosures
};

// What a certificate may use of the others: the verified Q* and Delta certificates it names.
struct Context {
  const PairFile& pair;
  std::function<const QStar&(const std::string& file, const std::string& ptr)> qstar;
  std::function<Interval(const std::string& ptr)> delta;  // lhs of delta.json
};

// Each rejects (code 4) on the first rule it finds broken; returning means verified.
QStar verify_qstar(const Node& doc, const PairFile& pair);
void verify_delta(const Node& doc, Context& ctx);
void verify_prop1(const Node& doc, Context& ctx);
void verify_chain(const Node& doc, Context& ctx);
void verify_step(const Node& doc, Context& ctx);
// Rates certificates; `pair` is needed only for those written by ttql-certify PAIR.json.
void verify_rates(const Node& doc, const PairFile* pair);
bool is_rates_theorem(const std::string& theorem);
// Theorem 1 audit certificates: counts, verdicts and Clopper-Pearson bounds (rule 14).
void verify_audit(const Node& doc);

// Rule 5: verdict from lhs and rhs; returns lhs.
Interval check_sides_and_verdict(const Node& doc);
// Enclosure of ||Q_a - Q_b||_inf and the first (s,a) attaining its upper end.
std::pair<Interval, std::size_t> sup_distance(const QStar& a, const QStar& b);

struct Result {
  bool verified = false;  // set in exactly one place: Checker::check, after every rule passed
  int code = 2;
  std::string pointer, reason;
};

class Checker {
 public:
  explicit Checker(std::optional<std::string> mdp_path) : mdp_path_(std::move(mdp_path)) {}
  // Verifies one certificate (and, through it, the certificates it names). Never throws.
  Result check(const std::filesystem::path& file);
  // Verifies summary.json of a directory and every certificate in it, one result per file.
  std::vector<std::pair<std::string, Result>> check_directory(const std::filesystem::path& dir);

 private:
  struct Loaded {
    Node doc;
    std::optional<QStar> qstar;
    std::optional<Interval> lhs;
  };
  std::optional<std::string> mdp_path_;
  std::map<bool, PairFile> pairs_;  // by `normalized`
  std::map<std::string, Result> results_;
  std::map<std::string, Loaded> loaded_;
  std::vector<std::string> in_progress_;

  const PairFile& pair(bool normalized);
  const Loaded& verified(const std::filesystem::path& file);  // throws Failure
  const Loaded& dependency(const std::filesystem::path& dir, const std::string& name, const std::string& ptr);
  void verify_summary(const std::filesystem::path& dir);
};

}  // namespace chk
