#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <thread>

#include "campaign.hpp"
#include "campaign_listing.hpp"
#include "checker.hpp"

extern char** environ;

namespace chk {
namespace {

namespace fs = std::filesystem;

// A campaign's tasks as the spec makes them: id, cell, params (key, text).
struct SpecTask {
  std::string id, cell;
  std::vector<std::pair<std::string, std::string>> params;
};

std::vector<std::string> list_texts(const Node& g, const char* key, const char* fallback) {
  const Node* list = find(g, key);
  if (!list) return {fallback};
  std::vector<std::string> out;
  // The producer reads a JSON integer as its value, so the number -0 is the text "0" there too.
  for (const Node& v : array(*list, child("/generate", key))) out.push_back(v.kind == Node::number && v.text == "-0" ? "0" : v.text);
  if (out.empty()) reject(child("/generate", key), "an empty list makes no task");
  return out;
}

// The spec's enumeration (docs/campaign.md): the generator keys in this order, the first
// outermost, then the seed innermost; or the listed files in order.
std::vector<SpecTask> enumerate(const Node& spec, std::vector<std::string>& cells) {
  std::vector<SpecTask> tasks;
  if (const Node* pairs = find(spec, "pairs")) {
    cells = {"pairs"};
    for (const Node& p : array(*pairs, "/pairs")) tasks.push_back({fs::path(p.text).stem().string(), "pairs", {{"file", p.text}}});
    return tasks;
  }
  const Node& g = at(spec, "", "generate");
  const char* keys[] = {"states", "actions", "successors", "gamma", "differ", "distance"};
  const char* fallbacks[] = {"50", "50", "0", "0.9", "gamma", "0.05"};
  std::vector<std::vector<std::string>> lists;
  for (int k = 0; k < 6; ++k) lists.push_back(list_texts(g, keys[k], fallbacks[k]));
  std::uint64_t lo = 1, hi = 1;
  if (const Node* s = find(g, "seed")) {
    const std::string& t = str(*s, "/generate/seed");
    const std::size_t dots = t.find("..");
    const std::string a = t.substr(0, dots), b = dots == std::string::npos ? a : t.substr(dots + 2);
    auto whole = [&](const std::string& x) {
      if (x.empty() || x.size() > 19 || x.find_first_not_of("0123456789") != std::string::npos) reject("/generate/seed", "not a range A..B");
      return std::stoull(x);
    };
    lo = whole(a), hi = whole(b);
    if (lo > hi || hi - lo >= 1000000) reject("/generate/seed", "not a range A..B of at most 10^6 seeds");
  }
  auto id_text = [](std::string t) { return std::replace(t.begin(), t.end(), '/', '_'), t; };
  std::vector<std::size_t> at_(6, 0);
  for (bool more = true; more;) {
    std::string cell;
    for (int k = 0; k < 6; ++k) cell += (k ? "," : "") + std::string(keys[k]) + "=" + lists[k][at_[k]];
    cells.push_back(cell);
    const std::string base = "n" + lists[0][at_[0]] + "-a" + lists[1][at_[1]] + (lists[2][at_[2]] != "0" ? "-k" + lists[2][at_[2]] : "") +
                             "-g" + id_text(lists[3][at_[3]]) + "-" + lists[4][at_[4]] + "-d" + id_text(lists[5][at_[5]]);
    for (std::uint64_t seed = lo;; ++seed) {
      SpecTask t{base + "-s" + std::to_string(seed), cell, {}};
      for (int k = 0; k < 6; ++k) t.params.emplace_back(keys[k], lists[k][at_[k]]);
      t.params.emplace_back("seed", std::to_string(seed));
      tasks.push_back(std::move(t));
      if (tasks.size() > 1000000) reject("/generate", "more than 10^6 tasks");
      if (seed == hi) break;
    }
    std::size_t k = 6;
    while (k > 0 && ++at_[k - 1] == lists[k - 1].size()) at_[--k] = 0;
    more = k > 0;
  }
  return tasks;
}

// The names in `dir`: exactly `want` (files or directories), else reject naming the first odd one.
void expect_entries(const fs::path& dir, const std::set<std::string>& want, bool dirs, const std::string& where) {
  std::set<std::string> seen;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const bool kind = dirs ? fs::is_directory(e.symlink_status()) : fs::is_regular_file(e.symlink_status());
    if (!want.count(name) || !kind) reject(where, "holds " + shown(name) + ", which is no task of the campaign's spec");
    seen.insert(name);
  }
  for (const auto& w : want)
    if (!seen.count(w)) reject(where, "lacks " + shown(w) + ": a task of the spec is missing");
}

// The spec's options that change what a task directory holds, each tied to the directories
// (docs/campaign.md, "What the checker ties"); the rest change no byte of them.
struct BoundOptions {
  bool no_rates = false, coq = false, normalize = false;
  std::string mode, rates_n = "1..100,1000,10000,100000,1000000", rates_precision = "128";
};

// The options as ttql-certify reads them ("--x v" or "--x=v"); unchecked() on any option the
// checker cannot tie to the task directories, or one given twice.
BoundOptions bind_options(const std::vector<std::string>& options) {
  BoundOptions b;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < options.size(); ++i) {
    std::string name = options[i], value;
    const std::size_t eq = name.find('=');
    const bool inline_value = name.rfind("--", 0) == 0 && eq != std::string::npos;
    if (inline_value) value = name.substr(eq + 1), name = name.substr(0, eq);
    auto needs_value = [&] {
      if (!inline_value) {
        if (i + 1 == options.size()) unchecked("the spec's option " + shown(name) + " has no value");
        value = options[++i];
      }
    };
    const bool flag = name == "--no-rates" || name == "--coq" || name == "--normalize" || name == "-q" || name == "--quiet" || name == "--json" ||
                      name == "--force";
    if (flag && inline_value) unchecked("the spec's option " + shown(options[i]) + " is a flag given a value, which the checker does not tie to the tasks");
    if (!seen.insert(name).second) unchecked("the spec gives the option " + shown(name) + " twice");
    if (name == "--no-rates") b.no_rates = true;
    else if (name == "--coq") b.coq = true;
    else if (name == "--normalize") b.normalize = true;
    else if (name == "--mode") needs_value(), b.mode = value;
    else if (name == "--rates-n") needs_value(), b.rates_n = value;
    else if (name == "--rates-precision") needs_value(), b.rates_precision = value;
    else if (name == "--max-input-mib") needs_value();  // a limit: refuses a task, changes no byte
    else if (flag || (name == "--fail-on-violation" && (!inline_value || value == "pair" || value == "all"))) {
    }  // stdout, exit code or overwriting only
    else
      unchecked("the spec's option " + shown(options[i]) + " is one the checker cannot tie to the task directories, so the campaign is not verified");
  }
  return b;
}

