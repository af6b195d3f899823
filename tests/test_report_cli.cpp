// ttql-certify report from outside: what it writes for the bundled certificates, and every way
// it must refuse (exit 2, nothing written): a missing pair file, a tampered certificate, a
// checker that is not ttql-check, an edited experiment, an --out inside a read directory.
#include <catch2/catch.hpp>
#include <tuple>
#include <filesystem>
#include <optional>
#include <regex>
#include <stdlib.h>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "svg_extent.hpp"
#include "ttql/report/pdf_print.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using test::slurp;
using test::write_file;

namespace {

const std::string kSrc = TTQL_SOURCE_DIR;
const std::string kHandCerts = kSrc + "/certs/hand-pair";
const std::string kHand = kSrc + "/examples/hand-pair.json";
const std::string kCheck = TTQL_CHECK_BINARY;

test::Run report(std::vector<std::string> args) {
  args.insert(args.begin(), "report");
  args.insert(args.end(), {"--checker", kCheck});
  return test::run(args);
}

void copy_dir(const fs::path& from, const fs::path& to) { fs::copy(from, to, fs::copy_options::recursive); }

// The <tr> of the results table whose heading is `heading`.
std::string result_row(const std::string& html, const std::string& heading) {
  const auto at = html.find("<strong>" + heading + "</strong>");
  if (at == std::string::npos) return "";
  const auto start = html.rfind("<tr", at), end = html.find("</tr>", at);
  return html.substr(start, end - start);
}

}  // namespace

