// The parts of the reviewer's report (ttql-certify report) against hand-computed
// expectations: plot scales and ticks, the SVG path of known points, Markdown tables and
// escaping, outward-rounded numbers, and the mapping from verdicts to a result's status.
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <set>

#include "svg_extent.hpp"
#include "temp_dir.hpp"

#include "ttql/core/errors.hpp"
#include "ttql/report/paper_index.hpp"
#include "ttql/report/report_model.hpp"
#include "ttql/report/report_text.hpp"
#include "ttql/report/subprocess.hpp"
#include "ttql/report/svg_plot.hpp"

using namespace ttql;

TEST_CASE("a linear scale maps the domain onto the pixel range, also reversed") {
  const Scale x{0, 10, 0, 100};
  CHECK(x(2.5) == Approx(25));
  const Scale y{0, 1, 300, 100};  // a y axis: larger values are higher up
  CHECK(y(0) == Approx(300));
  CHECK(y(0.25) == Approx(250));
  CHECK(y(1) == Approx(100));
}

TEST_CASE("a log scale maps each decade onto an equal share of the range") {
  const Scale x{1, 1000, 0, 300, true};
  CHECK(x(1) == Approx(0));
  CHECK(x(10) == Approx(100));
  CHECK(x(100) == Approx(200));
  CHECK(x(std::sqrt(10.0)) == Approx(50));
}

TEST_CASE("axis domains: enclosing powers of ten on a log axis, nice steps on a linear one") {
  CHECK(axis_domain({3, 250}, true) == std::pair{1.0, 1000.0});
  CHECK(axis_domain({10, 10}, true) == std::pair{10.0, 100.0});
  CHECK(axis_domain({0, -1, 20, 30}, true) == std::pair{10.0, 100.0});  // what a log axis cannot show is left out
  const auto lin = axis_domain({0.13, 0.87}, false);                  // step 0.1
  CHECK(lin.first == Approx(0.1));
  CHECK(lin.second == Approx(0.9));
  CHECK(axis_domain({}, true) == std::pair{1.0, 10.0});
}

TEST_CASE("ticks: every decade, every other one beyond 8, and 1-2-5 steps") {
  CHECK(axis_ticks(1, 1e6, true) == std::vector<double>{1, 10, 100, 1e3, 1e4, 1e5, 1e6});
  const auto wide = axis_ticks(1e-3, 1e7, true);  // 11 decades
  REQUIRE(wide.size() == 6);
  CHECK(wide[0] == Approx(1e-3));
  CHECK(wide[5] == Approx(1e7));
  const auto lin = axis_ticks(0, 1, false);
  REQUIRE(lin.size() == 6);
  for (std::size_t i = 0; i < lin.size(); ++i) CHECK(lin[i] == Approx(0.2 * static_cast<double>(i)));
  CHECK(tick_label(1e4, true, 0) == "10^4");
  CHECK(tick_label(1000, true, 0) == "1000");
  CHECK(tick_label(0.01, true, 0) == "0.01");
  CHECK(tick_label(0.4, false, 0.2) == "0.4");
  CHECK(tick_label(5, false, 1) == "5");
}

TEST_CASE("the SVG path of three known points, hand-computed") {
  // 720 x 360: plot area x 64..490 (426 px), y 30..314 (284 px) for the domain [0, 10]^2.
  Plot p;
  p.title = "a <b> & c";
  p.x_domain = p.y_domain = std::pair{0.0, 10.0};
  PlotSeries s;
  s.name = "s";
  s.color = "#123456";
  s.points = {{0, 0}, {5, 5}, {10, 10}};
  p.series.push_back(s);
  const std::string svg = render_svg(p);
  CHECK_THAT(svg, Catch::Contains("d=\"M64.0 314.0L277.0 172.0L490.0 30.0\""));
  CHECK_THAT(svg, Catch::Contains("a &lt;b&gt; &amp; c"));
  CHECK_THAT(svg, !Catch::Contains("a <b>"));
  CHECK(svg.find("\n\n") == std::string::npos);  // one Markdown HTML block
  CHECK(svg.rfind("<svg ", 0) == 0);
}