// An n grid ("1..100,1000") as merged ranges, so equal grids compare equal however written;
// empty if it is no grid.
std::vector<std::pair<std::uint64_t, std::uint64_t>> grid(const std::string& text) {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> r, merged;
  for (std::size_t at = 0; at <= text.size();) {
    std::size_t comma = text.find(',', at);
    if (comma == std::string::npos) comma = text.size();
    const std::string part = text.substr(at, comma - at);
    const std::size_t dots = part.find("..");
    const std::string a = part.substr(0, dots), b = dots == std::string::npos ? a : part.substr(dots + 2);
    for (const std::string& x : {a, b})
      if (x.empty() || x.size() > 18 || x.find_first_not_of("0123456789") != std::string::npos) return {};
    r.emplace_back(std::stoull(a), std::stoull(b));
    if (r.back().first > r.back().second) return {};
    at = comma + 1;
  }
  std::sort(r.begin(), r.end());
  for (const auto& x : r)
    if (!merged.empty() && x.first <= merged.back().second + 1) merged.back().second = std::max(merged.back().second, x.second);
    else merged.push_back(x);
  return merged;
}

// A task directory made with the spec's options: rates and their grid and precision, Coq
// scripts, normalization, the Q* method (each a rule of docs/campaign.md).
void check_options(const fs::path& dir, const std::set<std::string>& files, const BoundOptions& b, const std::string& where) {
  const Node s = parse_json(read_file((dir / "summary.json").string()));
  const std::string p = where + "/summary.json";
  const Node& coverage = at(s, p, "coverage");
  bool skipped = false;
  for (const Node& n : array(at(coverage, p + "/coverage", "not_evaluated"), p + "/coverage/not_evaluated"))
    skipped = skipped || (n.kind == Node::string && n.text == "rates (--no-rates)");
  const Node* grid_text = find(s, "rates_n_evaluated");
  const bool rates_files = std::any_of(files.begin(), files.end(), [](const std::string& f) { return f.rfind("thm", 0) == 0 || f.rfind("corollary", 0) == 0; });
  if (b.no_rates && (!skipped || grid_text || rates_files || !array(at(s, p, "rates"), p + "/rates").empty()))
    reject(p, "has rates results, but the spec's options say --no-rates");
  if (!b.no_rates) {
    if (skipped || !grid_text) reject(p + "/coverage", "says rates were not evaluated, but the spec's options do not say --no-rates");
    const auto want = grid(b.rates_n);
    if (want.empty()) unchecked("the spec's --rates-n " + shown(b.rates_n) + " is no n grid the checker reads");
    if (grid(str(*grid_text, p + "/rates_n_evaluated")) != want) reject(p + "/rates_n_evaluated", "is not the spec's --rates-n grid " + shown(b.rates_n));
    for (const std::string& f : files)
      if (f.rfind("thm", 0) == 0 || f.rfind("corollary", 0) == 0)
        if (f.size() > 5 && f.substr(f.size() - 5) == ".json" && at(parse_json(read_file((dir / f).string())), where + "/" + f, "precision_bits").text != b.rates_precision)
          reject(where + "/" + f + " at /precision_bits", "is not the spec's --rates-precision " + shown(b.rates_precision));
  }
  const bool coq_files = files.count("pair.v") || files.count("coq-report.txt");
  if (b.coq && !files.count("pair.v")) reject(where, "lacks pair.v, but the spec's options say --coq");
  if (!b.coq && coq_files) reject(where, "holds Coq scripts, but the spec's options do not say --coq");
  if ((at(at(s, p, "input"), p + "/input", "normalized").text == "true") != b.normalize)
    reject(p + "/input/normalized", b.normalize ? "is not true, but the spec's options say --normalize" : "is true, but the spec's options do not say --normalize");
  if (b.mode == "exact" || b.mode == "enclose")
    for (const char* q : {"qstar-source.json", "qstar-target.json"})
      if (files.count(q) && str_at(parse_json(read_file((dir / q).string())), where + "/" + q, "method") != b.mode)
        reject(where + "/" + q + " at /method", "is not the spec's --mode " + b.mode);
}