TEST_CASE("report: the hand pair's page has the table, Q*, Delta and plots, verified by ttql-check") {
  const test::TempDir tmp("report-hand");
  const fs::path out = tmp / "report.html";
  const test::Run r = report({kHandCerts, "--mdp", kHand, "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string html = slurp(out);
  CHECK_THAT(html, Catch::Contains("<table id=\"results-table\">"));
  CHECK_THAT(html, Catch::Contains("verified: ttql-check verified all 84 files"));
  // Beside the verdicts, what the run evaluated and what not (summary.json's coverage).
  CHECK_THAT(html, Catch::Contains("<ul id=\"coverage\">\n<li><code>" + kHandCerts +
                                   "</code> covers Q* of the 8 corners&#39;"));
  CHECK_THAT(html, Catch::Contains("on n = 1..100,1000,10000,100000,1000000. <strong>Not evaluated:</strong> Theorem 1 audit "
                                   "(ttql-certify audit).</li>"));
  // Delta = 89/228 exactly, shown rounded outward with the exact value on hover.
  CHECK_THAT(html, Catch::Contains("89/228 ∈ [0.39035, 0.390351]"));
  // Q* of the source: Q*(0,0) = 2 exactly (docs/certificate-spec.md), the greedy action marked.
  CHECK_THAT(html, Catch::Contains("<td class=\"num policy\">2</td>"));
  // Theorem 3's middle form fails at n = 1, 2 and holds from 3 on: corrected.
  CHECK_THAT(result_row(html, "Theorem 3 (middle form)"), Catch::Contains("s-corrected"));
  CHECK_THAT(result_row(html, "Theorem 3 (middle form)"), Catch::Contains("violated at n = 1, 2"));
  // Proposition 1 holds on the hand pair, but Paper.v refutes it over all of Omega: the status
  // says both, not a green "holds" beside its own refutation.
  CHECK_THAT(result_row(html, "Proposition 1"),
             Catch::Contains("holds on these instances; false in general (Coq: prop1_forall_omega_false)"));
  CHECK_THAT(result_row(html, "Proposition 1"), !Catch::Contains("s-holds"));
  CHECK_THAT(result_row(html, "Theorem 2"), Catch::Contains("false in general (Coq: thm2_c_half_false)"));  // c = 1/2 only
  CHECK_THAT(result_row(html, "Theorem 3 (final form)"), Catch::Contains("s-holds"));  // Paper.v proves it for all n
  CHECK_THAT(result_row(html, "Lemma 1"), Catch::Contains("not decidable numerically"));
  // Theorem 1's rows: the printed bound's right-hand side and the corrected bound's, labelled apart.
  CHECK_THAT(result_row(html, "Theorem 1"), Catch::Contains("hand-pair, printed bound, c = 3/5: values at n = 1..100"));
  CHECK_THAT(result_row(html, "Theorem 1"),
             Catch::Contains("hand-pair, corrected bound (range 27/20, |S||A| = 4), c = 3/5: values at n = 1..100"));
  CHECK_THAT(result_row(html, "Theorem 4"), Catch::Contains("mne_le_mnbe"));
  // Links are relative: no absolute path of this machine in the page.
  CHECK_THAT(html, Catch::Contains("href=\"" + fs::path(kHandCerts).lexically_relative(tmp.path()).generic_string() + "/delta.json\""));
  CHECK(html.find("href=\"/") == std::string::npos);
  // Self-contained: SVG plots inline, no script, no external resource.
  CHECK(std::regex_search(html, std::regex("<svg [^>]*>[\\s\\S]*<path d=\"M[0-9]")));
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find("src=") == std::string::npos);
  // The same input gives the same bytes, whatever the order of options and directories.
  const test::Run again = report({"--mdp", kHand, kHandCerts, "--out", (tmp / "again.html").string()});
  REQUIRE(again.code == 0);
  CHECK(slurp(tmp / "again.html") == html);
}

TEST_CASE("report --format md: the same content as Markdown, short fractions inline, long ones as footnotes") {
  const test::TempDir tmp("report-md");
  const test::Run r = report({kHandCerts, "--mdp", kHand, "--format", "md"});  // standard output
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("| result | status | on which instances | why | certificates | Coq |"));
  CHECK(std::regex_search(r.out, std::regex("\\*\\*Theorem 3 \\(middle form\\)\\*\\*[^\\n]*\\| \\*\\*corrected\\*\\* \\|")));
  // Delta = 89/228 and Q* entries such as 2/3 are exact fractions short enough to show.
  CHECK_THAT(r.out, Catch::Contains("89/228 ∈ \\[0.39035, 0.390351\\]"));  // brackets escaped in Markdown
  CHECK_THAT(r.out, Catch::Contains("2/3 ∈ \\[0.666666, 0.666667\\]"));
  CHECK_THAT(r.out, !Catch::Contains("exact value 89/228"));
  // small10x5's Q* entries are fractions of about 50 digits: decimals, the exact value a footnote.
  const test::Run s = report({kSrc + "/certs/small10x5", "--mdp", kSrc + "/examples/small10x5.json", "--format", "md"});
  REQUIRE(s.code == 0);
  CHECK(std::regex_search(s.out, std::regex("\\[\\^[0-9]+\\]: exact value [0-9]{20,}/[0-9]{20,}\\n")));
  CHECK_THAT(r.out, Catch::Contains("\n<svg "));
  // --out FILE.md picks Markdown by itself.
  REQUIRE(report({kHandCerts, "--mdp", kHand, "--out", (tmp / "r.md").string()}).code == 0);
  CHECK(std::regex_search(slurp(tmp / "r.md"), std::regex("^<!-- generator: ttql-certify report sha256=[0-9a-f]{64} -->\n# ")));
}

TEST_CASE("report: a run with --normalize says that the certified rows are rescaled, and by how much") {
  const test::TempDir tmp("report-normalize");
  const fs::path pair = tmp / "near.json", dir = tmp / "certs";
  write_file(pair, R"({"source": {"gamma": "1/2", "reward": [[1], [0]], "transition": [[["0.5000001", "0.5"]], [[0, 1]]]},
                       "target": {"gamma": "1/2", "reward": [[1], [0]], "transition": [[[1, 0]], [[0, 1]]]}})");
  REQUIRE(test::run({pair.string(), "--out", dir.string(), "--no-rates", "--normalize", "-q"}).code == 0);
  const test::Run r = report({dir.string(), "--mdp", pair.string(), "--format", "md"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("rescaled by --normalize: rows rescaled 1, the largest \\|sum − 1\\| 1/10000000 (tolerance 1/1000000)"));
  const test::Run plain = report({kHandCerts, "--mdp", kHand, "--format", "md"});
  REQUIRE(plain.code == 0);
  CHECK_THAT(plain.out, !Catch::Contains("--normalize"));
}

