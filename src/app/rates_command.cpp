#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <optional>

#include "ttql/app/command_line.hpp"
#include "ttql/core/comma_list.hpp"
#include "ttql/coq/coq_export.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/mdp/mdp.hpp"
#include "ttql/output/output_dir.hpp"
#include "ttql/paper/paper_results.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/documents/rate_documents.hpp"
#include "ttql/rates/rates_instances.hpp"
#include "ttql/report/report.hpp"

namespace ttql {
namespace {

// Consecutive n with one verdict share a range row, so files stay small; beyond this many n
// the sweep itself would take minutes.
constexpr std::size_t kMaxGridPoints = 10000000;
// The corrected Theorem 1's |S||A| from --pairs: an MDP the tool can read has far fewer.
constexpr std::uint64_t kMaxCorrectedPairs = 1000000000000;

constexpr const char* kDescription =
    "ttql-certify rates: Theorems 1-3, the harmonic-sum lemma and the Corollary's constants of\n"
    "'Target Transfer Q-Learning and Its Convergence Analysis', decided on concrete (gamma*beta, n)\n"
    "with certified MPFR interval arithmetic (exact rationals where they decide more).\n\n"
    "RANGE is a comma list of n, a..b and logspace:a..b:k. Each theorem and form gets one certificate\n"
    "per gamma*beta; consecutive n with one verdict share a range row (n_from..n_to), and summary.json\n"
    "merges rows with the same verdict.\n";

// {"gamma": g, "beta": [b_1, ...]} -> c_i = g * b_i.
DiscountedRatios read_beta_file(const std::string& path) {
  const JsonValue doc = read_json_strict(read_text_input(path, std::size_t{1} << 30, "--beta-file"));
  if (doc.kind != JsonValue::Kind::object) throw InputError("", "expected an object {\"gamma\": ..., \"beta\": [...]}");
  for (const auto& [k, v] : doc.members)
    if (k != "gamma" && k != "beta" && k != "format" && k != "seed") throw InputError(pointer_append("", k), "unknown key");
  const JsonValue* g = doc.find("gamma");
  const JsonValue* b = doc.find("beta");
  if (!g || !b) throw InputError(!g ? "/gamma" : "/beta", "missing required key");
  const Rational gamma = read_rational(*g, "/gamma");
  if (gamma < 0 || gamma >= 1) throw InputError("/gamma", "gamma outside [0, 1)");
  if (b->kind != JsonValue::Kind::array || b->items.empty()) throw InputError("/beta", "expected a non-empty array");
  DiscountedRatios d;
  for (std::size_t i = 0; i < b->items.size(); ++i) {
    const Rational beta = read_rational(b->items[i], pointer_append("/beta", i));
    if (beta < 0) throw InputError(pointer_append("/beta", i), "beta must be >= 0");
    d.sequence.push_back(gamma * beta);
  }
  return d;
}

struct RatesArgs {
  std::string ratios, n = kDefaultRatesN, delta = "1/20", e1 = "1", beta_file, lemma, pairs, range;
  OutputOptions output{.out = "rates-certs"};
  bool search = false, coq = false, fail_on_violation = false;
  bool n_given = false;  // --n was on the command line
  std::vector<std::string> empty_given;  // options given with an empty value ("--gamma-beta ''")
  unsigned precision = 128;
};

// "a:b,c:d" -> the pairs (a, b) of the harmonic-sum lemma.
std::vector<std::pair<std::uint64_t, std::uint64_t>> parse_lemma_pairs(const std::string& text) {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> lemma;
  for (const std::string& part : split_commas(text)) {
    const auto colon = part.find(':');
    const std::string item = "--lemma2 " + (part.empty() ? std::string("has an empty item") : quote_text(part, '\''));
    if (colon == std::string::npos) throw UsageError(item + ": each item is a:b, two integers with 1 <= a <= b");
    std::uint64_t a = 0, b = 0;
    try {
      a = parse_grid_integer(part.substr(0, colon), "a", 0);
      b = parse_grid_integer(part.substr(colon + 1), "b", 0);
    } catch (const std::invalid_argument& e) {
      throw UsageError(item + ": " + e.what());
    }
    if (a < 1) throw UsageError(item + ": a = 0, but Lemma 2 needs 1 <= a <= b");
    if (b < a) throw UsageError(item + ": b = " + std::to_string(b) + " < a = " + std::to_string(a) + ", but Lemma 2 needs 1 <= a <= b");
    lemma.emplace_back(a, b);
  }
  return lemma;
}

// Every series the options ask for.
std::vector<RateSeries> decide_requested(const RatesArgs& a, std::ostream& err) {
  // An option given with an empty value (a shell variable that was not set) is not "not given".
  if (!a.empty_given.empty()) throw UsageError(a.empty_given.front() + " is empty: give it a value, or leave it out");
  std::string why;
  auto delta = parse_rational(a.delta, why), e1 = parse_rational(a.e1, why);
  if (!delta || *delta <= 0 || *delta >= 1) throw UsageError("--delta must be a rational in (0, 1)");
  if (!e1 || *e1 < 0) throw UsageError("--e1 must be a rational >= 0");
  RatesOptions o;
  o.precision = a.precision;
  o.delta = *delta;
  o.e1 = *e1;
  // The corrected Theorem 1 needs both its constants, or neither.
  if (a.pairs.empty() != a.range.empty()) throw UsageError("--pairs and --range go together (the corrected Theorem 1 needs both)");
  if (!a.pairs.empty()) {
    const auto pairs = parse_rational(a.pairs, why), range = parse_rational(a.range, why);
    if (!pairs || denominator(*pairs) != 1 || *pairs < 1 || *pairs > rational_from_u64(kMaxCorrectedPairs))
      throw UsageError("--pairs must be an integer |S||A| in [1, 10^12]");
    if (!range || *range < 0) throw UsageError("--range must be a rational >= 0 (b - a = gamma (r_max - r_min) / (1 - gamma))");
    o.pairs = numerator(*pairs).convert_to<unsigned long>();
    o.range = *range;
  }
  std::vector<Rational> ratios;
  std::vector<std::uint64_t> ns = parse_n_range(a.n);
  if (ns.size() > kMaxGridPoints)
    throw UsageError("--n has " + std::to_string(ns.size()) + " points; certificates are written for at most " +
                     std::to_string(kMaxGridPoints) + " (use logspace:a..b:k for wide ranges)");
  std::vector<std::pair<std::uint64_t, std::uint64_t>> lemma;
  if (a.search) {
    for (int k = 0; k < 20; ++k) ratios.push_back(Rational(k, 20));
    ratios.push_back(Rational(99, 100));
    for (auto& r : ratios) canonicalize(r);
    ns = parse_n_range("1..200,logspace:300..1000000:12");
    for (std::uint64_t x = 1; x <= 30; ++x)
      for (std::uint64_t y = x; y <= 30; ++y) lemma.emplace_back(x, y);
  } else {
    if (!a.ratios.empty()) ratios = parse_nonnegative_rationals(a.ratios, "--gamma-beta");
    if (!a.lemma.empty()) lemma = parse_lemma_pairs(a.lemma);
    if (ratios.empty() && a.beta_file.empty() && lemma.empty())
      throw UsageError("give --gamma-beta, --beta-file, --lemma2 or --search");
  }
  // Every input is read and checked before any series is computed.
  for (const Rational& c : ratios) check_rates_request(DiscountedRatios{c, {}}, ns);
  std::optional<DiscountedRatios> sequence;
  std::vector<std::uint64_t> within;  // the n the beta file reaches
  if (!a.beta_file.empty()) {
    sequence = read_beta_file(a.beta_file);
    for (std::uint64_t n : ns)
      if (n <= sequence->max_n()) within.push_back(n);
    check_rates_request(*sequence, within);
    // An n the file cannot reach is an error when the user asked for it; the default grid is
    // cut at the file's reach, and said so.
    if (within.size() < ns.size()) {
      const std::string reach = "the beta file's " + std::to_string(sequence->sequence.size()) + " values reach n <= " +
                                std::to_string(sequence->max_n());
      if (a.n_given) throw UsageError("--n asks for n = " + std::to_string(ns.back()) + ", but " + reach);
      if (!a.output.quiet)
        err << "ttql-certify rates: " << reach << "; the " << (a.search ? "--search grid" : "default --n") << " is cut there for the beta file\n";
    }
  }
  std::vector<RateSeries> all;
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    if (!a.output.quiet)
      err << "ttql-certify rates: gamma*beta = " << to_rational_string(ratios[i]) << " (" << i + 1 << "/" << ratios.size() << ")\n";
    auto s = decide_rates(DiscountedRatios{ratios[i], {}}, ns, o);
    all.insert(all.end(), s.begin(), s.end());
  }
  if (sequence) {
    auto s = decide_rates(*sequence, within, o);
    all.insert(all.end(), s.begin(), s.end());
  }
  if (!lemma.empty()) all.push_back(decide_lemma2(lemma, a.precision));
  return all;
}

int rates(const RatesArgs& args, std::ostream& out, std::ostream& err) {
  OutputRequest request{args.output.out, args.output.force, "ttql-certify rates"};
  if (!args.beta_file.empty() && args.beta_file != "-") request.inputs.add(args.beta_file);
  request.progress = args.output.quiet ? nullptr : &err;
  check_output_directory(request);
  const std::vector<RateSeries> all = decide_requested(args, err);
  const unsigned precision = args.precision;
  const bool coq = args.coq, json = args.output.json, fail_on_violation = args.fail_on_violation;
  const std::string& out_dir = args.output.out;
  OutputFiles files;
  std::vector<std::string> coq_notes;
  std::vector<RatesLine> lines;
  for (const auto& s : all) {
    const std::string file = rate_file_name(s);
    files.emplace_back(file, dump_document(rate_certificate_json(s, precision, file)));
    if (coq) {
      if (auto script = coq_rates(s, file)) {
        for (const auto& n : script->not_covered) coq_notes.push_back(file + ": " + n);
        files.emplace_back(script->file, std::move(script->text));
      } else {
        coq_notes.push_back(file + ": no Coq script (" + coq_rates_why_none(s) + ")");
      }
    }
    lines.push_back(RatesLine{&s, "", ""});
  }
  const std::vector<ResultTally> tallies = tally_results({}, all);
  const ResultTally total = total_tally(tallies);
  const Json summary = rates_summary_json(all, precision);
  files.emplace_back("summary.json", dump_document(summary));
  const std::string coq_line = coq ? add_coq_report(files, coq_notes) : std::string();
  if (const std::string n = removed_notice(write_output_directory(request, files)); !n.empty())
    err << request.program << ": " << n << "\n";
  if (json) {
    out << dump_document(summary);
  } else if (args.output.quiet) {
    out << verdict_line(tallies) << "\n";
  } else {
    print_rates(out, "rates results (Theorems 1-3, Corollary 1 and Lemma 2 on (gamma*beta*, n); no MDP involved):", lines,
                precision);
    out << "certificates: " << out_dir << "/\n" << coq_line << verdict_line(tallies) << "\n";
  }
  if (total.undecided) return kExitUndecided;
  return total.violated && fail_on_violation ? kExitViolated : kExitDecided;
}

}  // namespace