TEST_CASE("on a log axis values 0 or below are drawn where they are, on a symmetric-log axis") {
  // ys -10, 0, 100: t = 10, the domain [-10, 100], f = -1, 0, 2 over the 284 px from 314 up to 30:
  // 314, 314 - 284/3 = 219.3 and 30; x on log [1, 100] over 64..490: 64, 277, 490.
  Plot p;
  p.x_log = p.y_log = true;
  p.x_domain = std::pair{1.0, 100.0};
  PlotSeries s;
  s.name = "ratio";
  s.color = "#000";
  s.points = {{1, -10}, {10, 0}, {100, 100}};
  p.series.push_back(s);
  const std::string svg = render_svg(p);
  CHECK_THAT(svg, Catch::Contains("d=\"M64.0 314.0L277.0 219.3L490.0 30.0\""));
  for (const char* tick : {">−10</text>", ">0</text>", ">10</text>", ">100</text>"}) CHECK_THAT(svg, Catch::Contains(tick));
  CHECK_THAT(svg, Catch::Contains(">y axis: logarithmic, linear</text>") && Catch::Contains(">within ±10 (values ≤ 0</text>"));
  CHECK_THAT(svg, !Catch::Contains("l-4 7h8z"));  // no triangle on the bottom edge any more
  const SymlogAxis a = symlog_axis({-0.03, 0.5, 2000});
  CHECK(a.linthresh == Approx(0.01));
  CHECK(a.lo == Approx(-0.1));
  CHECK(a.hi == Approx(10000));
  const auto ticks = symlog_ticks(a);  // -0.1, -0.01, 0, then 7 decades: every other
  REQUIRE(ticks.size() == 7);
  for (std::size_t i = 0; i < ticks.size(); ++i) CHECK(ticks[i] == Approx(std::vector<double>{-0.1, -0.01, 0, 0.01, 1, 100, 1e4}[i]));
  const SymlogAxis zeros = symlog_axis({0, 0});  // only zeros: [0, 1]
  CHECK((zeros.lo == 0 && zeros.hi == 1 && zeros.linthresh == 1));
  // Positive values only: the plain log axis, as before.
  p.series[0].points = {{1, 0.5}, {10, 1}, {100, 5}};
  CHECK_THAT(render_svg(p), !Catch::Contains("linear within"));
}

TEST_CASE("no SVG text reaches outside the viewBox: long titles and legend entries are wrapped") {
  Plot p;
  p.title = "a title far longer than the plot is wide, as a pair name of a hundred characters makes it: "
            "hand-pair-with-a-very-long-name-indeed-0123456789";
  p.x_label = "n";
  p.y_label = "violation rate";
  p.x_log = true;
  p.width = 580;
  p.height = 280;
  for (const char* name : {"printed bound (the paper's): violations / runs counted at n",
                           "corrected bound: violations / runs counted at n (drawn slightly right of n)", "MMMMMMMM WWWWWWWW mmmmmmmm"}) {
    PlotSeries s;
    s.name = name;
    s.color = "#000";
    s.points = {{1, 0.1}, {10, 0.5}};
    p.series.push_back(s);
  }
  p.reference_y = 0.05;
  p.reference_label = "δ = 1/20";
  const std::string svg = render_svg(p);
  const auto outside = test::texts_outside_viewbox(svg);
  INFO(svg);
  for (const auto& o : outside) INFO(o);
  CHECK(outside.empty());
  CHECK(std::count(svg.begin(), svg.end(), '\n') > 20);
  // The check itself can fail: a legend text as the old layout drew it, 41 characters from x = 384 in 580 px.
  const std::string old = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 580 280\"><text x=\"384.0\" y=\"40.0\">"
                          "printed bound: violations / runs counted</text></svg>";
  CHECK(test::texts_outside_viewbox(old).size() == 1);
  const std::string rotated = "<svg viewBox=\"0 0 580 100\"><text transform=\"translate(14 50) rotate(-90)\" "
                              "text-anchor=\"middle\">a y label longer than the plot is high</text></svg>";
  CHECK(test::texts_outside_viewbox(rotated).size() == 1);
}

TEST_CASE("Markdown tables: header, rule, padded rows, cells escaped by markdown_escape") {
  CHECK(markdown_table({"x", "y"}, {{"1"}, {"2", "3"}}) == "| x | y |\n|---|---|\n| 1 |  |\n| 2 | 3 |\n");
  CHECK_THROWS_AS(markdown_table({"x"}, {{"1", "2"}}), PreconditionError);
  CHECK(markdown_escape("a|b*c_d\n<e>") == "a\\|b\\*c\\_d \\<e\\>");
}