TEST_CASE("report: a Q* table of more than 12 states is folded, a short one is not") {
  const test::TempDir tmp("report-fold");
  // 13 states in a ring, one action each: Q* = 1/(1 - gamma) r-weighted, small and exact.
  std::string rows, rewards;
  for (int s = 0; s < 13; ++s) {
    rows += std::string(s ? ", " : "") + "[{\"" + std::to_string((s + 1) % 13) + "\": 1}]";
    rewards += std::string(s ? ", " : "") + "[" + std::to_string(s % 2) + "]";
  }
  const std::string mdp = R"({"gamma": "1/2", "reward": [)" + rewards + R"(], "transition": [)" + rows + "]}";
  const fs::path pair = tmp / "ring.json", dir = tmp / "certs";
  write_file(pair, R"({"format": "ttql-mdp-pair/1", "source": )" + mdp + R"(, "target": )" + mdp + "}");
  REQUIRE(test::run({pair.string(), "--out", dir.string(), "--no-rates", "-q"}).code == 0);
  for (const char* format : {"html", "md"}) {
    INFO(format);
    const test::Run r = report({dir.string(), "--mdp", pair.string(), "--format", format});
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("<details><summary>Q* table, 13 states (click to show)</summary>"));
    const test::Run hand = report({kHandCerts, "--mdp", kHand, "--format", format});
    REQUIRE(hand.code == 0);
    CHECK_THAT(hand.out, !Catch::Contains("<details>"));
  }
}

