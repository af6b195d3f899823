#include "ttql/report/report_render.hpp"

#include "ttql/output/output_file.hpp"

#include "ttql/report/report_text.hpp"

namespace ttql {
namespace {

// A Q* table longer than this is folded (<details>), so that what follows stays in view.
constexpr std::size_t kUnfoldedRows = 12;
std::string fold_open(std::size_t rows) {
  return rows > kUnfoldedRows ? "<details><summary>Q* table, " + std::to_string(rows) + " states (click to show)</summary>\n\n" : "";
}
std::string fold_close(std::size_t rows) { return rows > kUnfoldedRows ? "</details>\n\n" : ""; }

constexpr const char* kCss = R"(body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1200px;padding:0 1em;color:#222;line-height:1.4}
h1{font-size:1.6em}h2{margin-top:1.6em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:.6em 0}#results-table{table-layout:fixed;width:100%}
#results-table th:nth-child(1){width:17%}#results-table th:nth-child(2){width:10%}#results-table th:nth-child(3){width:28%}
#results-table th:nth-child(4){width:23%}#results-table th:nth-child(5){width:11%}#results-table th:nth-child(6){width:11%}
#results-table td{overflow-wrap:anywhere}th,td{border:1px solid #bbb;padding:.3em .5em;vertical-align:top;text-align:left}
th{background:#f0f0f0}td.num{text-align:right;font-family:ui-monospace,monospace}
.verified{background:#e5f5e5;border:2px solid #2a7d2a;padding:.6em 1em;border-radius:4px}
.status{font-weight:bold}.s-holds{color:#1f6f1f}.s-fails{color:#b00000}.s-corrected{color:#9a5b00}
.s-not-decidable-numerically,.s-no-instance-here{color:#555}.s-undecided{color:#7a007a}
.policy{font-weight:bold;background:#fff6d5}.small{font-size:.9em;color:#444}.plots{display:flex;flex-wrap:wrap;gap:12px}
abbr{text-decoration:underline dotted}code{font-size:.92em}
.warning{background:#fdecea;border-left:4px solid #b00000;padding:.3em .6em;margin:.3em 0})";

std::string css_class(const std::string& status) {
  std::string out = "s-";
  for (char c : status) out += c == ' ' ? '-' : c;
  return out;
}

std::string html_link(const Link& l) {
  const std::string title = l.title.empty() ? "" : " title=\"" + html_escape(l.title) + "\"";
  if (l.href.empty()) return "<code" + title + ">" + html_escape(l.text) + "</code>";
  return "<a href=\"" + html_escape(l.href) + "\"" + title + ">" + html_escape(l.text) + "</a>";
}

std::string html_number(const ShownNumber& n) {
  if (n.is_exact) return html_escape(n.shown);
  return "<abbr title=\"exact: " + html_escape(n.exact) + "\">" + html_escape(n.shown) + "</abbr>";
}

std::string md_link(const Link& l) {
  const std::string title = l.title.empty() ? "" : ": " + markdown_escape(l.title);
  if (l.href.empty()) return markdown_escape(l.text) + title;
  return "[" + markdown_escape(l.text) + "](" + l.href + ")" + title;
}

// Markdown numbers: the exact value goes to a footnote.
struct Footnotes {
  std::vector<std::string> notes;
  std::string cite(const ShownNumber& n) {
    if (n.is_exact) return markdown_escape(n.shown);
    notes.push_back(n.exact);
    return markdown_escape(n.shown) + "[^" + std::to_string(notes.size()) + "]";
  }
  std::string text() const {
    std::string out;
    for (std::size_t i = 0; i < notes.size(); ++i) out += "[^" + std::to_string(i + 1) + "]: exact value " + notes[i] + "\n";
    return out;
  }
};

// The links formatted and joined by `sep`, or a dash when there are none.
std::string joined(const std::vector<Link>& links, const std::string& sep, std::string (*format)(const Link&)) {
  std::string out;
  for (const auto& l : links) out += (out.empty() ? "" : sep) + format(l);
  return out.empty() ? "—" : out;
}

std::string joined_texts(const std::vector<std::string>& texts) {
  std::string out;
  for (const auto& t : texts) out += (out.empty() ? "" : "; ") + t;
  return out;
}

std::string policy_text(const std::vector<long>& policy) {
  std::string s;
  for (std::size_t i = 0; i < policy.size(); ++i) s += (i ? ", " : "") + std::string("π*(") + std::to_string(i) + ") = " + std::to_string(policy[i]);
  return s;
}

}  // namespace

std::string render_report_html(const ReportModel& m) {
  std::string o = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"generator\" content=\"" +
                  std::string(kReportMark) + kSelfHashPlaceholder + "\">\n<title>" + html_escape(m.title) +
                  "</title>\n<style>\n" + kCss + "\n</style>\n</head>\n<body>\n<h1>" + html_escape(m.title) + "</h1>\n";
  // Verification first: what the reader may trust.
  bool all_certified = true;
  for (const auto& v : m.verification) all_certified &= v.verified;
  o += "<section id=\"verification\">\n<div class=\"verified\"><strong>Verified.</strong> Every certificate this page shows was "
       "re-checked by the independent checker ttql-check before the page was written; a directory it did not verify is refused, "
       "not shown." +
       std::string(all_certified ? "" : " Experiment runs are simulations with no certificates: they are marked below.") +
       "</div>\n<table id=\"verification-table\">\n<tr><th>directory</th><th>kind</th><th>what</th><th>verdict</th></tr>\n";
  for (const auto& v : m.verification)
    o += "<tr><td><code>" + html_escape(v.directory) + "</code></td><td>" + html_escape(v.kind) + "</td><td>" + html_escape(v.subject) +
         "</td><td>" + html_escape(v.verdict) + (v.command.empty() ? "" : "<br><code class=\"small\">" + html_escape(v.command) + "</code>") +
         "</td></tr>\n";
  o += "</table>\n";
  // Beside the verdicts: what each pair run evaluated and what not, so that no status below
  // stands for what was not evaluated.
  std::string coverage;
  for (const auto& v : m.verification)
    if (!v.evaluated.empty())
      coverage += "<li><code>" + html_escape(v.directory) + "</code> covers " + html_escape(joined_texts(v.evaluated)) +
                  ". <strong>Not evaluated:</strong> " + html_escape(joined_texts(v.not_evaluated)) + ".</li>\n";
  if (!coverage.empty())
    o += "<p>What each pair run evaluated (its summary.json's coverage, re-derived by ttql-check); the statuses below "
         "rest on these only:</p>\n<ul id=\"coverage\">\n" + coverage + "</ul>\n";
  o += "</section>\n";

  o += "<section id=\"results\">\n<h2>The paper's results</h2>\n<p class=\"small\">In the paper's numbering and order. "
       "<em>holds</em>: every certified instance holds (on these instances: a proof for all instances is the Coq column's); "
       "<em>holds on these instances; false in general</em>: so, while a Coq theorem refutes the statement as printed; "
       "<em>fails</em>: some certified instance is violated; <em>corrected</em>: violated as stated, while the corrected statement "
       "holds at every instance of it; <em>not decidable numerically</em>: an asymptotic or probabilistic statement. Coq theorems: " +
       (m.coq_file.empty() ? std::string("<code>proofs/Paper.v</code> of the project") : "<a href=\"" + html_escape(m.coq_file) + "\">proofs/Paper.v</a>") +
       " (not re-checked by this report; <code>bash scripts/check-coq.sh</code> does).</p>\n";
  o += "<table id=\"results-table\">\n<tr><th>result</th><th>status</th><th>on which instances</th><th>why</th><th>certificates</th><th>Coq</th></tr>\n";
  for (const auto& r : m.results) {
    const std::string s = status_name(r.status);
    o += "<tr id=\"r-" + std::to_string(static_cast<int>(r.result)) + "\"><td><strong>" + html_escape(r.heading) + "</strong><br><span class=\"small\">" +
         html_escape(r.statement) + "</span></td><td class=\"status " + (r.refuted_by.empty() ? css_class(s) : "s-corrected") +
         "\">" + html_escape(r.status_text()) + "</td><td>";
    if (r.instances.empty()) o += "—";
    for (const auto& n : r.instances) {
      o += "<div>" + html_escape(n.text);
      if (!n.links.empty()) {
        o += ": ";
        for (std::size_t i = 0; i < n.links.size(); ++i) o += (i ? ", " : "") + html_link(n.links[i]);
        if (n.more) o += " and " + std::to_string(n.more) + " more";
      }
      o += "</div>";
    }
    o += "</td><td>";
    for (const auto& w : r.warnings) o += "<div class=\"warning\">" + html_escape(w) + "</div>";
    o += html_escape(r.why) + "</td><td>" + joined(r.certificates, "<br>", html_link) + "</td><td>" +
         joined(r.coq, "<br>", html_link) + "</td></tr>\n";
  }
  o += "</table>\n</section>\n";

  for (std::size_t k = 0; k < m.pairs.size(); ++k) {
    const auto& p = m.pairs[k];
    o += "<section id=\"pair-" + std::to_string(k) + "\">\n<h2>" + html_escape(p.heading) + "</h2>\n<p>Input SHA-256 <code>" + html_escape(p.sha256) +
         "</code>. Numbers are decimals rounded outward (the text encloses the certified value); hover for the exact rational.</p>\n";
    if (!p.normalization.empty()) o += "<p class=\"status s-corrected\">" + html_escape(p.normalization) + "</p>\n";
    if (!p.assumption_warning.empty()) o += "<p class=\"warning\">" + html_escape(p.assumption_warning) + "</p>\n";
    o += "<p><strong>Δ = ‖Q1* − Q2*‖∞ = " + html_number(p.delta) + "</strong>, attained at (s, a) = (" + std::to_string(p.argmax_state) +
         ", " + std::to_string(p.argmax_action) + ") (" + html_link(p.delta_certificate) + ").</p>\n";
    for (const auto& t : p.qstar) {
      o += "<h3>Q* of the " + html_escape(t.mdp) + " (γ = " + html_escape(t.gamma) + ", " + std::to_string(t.states) + " states × " +
           std::to_string(t.actions) + " actions, " + html_escape(t.method) + "; " + html_link(t.certificate) + ")</h3>\n";
      if (t.q.empty()) {
        o += "<p>Too large to show here: see the certificate. Greedy policy: " + html_escape(policy_text(t.policy)) + ".</p>\n";
        continue;
      }
      o += fold_open(t.q.size()) + "<table class=\"qstar\">\n<tr><th>s \\ a</th>";
      for (std::size_t a = 0; a < t.actions; ++a) o += "<th>" + std::to_string(a) + "</th>";
      o += "<th>π*(s)</th></tr>\n";
      for (std::size_t s = 0; s < t.q.size(); ++s) {
        o += "<tr><th>" + std::to_string(s) + "</th>";
        for (std::size_t a = 0; a < t.q[s].size(); ++a)
          o += std::string("<td class=\"num") + (s < t.policy.size() && t.policy[s] == static_cast<long>(a) ? " policy" : "") + "\">" +
               html_number(t.q[s][a]) + "</td>";
        o += "<td class=\"num\">" + (s < t.policy.size() ? std::to_string(t.policy[s]) : std::string("?")) + "</td></tr>\n";
      }
      o += "</table>\n" + fold_close(t.q.size());
    }
    o += "</section>\n";
  }

  for (std::size_t k = 0; k < m.plots.size(); ++k) {
    const auto& g = m.plots[k];
    o += "<section id=\"plots-" + std::to_string(k) + "\">\n<h2>" + html_escape(g.heading) + "</h2>\n<p class=\"small\">" + html_escape(g.caption) +
         "</p>\n";
    for (const auto& w : g.warnings) o += "<p class=\"warning\">" + html_escape(w) + "</p>\n";
    o += "<div class=\"plots\">\n";
    for (const auto& svg : g.svgs) o += svg + "\n";
    o += "</div>\n";
    for (const auto& t : g.tables) {
      o += "<table class=\"audit-rows\">\n<caption>" + html_escape(t.caption) + "</caption>\n<tr>";
      for (const auto& h : t.header) o += "<th>" + html_escape(h) + "</th>";
      o += "</tr>\n";
      for (const auto& row : t.rows) {
        o += "<tr>";
        for (const auto& cell : row) o += "<td>" + html_escape(cell) + "</td>";
        o += "</tr>\n";
      }
      o += "</table>\n<p class=\"small\">" + html_escape(t.footnote) + "</p>\n";
    }
    o += "</section>\n";
  }
  o += "<footer class=\"small\"><p>Written by <code>ttql-certify report</code> from the directories listed above. Every file named "
       "here is a relative link to the directory it came from.</p></footer>\n</body>\n</html>\n";
  return o;
}

std::string render_report_markdown(const ReportModel& m) {
  Footnotes fn;
  std::string o = "<!-- generator: " + std::string(kReportMark) + kSelfHashPlaceholder + " -->\n# " + markdown_escape(m.title) + "\n\n";
  o += "**Verified.** Every certificate this report shows was re-checked by the independent checker ttql-check before the report "
       "was written; a directory it did not verify is refused, not shown.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& v : m.verification)
    rows.push_back({"`" + v.directory + "`", markdown_escape(v.kind), markdown_escape(v.subject),
                    markdown_escape(v.verdict) + (v.command.empty() ? "" : " (`" + v.command + "`)")});
  o += markdown_table({"directory", "kind", "what", "verdict"}, rows) + "\n";
  std::string coverage;
  for (const auto& v : m.verification)
    if (!v.evaluated.empty())
      coverage += "- `" + v.directory + "` covers " + markdown_escape(joined_texts(v.evaluated)) + ". **Not evaluated:** " +
                  markdown_escape(joined_texts(v.not_evaluated)) + ".\n";
  if (!coverage.empty())
    o += "What each pair run evaluated (its summary.json's coverage, re-derived by ttql-check); the statuses below rest on "
         "these only:\n\n" + coverage + "\n";

  o += "## The paper's results\n\nIn the paper's numbering and order. *holds*: every certified instance holds; *fails*: some certified "
       "instance is violated; *corrected*: violated as stated, while the corrected statement holds at every instance of it; *not "
       "decidable numerically*: an asymptotic or probabilistic statement. Coq theorems: " +
       (m.coq_file.empty() ? std::string("`proofs/Paper.v` of the project") : "[proofs/Paper.v](" + m.coq_file + ")") +
       " (not re-checked by this report).\n\n";
  rows.clear();
  for (const auto& r : m.results) {
    std::string inst;
    for (const auto& n : r.instances) {
      inst += (inst.empty() ? "" : "<br>") + markdown_escape(n.text);
      if (!n.links.empty()) {
        inst += ": ";
        for (std::size_t i = 0; i < n.links.size(); ++i) inst += (i ? ", " : "") + md_link(n.links[i]);
        if (n.more) inst += " and " + std::to_string(n.more) + " more";
      }
    }
    std::string why;
    for (const auto& w : r.warnings) why += "**" + markdown_escape(w) + "**<br>";
    rows.push_back({"**" + markdown_escape(r.heading) + "**<br>" + markdown_escape(r.statement), "**" + markdown_escape(r.status_text()) + "**",
                    inst.empty() ? "—" : inst, why + markdown_escape(r.why), joined(r.certificates, "<br>", md_link), joined(r.coq, "<br>", md_link)});
  }
  o += markdown_table({"result", "status", "on which instances", "why", "certificates", "Coq"}, rows) + "\n";

  for (const auto& p : m.pairs) {
    o += "## " + markdown_escape(p.heading) + "\n\nInput SHA-256 `" + p.sha256 +
         "`. Numbers are decimals rounded outward (the text encloses the certified value); exact values in the footnotes.\n\n";
    if (!p.normalization.empty()) o += "**" + markdown_escape(p.normalization) + "**\n\n";
    if (!p.assumption_warning.empty()) o += "**" + markdown_escape(p.assumption_warning) + "**\n\n";
    o += "**Δ = ‖Q1\\* − Q2\\*‖∞ = " + fn.cite(p.delta) + "**, attained at (s, a) = (" + std::to_string(p.argmax_state) + ", " +
         std::to_string(p.argmax_action) + ") (" + md_link(p.delta_certificate) + ").\n\n";
    for (const auto& t : p.qstar) {
      o += "### Q\\* of the " + t.mdp + " (γ = " + markdown_escape(t.gamma) + ", " + std::to_string(t.states) + " states × " +
           std::to_string(t.actions) + " actions, " + t.method + "; " + md_link(t.certificate) + ")\n\n";
      if (t.q.empty()) {
        o += "Too large to show here: see the certificate. Greedy policy: " + policy_text(t.policy) + ".\n\n";
        continue;
      }
      std::vector<std::string> header{"s \\\\ a"};
      for (std::size_t a = 0; a < t.actions; ++a) header.push_back(std::to_string(a));
      header.push_back("π\\*(s)");
      std::vector<std::vector<std::string>> qrows;
      for (std::size_t s = 0; s < t.q.size(); ++s) {
        std::vector<std::string> row{std::to_string(s)};
        for (std::size_t a = 0; a < t.q[s].size(); ++a) {
          const bool greedy = s < t.policy.size() && t.policy[s] == static_cast<long>(a);
          row.push_back(greedy ? "**" + fn.cite(t.q[s][a]) + "**" : fn.cite(t.q[s][a]));
        }
        row.push_back(s < t.policy.size() ? std::to_string(t.policy[s]) : "?");
        qrows.push_back(row);
      }
      o += fold_open(t.q.size()) + markdown_table(header, qrows) + "\n" + fold_close(t.q.size());
    }
  }
  for (const auto& g : m.plots) {
    o += "## " + markdown_escape(g.heading) + "\n\n" + markdown_escape(g.caption) + "\n\n";
    for (const auto& w : g.warnings) o += "**" + markdown_escape(w) + "**\n\n";
    for (const auto& svg : g.svgs) o += svg + "\n\n";
    for (const auto& t : g.tables) {
      std::vector<std::string> header;
      std::vector<std::vector<std::string>> rows;
      for (const auto& h : t.header) header.push_back(markdown_escape(h));
      for (const auto& row : t.rows) {
        rows.emplace_back();
        for (const auto& cell : row) rows.back().push_back(markdown_escape(cell));
      }
      o += "**" + markdown_escape(t.caption) + "**\n\n" + markdown_table(header, rows) + "\n" + markdown_escape(t.footnote) + "\n\n";
    }
  }
  if (!fn.notes.empty()) o += fn.text() + "\n";
  o += "Written by `ttql-certify report` from the directories listed above; every file named here is a relative link.\n";
  return o;
}

}  // namespace ttql
