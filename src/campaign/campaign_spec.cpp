#include "ttql/campaign/campaign_spec.hpp"

#include <algorithm>
#include <sstream>

#include "ttql/core/json_reader.hpp"
#include "ttql/core/names.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/core/sha256.hpp"
#include "ttql/mdp/input_file.hpp"

namespace ttql {
namespace {

// The generator's keys in enumeration order (outermost first); seed is innermost.
constexpr const char* kKeys[] = {"states", "actions", "successors", "gamma", "differ", "distance"};

std::string pointer(const std::string& base, std::size_t i) { return base + "/" + std::to_string(i); }

// A whole number in [lo, hi], from a JSON number's text.
std::uint64_t whole_number(const JsonValue& v, const std::string& ptr, std::uint64_t lo, std::uint64_t hi) {
  const bool digits = v.kind == JsonValue::Kind::number && !v.text.empty() && v.text.size() <= 19 &&
                      v.text.find_first_not_of("0123456789") == std::string::npos;
  const std::uint64_t n = digits ? std::stoull(v.text) : 0;
  if (!digits || n < lo || n > hi)
    throw InputError(ptr, "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return n;
}

// An exact rational from a string or a number, e.g. "0.05", 0.9, "1/20".
Rational rational_value(const JsonValue& v, const std::string& ptr) {
  if (v.kind != JsonValue::Kind::number && v.kind != JsonValue::Kind::string)
    throw InputError(ptr, "must be a decimal or P/Q (a string or a number), not " + std::string(kind_name(v.kind)));
  std::string why;
  const auto q = parse_rational(v.text, why);
  if (!q) throw InputError(ptr, "is not an exact rational: " + why);
  return *q;
}

// A list's values as text (for ids and campaign.json), each checked by `check`; none twice.
template <class Check>
std::vector<std::string> values(const JsonValue& g, const char* key, std::vector<std::string> fallback, Check check) {
  const JsonValue* list = g.find(key);
  const std::string ptr = std::string("/generate/") + key;
  if (!list) return fallback;
  require_kind(*list, JsonValue::Kind::array, ptr);
  if (list->items.empty()) throw InputError(ptr, "must hold at least one value");
  std::vector<std::string> out;
  std::vector<Rational> seen;
  for (std::size_t i = 0; i < list->items.size(); ++i) {
    const Rational value = check(list->items[i], pointer(ptr, i));
    if (std::find(seen.begin(), seen.end(), value) != seen.end())
      throw InputError(pointer(ptr, i), "repeats an earlier value of the list");
    seen.push_back(value);
    out.push_back(list->items[i].text);
  }
  return out;
}

std::pair<std::uint64_t, std::uint64_t> seed_range(const JsonValue& g) {
  const JsonValue* s = g.find("seed");
  if (!s) return {1, 1};
  const char* rule = "must be a range \"A..B\" (or \"A\") of whole numbers with A <= B";
  if (s->kind != JsonValue::Kind::string) throw InputError("/generate/seed", rule);
  const std::size_t dots = s->text.find("..");
  const std::string a = s->text.substr(0, dots), b = dots == std::string::npos ? a : s->text.substr(dots + 2);
  auto whole = [&](const std::string& t) {
    if (t.empty() || t.size() > 19 || t.find_first_not_of("0123456789") != std::string::npos)
      throw InputError("/generate/seed", rule);
    return std::stoull(t);
  };
  const std::uint64_t lo = whole(a), hi = whole(b);
  if (lo > hi) throw InputError("/generate/seed", rule);
  if (hi - lo >= kMaxCampaignTasks) throw InputError("/generate/seed", "holds more than " + std::to_string(kMaxCampaignTasks) + " seeds");
  return {lo, hi};
}

// A value's text as part of an id: '/' (of P/Q) becomes '_'.
std::string id_text(std::string t) {
  std::replace(t.begin(), t.end(), '/', '_');
  return t;
}

void generate(const JsonValue& g, CampaignSpec& spec) {
  require_kind(g, JsonValue::Kind::object, "/generate");
  check_keys(g, "/generate", {"states", "actions", "successors", "gamma", "differ", "distance", "seed"}, {});
  std::vector<std::vector<std::string>> lists;
  lists.push_back(values(g, "states", {"50"}, [](const JsonValue& v, const std::string& p) {
    return Rational(whole_number(v, p, 1, 100000000));
  }));
  lists.push_back(values(g, "actions", {"50"}, [](const JsonValue& v, const std::string& p) {
    return Rational(whole_number(v, p, 1, 1000));
  }));
  lists.push_back(values(g, "successors", {"0"}, [](const JsonValue& v, const std::string& p) {
    return Rational(whole_number(v, p, 0, kMaxSuccessors));
  }));
  lists.push_back(values(g, "gamma", {"0.9"}, [](const JsonValue& v, const std::string& p) {
    const Rational q = rational_value(v, p);
    if (q < 0 || q >= 1) throw InputError(p, "must be a discount factor in [0, 1)");
    return q;
  }));
  std::vector<std::string> differs;
  lists.push_back(values(g, "differ", {"gamma"}, [&](const JsonValue& v, const std::string& p) {
    const char* known[] = {"gamma", "r", "P", "all"};
    if (v.kind != JsonValue::Kind::string || std::find(std::begin(known), std::end(known), v.text) == std::end(known))
      throw InputError(p, "must be one of \"gamma\", \"r\", \"P\", \"all\"");
    return Rational(static_cast<long>(std::find(std::begin(known), std::end(known), v.text) - std::begin(known)));
  }));
  lists.push_back(values(g, "distance", {"0.05"}, [](const JsonValue& v, const std::string& p) {
    const Rational q = rational_value(v, p);
    if (q < 0 || q > 1) throw InputError(p, "must be a distance in [0, 1]");
    return q;
  }));
  const auto [seed_lo, seed_hi] = seed_range(g);
  std::size_t total = seed_hi - seed_lo + 1;
  for (const auto& l : lists)
    if ((total *= l.size()) > kMaxCampaignTasks)
      throw InputError("/generate", "makes more than " + std::to_string(kMaxCampaignTasks) + " tasks");
  // Odometer over the lists, the last fastest.
  std::vector<std::size_t> at(lists.size(), 0);
  for (bool more = true; more;) {
    RandomPairSpec r;
    std::string why;
    r.states = std::stoull(lists[0][at[0]]);
    r.actions = std::stoull(lists[1][at[1]]);
    r.successors = std::stoull(lists[2][at[2]]);
    r.gamma = *parse_rational(lists[3][at[3]], why);
    r.differ = lists[4][at[4]];
    r.distance = *parse_rational(lists[5][at[5]], why);
    if (r.successors > r.states)
      throw InputError(pointer("/generate/successors", at[2]), "is more than the states " + lists[0][at[0]] + " it is combined with");
    if (r.successors == 0 && r.states > 100000)
      throw InputError(pointer("/generate/states", at[0]), "is more than 100000, the most a dense pair (successors 0) has");
    if ((r.differ == "gamma" || r.differ == "all") && r.distance > r.gamma)
      throw InputError(pointer("/generate/distance", at[5]), "is more than the gamma " + lists[3][at[3]] + " it is combined with, and differ " +
                                                                r.differ + " moves the source's gamma to gamma - distance");
    std::string cell, base = "n" + lists[0][at[0]] + "-a" + lists[1][at[1]] + (r.successors ? "-k" + lists[2][at[2]] : "") + "-g" +
                             id_text(lists[3][at[3]]) + "-" + r.differ + "-d" + id_text(lists[5][at[5]]);
    for (std::size_t k = 0; k < lists.size(); ++k) cell += (k ? "," : "") + std::string(kKeys[k]) + "=" + lists[k][at[k]];
    spec.cells.push_back(cell);
    for (std::uint64_t seed = seed_lo;; ++seed) {
      CampaignTask t;
      t.index = spec.tasks.size();
      t.cell = spec.cells.size() - 1;
      r.seed = seed;
      r.name = t.id = base + "-s" + std::to_string(seed);
      if (!valid_pair_name(t.id)) throw InputError("/generate", "makes the task id '" + excerpt(t.id) + "', which " + kPairNameRule);
      for (std::size_t k = 0; k < lists.size(); ++k) t.params.emplace_back(kKeys[k], lists[k][at[k]]);
      t.params.emplace_back("seed", std::to_string(seed));
      t.generated = r;
      spec.tasks.push_back(std::move(t));
      if (seed == seed_hi) break;
    }
    std::size_t k = lists.size();
    while (k > 0 && ++at[k - 1] == lists[k - 1].size()) at[--k] = 0;
    more = k > 0;
  }
}

void listed(const JsonValue& pairs, const std::filesystem::path& spec_dir, CampaignSpec& spec) {
  require_kind(pairs, JsonValue::Kind::array, "/pairs");
  if (pairs.items.empty()) throw InputError("/pairs", "must hold at least one pair file");
  if (pairs.items.size() > kMaxCampaignTasks) throw InputError("/pairs", "holds more than " + std::to_string(kMaxCampaignTasks) + " files");
  spec.cells.push_back("pairs");
  for (std::size_t i = 0; i < pairs.items.size(); ++i) {
    const JsonValue& p = pairs.items[i];
    if (p.kind != JsonValue::Kind::string || p.text.empty()) throw InputError(pointer("/pairs", i), "must be a pair file's path");
    CampaignTask t;
    t.index = i;
    t.file = std::filesystem::path(p.text).is_absolute() ? std::filesystem::path(p.text) : spec_dir / p.text;
    t.id = std::filesystem::path(p.text).stem().string();
    if (!valid_pair_name(t.id)) throw InputError(pointer("/pairs", i), "gives the task id '" + excerpt(t.id) + "' (the file's stem), which " + kPairNameRule);
    for (const auto& other : spec.tasks)
      if (other.id == t.id) throw InputError(pointer("/pairs", i), "has the stem '" + t.id + "' of /pairs/" + std::to_string(other.index) + ": task ids must differ");
    t.params.emplace_back("file", p.text);
    spec.tasks.push_back(std::move(t));
  }
}

void options(const JsonValue& o, CampaignSpec& spec) {
  require_kind(o, JsonValue::Kind::array, "/options");
  for (std::size_t i = 0; i < o.items.size(); ++i) {
    const JsonValue& v = o.items[i];
    const std::string p = pointer("/options", i);
    if (v.kind != JsonValue::Kind::string) throw InputError(p, "must be a string, one word of the command line");
    const std::string flag = v.text.substr(0, v.text.find('='));
    for (const char* own : {"--out", "--force", "--json", "-q", "--quiet"})
      if (flag == own) throw InputError(p, std::string(own) + " is the campaign's own: each task writes its directory of the campaign");
    const bool value_follows = i > 0 && v.text.rfind("-", 0) != 0 && o.items[i - 1].text.rfind("--", 0) == 0 &&
                               o.items[i - 1].text.find('=') == std::string::npos;
    if (v.text.empty() || (v.text[0] != '-' && !value_follows) || v.text == "-")
      throw InputError(p, "is not an option: the pair of each task is the campaign's, not an argument");
    spec.options.push_back(v.text);
  }
}

}  // namespace

CampaignSpec read_campaign_spec(const std::string& text, const std::filesystem::path& spec_dir) {
  const JsonValue doc = read_json_strict(text);
  require_kind(doc, JsonValue::Kind::object, "");
  check_keys(doc, "", {"format", "name", "generate", "pairs", "options"}, {"format", "name"});
  const JsonValue& format = *doc.find("format");
  if (format.kind != JsonValue::Kind::string || format.text != kCampaignFormat)
    throw InputError("/format", std::string("must be \"") + kCampaignFormat + "\"");
  CampaignSpec spec;
  const JsonValue& name = *doc.find("name");
  if (name.kind != JsonValue::Kind::string || !valid_pair_name(name.text)) throw InputError("/name", std::string("must be a string that ") + kPairNameRule);
  spec.name = name.text;
  spec.text = text;
  spec.sha256 = sha256_hex(text);
  const JsonValue *g = doc.find("generate"), *p = doc.find("pairs");
  if (!g == !p) throw InputError("", "must hold exactly one of \"generate\" (generator settings) and \"pairs\" (a list of pair files)");
  if (const JsonValue* o = doc.find("options")) options(*o, spec);
  if (g) generate(*g, spec);
  else listed(*p, spec_dir, spec);
  return spec;
}

std::string task_pair_bytes(const CampaignTask& task) {
  if (!task.generated) {
    try {
      return read_pair_input(task.file.string(), kDefaultMaxInputMiB << 20);
    } catch (const InputError& e) {
      throw InputError::file(task.file.string() + ": " + e.reason);
    }
  }
  std::ostringstream out;
  write_random_pair(out, *task.generated);
  return out.str();
}

}  // namespace ttql