TEST_CASE("report refuses a pair run without its pair file, and writes nothing") {
  const test::TempDir tmp("report-no-mdp");
  const fs::path out = tmp / "report.html";
  const test::Run r = report({kHandCerts, "--out", out.string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("pass --mdp PAIR.json"));
  CHECK_FALSE(fs::exists(out));
  // The wrong pair file does not match either, and the message says so (not "pass --mdp").
  const test::Run wrong = report({kHandCerts, "--mdp", kSrc + "/examples/omega-counterexample.json", "--out", out.string()});
  CHECK(wrong.code == 2);
  CHECK_THAT(wrong.err, Catch::Contains("no --mdp file given has that SHA-256 (1 given): pass the pair file the run certified"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("report refuses a name of the other format, and writes nothing") {
  const test::TempDir tmp("report-format");
  for (const auto& [name, extra, words] :
       {std::tuple<std::string, std::string, std::string>{"r.pdf", "--format=html", "names PDF, but --format is html"},
        {"r.PDF", "--format=md", "names PDF, but --format is md"},
        {"r.md", "--format=html", "names Markdown, but --format is html"},
        {"r.md", "--format=pdf", "names Markdown, but --format is pdf"},
        {"r.html", "--format=md", "names HTML, but --format is md"}}) {
    std::vector<std::string> args = {kHandCerts, "--mdp", kHand, "--out", (tmp / name).string()};
    if (!extra.empty()) args.push_back(extra);
    const test::Run r = report(args);
    INFO(name);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(words));
    CHECK_FALSE(fs::exists(tmp / name));
  }
}

namespace {

// A stand-in for Chromium: a script that records its arguments and, for --print-to-pdf=FILE,
// writes `pdf` there (nothing if `pdf` is empty) and exits with `code`.
fs::path fake_chromium(const fs::path& dir, const std::string& pdf, int code) {
  const fs::path script = dir / "fake-chromium";
  write_file(script, "#!/bin/sh\nprintf '%s\\n' \"$@\" > '" + (dir / "args").string() + "'\n"
                     "for a in \"$@\"; do case $a in file://*) cp \"${a#file://}\" '" + (dir / "page.html").string() + "';; esac; done\n"
                     "for a in \"$@\"; do case $a in --print-to-pdf=*) " +
                     (pdf.empty() ? std::string(":") : "printf '%s' '" + pdf + "' > \"${a#--print-to-pdf=}\"") +
                     ";; esac; done\nexit " + std::to_string(code) + "\n");
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

// Sets an environment variable for one scope, restoring it after.
struct ScopedEnv {
  std::string name;
  std::optional<std::string> old;
  ScopedEnv(std::string n, const std::string& value) : name(std::move(n)) {
    if (const char* v = std::getenv(name.c_str())) old = v;
    ::setenv(name.c_str(), value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old) ::setenv(name.c_str(), old->c_str(), 1);
    else ::unsetenv(name.c_str());
  }
};

}  // namespace

TEST_CASE("report --out X.pdf prints the HTML page with headless Chromium, atomically") {
  const test::TempDir tmp("report-pdf");
  const fs::path out = tmp / "report.pdf";
  const fs::path chromium = fake_chromium(tmp, "%PDF-1.4 fake\n%%EOF\n", 0);
  const test::Run r = report({kHandCerts, "--mdp", kHand, "--out", out.string(), "--chromium", chromium.string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string pdf = slurp(out);
  // Chromium's bytes, then the report's self-hash as a PDF comment after %%EOF.
  CHECK(pdf.starts_with("%PDF-1.4 fake\n%%EOF\n%ttql-certify report sha256="));
  CHECK(pdf.find(std::string(64, '0')) == std::string::npos);
  const std::string args = slurp(tmp / "args");
  CHECK_THAT(args, Catch::Contains("--headless\n") && Catch::Contains("--no-sandbox\n") && Catch::Contains("--print-to-pdf=/"));
  CHECK_THAT(args, Catch::Contains("/report.html\n"));
  // Not written through Chromium's own path: only the report is left beside it.
  CHECK(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()) == 4);  // fake-chromium, args, page.html, report.pdf
  // The page Chromium printed: the report's HTML, links based on the report's directory.
  const std::string page = slurp(tmp / "page.html");
  CHECK_THAT(page, Catch::Contains("<base href=\"file://" + tmp.path().string() + "/\">"));
  CHECK_THAT(page, Catch::Contains("<table id=\"results-table\">"));
  // An earlier report is replaced without --force, as an HTML page is.
  const test::Run again = report({kHandCerts, "--mdp", kHand, "--out", out.string(), "--chromium", chromium.string()});
  INFO(again.err);
  CHECK(again.code == 0);
}

TEST_CASE("print_pdf unfolds every folded table and puts the mark after %%EOF") {
  const test::TempDir tmp("report-pdf-page");
  const fs::path chromium = fake_chromium(tmp, "%PDF-1.4\n%%EOF", 0);
  const std::string pdf = ttql::print_pdf(chromium, "<html><head>\n</head><body><details><summary>Q*</summary>t</details>"
                                                    "<details><summary>Q*</summary>u</details></body></html>", tmp.path(), "mark=");
  CHECK(pdf == "%PDF-1.4\n%%EOF\n%mark=" + std::string(64, '0') + "\n");
  const std::string page = slurp(tmp / "page.html");
  CHECK(page.find("<details>") == std::string::npos);
  CHECK_THAT(page, Catch::Contains("<details open><summary>Q*</summary>t</details><details open>"));
  CHECK_THAT(page, Catch::Contains("<head>\n<base href=\"file://" + tmp.path().string() + "/\">\n</head>"));
}

TEST_CASE("report --out X.pdf without Chromium, or with one that fails, is refused and writes nothing") {
  const test::TempDir tmp("report-no-chromium");
  const fs::path out = tmp / "report.pdf";
  SECTION("none on PATH") {
    const ScopedEnv path("PATH", (tmp / "empty").string());
    const test::Run r = report({kHandCerts, "--mdp", kHand, "--out", out.string()});
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("neither chromium nor chromium-browser is on PATH") && Catch::Contains("scripts/setup.sh"));
  }
  SECTION("--chromium names no program") {
    const test::Run r = report({kHandCerts, "--mdp", kHand, "--out", out.string(), "--chromium", (tmp / "nothing").string()});
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("--chromium " + (tmp / "nothing").string() + ": not an executable file"));
  }
  SECTION("Chromium exits 1") {
    const fs::path chromium = fake_chromium(tmp, "%PDF-1.4\n", 1);
    const test::Run r = report({kHandCerts, "--mdp", kHand, "--out", out.string(), "--chromium", chromium.string()});
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("exited 1; nothing was written"));  // a PDF, but the exit says it failed
  }
  SECTION("Chromium writes no PDF") {
    const fs::path chromium = fake_chromium(tmp, "", 0);
    const test::Run r = report({kHandCerts, "--mdp", kHand, "--out", out.string(), "--chromium", chromium.string()});
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("exited 0 and wrote no PDF; nothing was written"));
  }
  SECTION("Chromium writes what is no PDF") {
    const fs::path chromium = fake_chromium(tmp, "<html>", 0);
    const test::Run r = report({kHandCerts, "--mdp", kHand, "--out", out.string(), "--chromium", chromium.string()});
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("exited 0 but wrote no PDF (its file does not start with %PDF)"));
  }
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("report refuses a tampered certificate and leaves an existing report as it was") {
  const test::TempDir tmp("report-tampered");
  const fs::path dir = tmp / "hand-pair";
  copy_dir(kHandCerts, dir);
  // Claim Theorem 3's middle form holds at n = 1: the checker must reject it.
  std::string cert = slurp(dir / "thm3-middle-c3_5.json");
  const auto at = cert.find("\"verdict\": \"violated\"");
  REQUIRE(at != std::string::npos);
  cert.replace(at, std::string("\"verdict\": \"violated\"").size(), "\"verdict\": \"holds\"");
  write_file(dir / "thm3-middle-c3_5.json", cert);
  const fs::path out = tmp / "report.html";
  const std::string previous = "the previous report\n";
  write_file(out, previous);
  const test::Run r = report({dir.string(), "--mdp", kHand, "--out", out.string(), "--force"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("did not verify it"));
  CHECK_THAT(r.err, Catch::Contains("thm3-middle-c3_5.json: REJECTED"));
  CHECK(slurp(out) == previous);
}

TEST_CASE("report refuses a checker that is not ttql-check") {
  const test::TempDir tmp("report-checker");
  const fs::path out = tmp / "report.html";
  // /bin/true exits 0 and prints nothing: no report says it verified anything.
  test::Run r = test::run({"report", kHandCerts, "--mdp", kHand, "--out", out.string(), "--checker", "/bin/true"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("without a ttql-check-report/1"));
  // A script that prints a report claiming success for files it never looked at.
  const fs::path liar = tmp / "liar.sh";
  write_file(liar, "#!/bin/sh\necho '{\"format\": \"ttql-check-report/1\", \"files\": [], \"verified\": true}'\n");
  fs::permissions(liar, fs::perms::owner_all);
  r = test::run({"report", kHandCerts, "--mdp", kHand, "--out", out.string(), "--checker", liar.string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("did not report"));
  // Without --checker: the test binary has no ttql-check beside it.
  r = test::run({"report", kHandCerts, "--mdp", kHand, "--out", out.string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("ttql-check not found"));
  r = test::run({"report", kHandCerts, "--mdp", kHand, "--out", out.string(), "--checker", (tmp / "missing").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("not an executable file"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("report refuses what is not a ttql-certify run") {
  const test::TempDir tmp("report-bad-dirs");
  fs::create_directory(tmp / "empty");
  write_file(tmp / "file.json", "{}");
  fs::create_directory(tmp / "bad-summary");
  write_file(tmp / "bad-summary" / "summary.json", "{\"format\": \"ttql-cert/1\", \"format\": \"x\"}");
  for (const std::string& d : {(tmp / "empty").string(), (tmp / "file.json").string(), (tmp / "missing").string(),
                              (tmp / "bad-summary").string()}) {
    const test::Run r = report({d, "--out", (tmp / "r.html").string()});
    INFO(d << ": " << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(d));
  }
  CHECK_THAT(report({(tmp / "bad-summary").string()}).err, Catch::Contains("duplicate"));
  CHECK_FALSE(fs::exists(tmp / "r.html"));
  CHECK(report({}).code == 2);  // no DIR
}

TEST_CASE("report refuses an --out inside a directory it reads, or naming a directory") {
  const test::TempDir tmp("report-out");
  const fs::path dir = tmp / "hand-pair";
  copy_dir(kHandCerts, dir);
  test::Run r = report({dir.string(), "--mdp", kHand, "--out", (dir / "summary.json").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("is an input of this command"));
  CHECK(slurp(dir / "summary.json") == slurp(fs::path(kHandCerts) / "summary.json"));
  r = report({dir.string(), "--mdp", kHand, "--out", (dir / "report.html").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("inside"));
  CHECK_FALSE(fs::exists(dir / "report.html"));
  r = report({dir.string(), "--mdp", kHand, "--out", tmp.string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("a directory"));
}

TEST_CASE("report: rates, audit and experiment runs, and an experiment edited after the run") {
  const test::TempDir tmp("report-runs");
  const std::string rates = (tmp / "rates").string(), audit = (tmp / "audit").string(), exp = (tmp / "exp").string();
  REQUIRE(test::run({"rates", "--gamma-beta", "1/2", "--n", "1..20", "--lemma2", "2:2,2:5", "--out", rates, "-q"}).code == 0);
  REQUIRE(test::run({"audit", kHand, "--runs", "20", "--n", "1,2,5", "--rule", "ttql", "--out", audit, "-q"}).code == 0);
  // A small experiment (6 x 3 MDPs): the page is the same kind, in a fraction of the time.
  write_file(tmp / "experiment.json",
             R"({"format": "ttql-experiment/1", "steps": 30, "seed": 1, "step_size": "analysis", "q0": "0",
                 "target": {"seed": 1, "states": 6, "actions": 3, "gamma": "0.9"},
                 "panels": [{"id": "a", "title": "gamma differs", "differ": "gamma", "distances": ["0.01", "0.1"]}]})");
  REQUIRE(test::run({"experiment", "--config", (tmp / "experiment.json").string(), "--no-plots", "--out", exp, "-q"}).code == 0);
  const fs::path out = tmp / "report.html";
  const test::Run r = report({rates, audit, exp, "--mdp", kHand, "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string html = slurp(out);
  CHECK_THAT(result_row(html, "Theorem 2"), Catch::Contains("s-fails"));  // c = 1/2 at n = 1, 2, 3 ((n - 2)^1 = -1 at n = 1)
  CHECK_THAT(result_row(html, "Theorem 2"), Catch::Contains("violated at n = 1..3 (3 points)"));
  CHECK_THAT(result_row(html, "Lemma 2"), Catch::Contains("s-holds"));
  CHECK_THAT(result_row(html, "Theorem 1"), Catch::Contains("not decidable numerically"));
  CHECK_THAT(html, Catch::Contains("Figure 1 ("));
  CHECK_THAT(html, Catch::Contains("violation rate against n"));
  CHECK_THAT(html, Catch::Contains("no certificates (a simulation)"));
  // Every plot's texts (titles, ticks, the audit's long legend entries) lie inside its viewBox.
  std::size_t svgs = 0;
  for (std::size_t at = 0; (at = html.find("<svg ", at)) != std::string::npos; ++svgs) {
    const std::size_t end = html.find("</svg>", at);
    const std::string svg = html.substr(at, end - at + 6);
    for (const auto& o : test::texts_outside_viewbox(svg)) FAIL_CHECK(o);
    at = end;
  }
  CHECK(svgs >= 4);  // rates, Figure 1, the audit
  // The audit's rows: m, the runs counted at each n, is the audit's own hypothesis_holds, and the
  // footnote names m, not R, as the binomial's number of trials.
  const auto cert = nlohmann::ordered_json::parse(slurp(fs::path(audit) / "thm1-audit.json"));
  bool fewer = false;
  for (const auto& row : cert["rows"]) {
    const std::uint64_t m = row["hypothesis_holds"];
    fewer |= m < 20;
    CHECK_THAT(html, Catch::Contains("<tr><td>" + std::to_string(row["n"].get<std::uint64_t>()) + "</td><td>" + std::to_string(m) + "</td>"));
  }
  CHECK(fewer);  // the hand pair's TTQL runs leave [0, 1] after n = 1: m < R = 20 somewhere
  CHECK_THAT(html, Catch::Contains("<th>m (runs counted, of R = 20)</th>"));
  CHECK_THAT(html, Catch::Contains("p-value = P(X ≥ k) for X ~ Binomial(m, δ), δ = 1/20: m trials, not R"));
  // The audit's two bounds are told apart in the plot: their own colours, points and intervals.
  CHECK_THAT(html, Catch::Contains(">printed bound (the</text>"));
  CHECK_THAT(html, Catch::Contains("stroke=\"#d55e00\" fill=\"none\"/>"));  // the corrected bound's intervals
  // An experiment's CSV edited after the run is refused.
  const fs::path csv = fs::path(exp) / "curve-Q-learning.csv";
  write_file(csv, slurp(csv) + "31,0,0,1,1,0,0\n");
  const test::Run edited = report({rates, audit, exp, "--mdp", kHand, "--out", (tmp / "edited.html").string()});
  CHECK(edited.code == 2);
  CHECK_THAT(edited.err, Catch::Contains("changed since ttql-certify wrote it"));
  CHECK_FALSE(fs::exists(tmp / "edited.html"));
  // An audit is verified only by re-simulating it, which needs its pair file.
  const test::Run no_pair = report({audit, "--out", (tmp / "no-pair.html").string()});
  CHECK(no_pair.code == 2);
  CHECK_THAT(no_pair.err, Catch::Contains("hand-pair") && Catch::Contains("pass --mdp"));
  CHECK_FALSE(fs::exists(tmp / "no-pair.html"));
}

TEST_CASE("report: an audit of a pair with rewards outside [0, 1] carries the warning and is not counted") {
  const test::TempDir tmp("report-assumption");
  // The coin-flip MDP on which the audit finds the printed Theorem 1 violated at n = 2
  // (docs/experiments.md), and the same pair with one source reward at -1/1000.
  const std::string coin = kSrc + "/certs/thm1-audit/coin-flip-50x50-g0.9.json";
  nlohmann::ordered_json pair = nlohmann::ordered_json::parse(slurp(coin));
  pair["name"] = "coin-flip-neg";
  pair["source"]["reward"][2][0] = -0.001;
  const fs::path neg = tmp / "coin-flip-neg.json";
  write_file(neg, pair.dump());
  const auto audit = [&](const std::string& input, const std::string& rule, const std::string& dir) {
    REQUIRE(test::run({"audit", input, "--runs", "5", "--n", "1,2", "--rule", rule, "--out", (tmp / dir).string(), "-q"}).code == 0);
    return (tmp / dir).string();
  };
  const std::string warning = "Assumption fails: pair coin-flip-neg has rewards outside [0, 1] (in its source)";
  SECTION("the TTQL rule reads the source: warned, and its violations do not make Theorem 1 fail") {
    const std::string dir = audit(neg.string(), "ttql", "ttql");
    const test::Run r = report({dir, "--mdp", neg.string(), "--out", (tmp / "r.html").string()});
    INFO(r.err);
    REQUIRE(r.code == 0);
    const std::string html = slurp(tmp / "r.html"), row = result_row(html, "Theorem 1");
    CHECK_THAT(row, Catch::Contains("<div class=\"warning\">" + warning));
    CHECK_THAT(row, Catch::Contains("printed bound (rewards outside [0, 1]: not counted): violated at n = 2; not-refuted at n = 1"));
    CHECK_THAT(row, Catch::Contains("not decidable numerically"));
    CHECK_THAT(row, !Catch::Contains("s-fails"));
    // Beside the audit's plot too.
    const auto plots = html.find("Theorem 1 audit: violation rate against n");
    REQUIRE(plots != std::string::npos);
    CHECK(html.find("<p class=\"warning\">" + warning, plots) != std::string::npos);
    // Markdown says it in the same row.
    const test::Run md = report({dir, "--mdp", neg.string(), "--out", (tmp / "r.md").string()});
    REQUIRE(md.code == 0);
    CHECK_THAT(slurp(tmp / "r.md"), Catch::Contains("**Assumption fails: pair coin-flip-neg has rewards outside \\[0, 1\\] (in its source)"));
  }
  SECTION("Q-learning never reads the source: no warning, and the row counts") {
    const std::string dir = audit(neg.string(), "q-learning", "ql");
    const test::Run r = report({dir, "--mdp", neg.string(), "--out", (tmp / "r.html").string()});
    REQUIRE(r.code == 0);
    CHECK(slurp(tmp / "r.html").find("Assumption fails") == std::string::npos);
  }
  SECTION("the unchanged pair: Theorem 1 fails, with no warning") {
    const std::string dir = audit(coin, "ttql", "coin");
    const test::Run r = report({dir, "--mdp", coin, "--out", (tmp / "r.html").string()});
    REQUIRE(r.code == 0);
    const std::string html = slurp(tmp / "r.html");
    CHECK_THAT(result_row(html, "Theorem 1"), Catch::Contains("s-fails"));
    CHECK(html.find("Assumption fails") == std::string::npos);
  }
}

TEST_CASE("report: a pair run with rewards outside [0, 1] says so beside Theorem 1 and its own section") {
  const test::TempDir tmp("report-assumption-pair");
  std::string text = slurp(kHand);
  const std::string target_reward = "\"reward\": [[0.9, 0], [0, 0.5]]";
  REQUIRE(text.find(target_reward) != std::string::npos);
  text.replace(text.find(target_reward), target_reward.size(), "\"reward\": [[2, 0], [0, 0.5]]");
  text.replace(text.find("\"hand-pair\""), 11, "\"hand-pair-r2\"");
  write_file(tmp / "r2.json", text);
  const std::string dir = (tmp / "certs").string();
  REQUIRE(test::run({(tmp / "r2.json").string(), "--out", dir, "--rates-n", "1..3", "-q"}).code == 0);
  const test::Run r = report({dir, "--mdp", (tmp / "r2.json").string(), "--out", (tmp / "r.html").string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string html = slurp(tmp / "r.html");
  const std::string warning = "Assumption fails: pair hand-pair-r2 has rewards outside [0, 1] (in its target)";
  CHECK_THAT(result_row(html, "Theorem 1"), Catch::Contains("<div class=\"warning\">" + warning));
  CHECK_THAT(html, Catch::Contains("<p class=\"warning\">" + warning) && Catch::Contains("Q*, Δ and Proposition 1 do not rest on it."));
  CHECK(result_row(html, "Proposition 1").find("Assumption fails") == std::string::npos);
}