Command add_rates_command(CLI::App& root, std::ostream& out, std::ostream& err) {
  auto a = std::make_shared<RatesArgs>();
  CLI::App* app = root.add_subcommand("rates", "Theorems 1-3, Lemma 2 and Corollary 1 on a grid of (gamma*beta*, n)");
  app->footer(std::string("\n") + kDescription + "\nExit codes: 0 every instance decided; 1 with --fail-on-violation: some violated; 2 usage or bad\n"
              "input (nothing written); 3 some undecided; 5 internal inconsistency (a bug).");
  app->add_option("--gamma-beta", a->ratios, "comma list of exact rationals c = gamma*beta* >= 0");
  CLI::Option* n_option = app->add_option("--n", a->n, "the n grid (default 1..100,1000,10000,100000,1000000; with --beta-file, cut at its reach)");
  app->add_option("--delta", a->delta, "Theorem 1's delta in (0,1) (default 1/20)");
  app->add_option("--e1", a->e1, "Theorem 1's E_1 >= 0 (default 1)");
  app->add_option("--pairs", a->pairs, "|S||A| for the corrected Theorem 1 (with --range; docs/experiments.md)");
  app->add_option("--range", a->range, "b - a = gamma (r_max - r_min)/(1 - gamma) >= 0 for the corrected Theorem 1 (with --pairs)");
  app->add_option("--beta-file", a->beta_file, "a sequence {\"gamma\": g, \"beta\": [b_1, ...]}: c_i = g b_i (Theorem 1 only; '-': stdin)");
  app->add_option("--lemma2", a->lemma, "comma list of a:b pairs for the harmonic-sum lemma");
  // The search has its own grid, ratios and lemma pairs: these options would be ignored.
  app->add_flag("--search", a->search, "counterexample search over the documented grid (docs/rates.md)")
      ->excludes(n_option)
      ->excludes("--gamma-beta")
      ->excludes("--lemma2");
  app->add_option("--precision", a->precision, "MPFR bits (default 128)")->check(CLI::Range(53u, 100000u));
  add_output_options(*app, a->output,
                     {.out = output_directory_help("./rates-certs"),
                      .json = "summary.json",
                      .quiet = "stdout has the verdict line only"});
  app->add_flag("--fail-on-violation", a->fail_on_violation, "exit 1 when every instance is decided but some is violated");
  app->add_flag("--coq", a->coq, "also write a Coq proof script beside each certificate that has one (docs/coq.md)");
  return Command{app, "ttql-certify rates",
                 [a, app, n_option, &out, &err] {
                   a->n_given = n_option->count() > 0;
                   for (const CLI::Option* o : app->get_options())
                     if (o->get_expected_min() > 0 && o->count() > 0 && o->as<std::string>().empty())
                       a->empty_given.push_back(o->get_name());
                   return rates(*a, out, err);
                 },
                 [a] { return a->beta_file; }};  // the only input file
}

}  // namespace ttql