TEST_CASE("HTML escaping covers text and attribute values") {
  CHECK(html_escape("<a href=\"x\">&'") == "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
}

TEST_CASE("numbers are shown rounded outward, exact where the decimal is exact") {
  const auto q = [](const char* lo, const char* hi) { return interval_from_text(lo, hi); };
  CHECK(display_outward(q("89/228", "89/228"), 5) == "[0.39035, 0.39036]");  // 0.390350877...
  CHECK(display_outward(q("1/4", "1/4")) == "0.25");
  CHECK(display_outward(q("2", "2")) == "2");
  CHECK(display_outward(q("1/3", "1/2"), 3) == "[0.333, 0.5]");
  CHECK(display_outward(q("-2/3", "-2/3"), 3) == "[-0.667, -0.666]");
  CHECK(display_is_exact(q("1/4", "1/4")));
  CHECK_FALSE(display_is_exact(q("2/3", "2/3")));
  CHECK_FALSE(display_is_exact(q("1/4", "1/2")));
  CHECK(exact_text(q("2/3", "2/3")) == "2/3");
  CHECK(exact_text(q("1/3", "1/2")) == "[1/3, 1/2]");
  CHECK_THROWS_AS(q("1/2", "1/3"), std::invalid_argument);
  CHECK_THROWS_AS(q("0x1", "1"), std::invalid_argument);
  // An exact fraction is shown as itself with its decimals beside; a long one, or an
  // enclosure, as decimals with the exact text kept for hover or footnote.
  const ShownNumber n = shown_number("2/3", "2/3");
  CHECK(n.shown == "2/3 ∈ [0.666666, 0.666667]");
  CHECK(n.exact == "2/3");
  CHECK(n.is_exact);
  const std::string long_fraction = "1/3" + std::string(22, '0');  // 25 characters
  const ShownNumber l = shown_number(long_fraction, long_fraction);
  CHECK(l.shown == "[0.0000000000000000000000333333, 0.0000000000000000000000333334]");
  CHECK_FALSE(l.is_exact);
  const ShownNumber e = shown_number("1/3", "1/2");
  CHECK(e.shown == "[0.333333, 0.5]");
  CHECK_FALSE(e.is_exact);
  CHECK(shown_number("1/4", "1/4").shown == "0.25");
}

TEST_CASE("the verdict mapping: holds, fails, corrected, not decidable, undecided, nothing") {
  using S = ResultStatus;
  auto status = [](VerdictTally stated, std::optional<VerdictTally> corrected = std::nullopt, bool decidable = true) {
    return classify_result(StatusEvidence{stated, corrected, decidable});
  };
  CHECK(status({3, 0, 0}) == S::holds);
  CHECK(status({3, 1, 0}) == S::fails);
  CHECK(status({3, 1, 0}, VerdictTally{5, 0, 0}) == S::corrected);
  CHECK(status({3, 1, 0}, VerdictTally{5, 1, 0}) == S::fails);     // the correction fails too
  CHECK(status({3, 1, 0}, VerdictTally{4, 0, 1}) == S::fails);     // ... or is not decided
  CHECK(status({3, 1, 0}, VerdictTally{0, 0, 0}) == S::fails);     // ... or has no instance here
  CHECK(status({3, 0, 1}) == S::undecided);
  CHECK(status({3, 0, 1}, VerdictTally{2, 0, 0}) == S::undecided);  // a correction does not decide the statement
  CHECK(status({0, 0, 0}) == S::no_instances);
  CHECK(status({0, 0, 0}, std::nullopt, false) == S::not_decidable);
  CHECK(status({0, 0, 3}, std::nullopt, false) == S::not_decidable);  // no evidence against it is not a proof
  CHECK(status({0, 2, 0}, std::nullopt, false) == S::fails);          // an audit's evidence against it
  CHECK(std::string(status_name(S::not_decidable)) == "not decidable numerically");
}

TEST_CASE("the Coq table names exactly the theorems of proofs/Paper.v, each once") {
  const std::set<std::string> expected = {"qstar_exists", "prop1_reward_step", "prop1_transition_step", "prop1_discount_step",
                                          "prop1_ordered", "prop1_forall_omega_false", "prop1_entrywise_false", "thm2_c_half_false",
                                          "thm3_middle", "thm3_middle_false_n1", "thm3_final", "sumint", "mne_le_mnbe",
                                          "thm1_unrolled", "thm2_printed"};
  std::set<std::string> names;
  for (const auto& t : coq_theorems()) {
    CHECK(names.insert(t.name).second);
    CHECK((std::string(t.role) == "proves" || std::string(t.role) == "refutes" || std::string(t.role) == "corrects"));
  }
  CHECK(names == expected);
}

TEST_CASE("the results table follows the paper's order and numbering") {
  std::vector<std::string> headings;
  for (PaperResult r : paper_results_in_order()) headings.push_back(paper_result_heading(r));
  REQUIRE(headings.size() == 12);
  CHECK(headings[1] == "Proposition 1");
  CHECK(headings[3] == "Theorem 1");
  CHECK(headings[4] == "Lemma 1");
  CHECK(headings[5] == "Theorem 2");
  CHECK(headings[7] == "Corollary 1");
  CHECK(headings[8] == "Lemma 2");
  CHECK(headings[9] == "Theorem 3 (middle form)");
  CHECK(headings[11] == "Theorem 4");
}

TEST_CASE("links are relative to the report's directory and percent-encoded") {
  CHECK(relative_href("/a/b/c d.json", "/a/x") == "../b/c%20d.json");
  CHECK(relative_href("/a/b/f#1.json", "/a/b") == "f%231.json");
}

TEST_CASE("a program the report runs is stopped when it outlives its timeout, and its exit status is returned otherwise") {
  const test::TempDir tmp("report-subprocess");
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(run_program({"/bin/sleep", "30"}, tmp / "out", tmp / "err", 1),
                    Catch::Contains("/bin/sleep did not finish within 1 s and was stopped"));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
  CHECK(run_program({"/bin/sh", "-c", "echo hi; exit 3"}, tmp / "out", tmp / "err", 5) == 3);
  CHECK(slurp_file(tmp / "out") == "hi\n");
  CHECK_THROWS_WITH(run_program({"/nonexistent/program"}, tmp / "out", tmp / "err"), Catch::Contains("cannot run /nonexistent/program"));
}