// Rejects unless `path` is a plain file (not a link, FIFO or device): checked before it is
// opened, so a FIFO in its place cannot block the check.
void plain_file(const fs::path& path, const std::string& where) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) reject(where, "is missing");
  if (!S_ISREG(st.st_mode)) reject(where, "is not a plain file (a link, FIFO, directory or device)");
}

// A task directory: its manifest binds every file (and nothing else is there), then every
// rule of the single-directory check with the task's pair.
void verify_task(const fs::path& dir, const fs::path& pair, const std::string& id, const BoundOptions& options) {
  const std::string where = "/tasks/" + id;
  plain_file(dir / "ttql-manifest.json", where + "/ttql-manifest.json");
  const Node m = parse_json(read_file((dir / "ttql-manifest.json").string()));
  std::set<std::string> listed{"ttql-manifest.json"};
  for (const Member& f : at(m, where + "/ttql-manifest.json", "files").members) {
    if (f.key.find('/') != std::string::npos || !fs::is_regular_file(fs::symlink_status(dir / f.key)) ||
        sha256_hex(read_file((dir / f.key).string())) != f.value.text)
      reject(where + "/" + f.key, "is not the file its manifest lists (missing or changed)");
    listed.insert(f.key);
  }
  expect_entries(dir, listed, false, where);
  Checker checker({pair.string()}, false);
  for (const auto& [file, r] : checker.check_directory(dir))
    if (!r.verified) throw Failure{r.code, where + "/" + fs::path(file).filename().string() + (r.pointer.empty() ? "" : " at " + r.pointer), r.reason};
  check_options(dir, listed, options, where);
}

// ttql-gen-pair as `--gen-pair` names it, else beside the checker's build directory
// (build/checker/ttql-check -> build/ttql-gen-pair), beside the checker (an install's bin/),
// else on PATH; "" if none is an executable file.
std::string locate_gen_pair(const std::string& given) {
  if (!given.empty()) return given;
  auto executable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (const fs::path& p : {self.parent_path().parent_path() / "ttql-gen-pair", self.parent_path() / "ttql-gen-pair"})
      if (executable(p)) return p.string();
  const char* path = std::getenv("PATH");
  for (std::string rest = path ? path : ""; !rest.empty();) {
    const std::size_t colon = rest.find(':');
    const std::string d = rest.substr(0, colon);
    rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
    if (!d.empty() && executable(fs::path(d) / "ttql-gen-pair")) return (fs::path(d) / "ttql-gen-pair").string();
  }
  return "";
}

// The SHA-256 of the pair ttql-gen-pair writes for a generated task: the producer's own
// generation of it (src/campaign/campaign_spec.cpp, write_random_pair with the task's settings
// and the id as its name) is what ttql-gen-pair writes for these options (tests/campaign.sh).
std::string generated_pair_sha256(const std::string& gen, const std::vector<std::pair<std::string, std::string>>& params, const std::string& id,
                                  const std::string& where) {
  std::vector<std::string> args{gen};
  for (const auto& [key, value] : params)
    if (key != "successors" || value != "0") args.push_back("--" + key + "=" + value);  // 0: dense rows, the default
  args.push_back("--name=" + id);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const char* tmpdir = std::getenv("TMPDIR");
  std::string temp = std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/ttql-check-gen-XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) unchecked("cannot create a temporary file for ttql-gen-pair's output");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fd, 1);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addclose(&actions, fd);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, gen.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fd);
  int status = 0;
  if (rc == 0)
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  std::string bytes;
  const bool ok = rc == 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (ok) bytes = read_file(temp, std::size_t{1} << 40);
  ::unlink(temp.c_str());
  if (rc != 0) unchecked("cannot run ttql-gen-pair " + shown(gen) + " (give it with --gen-pair PATH)");
  if (WIFEXITED(status) && WEXITSTATUS(status) == 2) reject(where, "has settings ttql-gen-pair refuses (exit 2): no pair of the spec");
  if (!ok) unchecked("ttql-gen-pair " + shown(gen) + " failed on " + where);
  return sha256_hex(bytes);
}

}  // namespace

// campaign.json against the spec it embeds: the task list, in order, each task exactly once.
Listing read_listing(const fs::path& dir) {
  plain_file(dir / "campaign.json", "/campaign.json");
  const Node c = parse_json(read_file((dir / "campaign.json").string()));
  expect_keys(c, "", {"format", "name", "spec_sha256", "spec", "options", "summary", "tasks"});
  if (str_at(c, "", "format") != "ttql-campaign-dir/1") malformed("/format", "not ttql-campaign-dir/1");
  if (str_at(c, "", "summary") != "campaign-summary.json") reject("/summary", "is not campaign-summary.json");
  Listing l;
  const std::string& text = str_at(c, "", "spec");
  l.spec_sha256 = sha256_hex(text);
  if (l.spec_sha256 != str_at(c, "", "spec_sha256")) reject("/spec_sha256", "is not the SHA-256 of /spec");
  const Node spec = parse_json(text);
  if (str_at(spec, "", "format") != "ttql-campaign/1") reject("/spec", "is not a ttql-campaign/1 spec");
  l.name = str_at(spec, "", "name");
  if (l.name != str_at(c, "", "name")) reject("/name", "is not the spec's name");
  const Node* spec_options = find(spec, "options");
  if (!(at(c, "", "options") == (spec_options ? *spec_options : Node{Node::array, "", {}, {}})))
    reject("/options", "are not the spec's options");
  const std::vector<SpecTask> tasks = enumerate(spec, l.cells);
  const auto& listed = array(at(c, "", "tasks"), "/tasks", tasks.size());
  std::set<std::string> ids;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Node& t = listed[i];
    const std::string p = child("/tasks", i);
    expect_keys(t, p, {"index", "id", "cell", "params", "pair", "pair_sha256", "dir"});
    const std::string& id = tasks[i].id;
    if (at(t, p, "index").text != std::to_string(i) || str_at(t, p, "id") != id || str_at(t, p, "cell") != tasks[i].cell ||
        str_at(t, p, "pair") != "pairs/" + id + ".json" || str_at(t, p, "dir") != "tasks/" + id)
      reject(p, "is not task " + std::to_string(i) + " of the spec (" + shown(id) + ")");
    const auto& params = at(t, p, "params").members;
    bool same = params.size() == tasks[i].params.size();
    for (std::size_t k = 0; same && k < params.size(); ++k)
      same = params[k].key == tasks[i].params[k].first && params[k].value.text == tasks[i].params[k].second;
    if (!same) reject(child(p, "params"), "are not the spec's for this task");
    if (!ids.insert(id).second) reject(p, "repeats the id of an earlier task");
    l.ids.push_back(id);
    l.cell_of.push_back(tasks[i].cell);
    l.pair_sha256.push_back(str_at(t, p, "pair_sha256"));
    l.params.push_back(tasks[i].params);
  }
  l.generated = !find(spec, "pairs");
  if (spec_options)
    for (std::size_t i = 0; i < array(*spec_options, "/spec/options").size(); ++i) l.options.push_back(str(spec_options->items[i], child("/spec/options", i)));
  return l;
}

int campaign_main(int argc, char** argv) {
  static const char* kUsage = "usage: ttql-check campaign DIR [--jobs N] [--gen-pair PATH]\n";
  std::string dir_text, gen_given;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--jobs" && i + 1 < argc) {
      const std::string n = argv[++i];
      if (n.empty() || n.size() > 4 || n.find_first_not_of("0123456789") != std::string::npos || std::stoul(n) == 0)
        return std::cerr << "ttql-check campaign: --jobs needs a whole number in [1, 9999]\n", 2;
      jobs = static_cast<unsigned>(std::stoul(n));
    } else if (a == "--gen-pair" && i + 1 < argc && argv[i + 1][0] != '\0') {
      gen_given = argv[++i];
    } else if (a.empty() || a[0] == '-' || !dir_text.empty())
      return std::cerr << kUsage, 2;
    else
      dir_text = a;
  }
  if (dir_text.empty()) return std::cerr << kUsage, 2;
  const fs::path dir = dir_text;
  auto report = [&](const Failure& f) {
    std::cout << shown(dir_text, 4096) << ": " << (f.code == 4 ? "REJECTED" : f.code == 3 ? "UNCHECKED" : "MALFORMED") << " at "
              << (f.pointer.empty() ? "/" : f.pointer) << ": " << f.reason << "\n";
    return f.code;
  };
  Listing l;
  BoundOptions options;
  try {
    l = read_listing(dir);
    options = bind_options(l.options);
    // Every task exactly once: the directory holds these entries and nothing else.
    for (const auto& [name, folder] : std::vector<std::pair<const char*, bool>>{{"campaign.json", false}, {"campaign-summary.json", false}, {"pairs", true}, {"tasks", true}})
      if (!(folder ? fs::is_directory(fs::symlink_status(dir / name)) : fs::is_regular_file(fs::symlink_status(dir / name))))
        reject(std::string("/") + name, "is missing (or not a plain file or directory)");
    std::set<std::string> top{"campaign.json", "campaign-summary.json", "pairs", "tasks"}, pairs, task_dirs;
    for (const auto& e : fs::directory_iterator(dir))
      if (!top.count(e.path().filename().string())) reject("/", "holds " + shown(e.path().filename().string()) + ", which is no part of a campaign");
    for (const auto& id : l.ids) pairs.insert(id + ".json"), task_dirs.insert(id);
    expect_entries(dir / "pairs", pairs, false, "/pairs");
    expect_entries(dir / "tasks", task_dirs, true, "/tasks");
  } catch (const Failure& f) {
    return report(f);
  }
  // A generated family is the pairs ttql-gen-pair makes from the spec's settings: without it,
  // the pair files are bound to nothing but campaign.json's hashes, so nothing is verified.
  std::string gen;
  if (l.generated && (gen = locate_gen_pair(gen_given)).empty())
    return report(Failure{3, "/", "needs --gen-pair PATH (ttql-gen-pair, found neither beside the checker nor on PATH) to tie each pair "
                                  "file to the pair the spec's settings generate"});
  // Each task, on `jobs` threads: its pair file's hash (and, generated, ttql-gen-pair's bytes
  // for its settings), its manifest, every single-directory rule.
  std::vector<std::optional<Failure>> failures(l.ids.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next++) < l.ids.size();) {
      try {
        const fs::path pair = dir / "pairs" / (l.ids[i] + ".json");
        if (sha256_hex(read_file(pair.string(), std::size_t{1} << 40)) != l.pair_sha256[i])
          reject("/pairs/" + l.ids[i] + ".json", "is not the pair campaign.json names (SHA-256 differs)");
        if (l.generated && generated_pair_sha256(gen, l.params[i], l.ids[i], "/pairs/" + l.ids[i] + ".json") != l.pair_sha256[i])
          reject("/pairs/" + l.ids[i] + ".json", "is not the pair ttql-gen-pair generates for the task's settings");
        verify_task(dir / "tasks" / l.ids[i], pair, l.ids[i], options);
      } catch (const Failure& f) {
        failures[i] = f;
      } catch (const std::exception& e) {
        failures[i] = Failure{2, "/tasks/" + l.ids[i], e.what()};
      }
    }
  };
  std::vector<std::thread> pool(std::min<std::size_t>(jobs, std::max<std::size_t>(l.ids.size(), 1)) - 1);
  for (auto& t : pool) t = std::thread(work);
  work();
  for (auto& t : pool) t.join();
  int code = 0;
  for (const auto& f : failures)  // 2 over 4 over 3, as for single directories
    if (f) code = code == 2 || report(*f) == 2 ? 2 : code == 4 || f->code == 4 ? 4 : 3;
  if (code) return std::cout << shown(dir_text, 4096) << ": campaign not verified\n", code;
  try {
    if (!(parse_json(read_file((dir / "campaign-summary.json").string())) == expected_summary(dir, l)))
      reject("/campaign-summary.json", "is not the summary its tasks' summary.json files give");
  } catch (const Failure& f) {
    return report(f);
  }
  // Listed pairs are the family as copied: their hashes, for a reviewer to compare with the originals.
  if (!l.generated)
    for (std::size_t i = 0; i < l.ids.size(); ++i) std::cout << "pair " << l.pair_sha256[i] << "  pairs/" << l.ids[i] << ".json\n";
  std::cout << shown(dir_text, 4096) << ": campaign verified (" << l.ids.size() << " tasks, " << l.cells.size() << " cells)\n";
  return 0;
}

}  // namespace chk
