#include "ttql/report/pdf_print.hpp"

#include <fstream>

#include "ttql/core/errors.hpp"
#include "ttql/output/output_file.hpp"
#include "ttql/report/report_text.hpp"
#include "ttql/report/subprocess.hpp"

namespace ttql {
namespace fs = std::filesystem;
namespace {

constexpr unsigned kChromiumSeconds = 300;  // a headless print takes seconds; a hung browser is stopped

// A file: URL of an absolute directory, percent-encoded, ending in '/'.
std::string file_url(const fs::path& dir) {
  const std::string out = "file://" + percent_encode_path(dir.generic_string());
  return out.ends_with('/') ? out : out + "/";
}

// Chromium's stderr without its D-Bus complaints (no session bus in a headless run).
std::string chromium_errors(const std::string& err) {
  std::string out, line;
  for (std::size_t at = 0; at < err.size();) {
    const std::size_t end = std::min(err.find('\n', at), err.size());
    line = err.substr(at, end - at);
    if (line.find(":ERROR:dbus/") == std::string::npos && !line.empty()) out += line + "\n";
    at = end + 1;
  }
  return out;
}

}  // namespace

fs::path find_chromium(const std::string& given) {
  if (!given.empty()) {
    if (!is_executable_file(given)) throw UsageError("--chromium " + given + ": not an executable file");
    return fs::absolute(given);
  }
  if (const auto found = find_in_path({"chromium", "chromium-browser"})) return *found;
  throw UsageError("a PDF is printed by headless Chromium, and neither chromium nor chromium-browser is on PATH: install it "
                   "(bash scripts/setup.sh, or apt-get install chromium), pass --chromium PATH, or write FILE.html; nothing was written");
}

std::string print_pdf(const fs::path& chromium, const std::string& html, const fs::path& link_base, const std::string& mark) {
  PrivateDir tmp;
  std::string page = html;
  const std::string base = "<base href=\"" + file_url(fs::absolute(link_base)) + "\">\n";
  if (const auto head = page.find("<head>\n"); head != std::string::npos) page.insert(head + 7, base);
  // Paper has no click: folded tables (long Q* tables) are printed unfolded.
  for (std::size_t at = 0; (at = page.find("<details>", at)) != std::string::npos;) page.replace(at, 9, "<details open>");
  {
    std::ofstream f(tmp.path / "report.html", std::ios::binary);
    f << page;
    if (!f.flush()) throw UsageError("cannot write the page for Chromium into " + tmp.path.string());
  }
  fs::create_directory(tmp.path / "profile");
  const fs::path pdf = tmp.path / "report.pdf";
  const int code = run_program({chromium.string(), "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                "--disable-background-networking", "--disable-component-update", "--disable-sync",
                                "--user-data-dir=" + (tmp.path / "profile").string(), "--no-pdf-header-footer",
                                "--print-to-pdf=" + pdf.string(), file_url(tmp.path) + "report.html"},
                               tmp.path / "out", tmp.path / "err", kChromiumSeconds);
  std::string bytes = slurp_file(pdf);
  if (code != 0 || !bytes.starts_with("%PDF"))
    throw UsageError(chromium.string() + " (headless, --print-to-pdf) exited " + std::to_string(code) +
                     (code != 0         ? std::string()
                      : bytes.empty() ? " and wrote no PDF"
                                      : " but wrote no PDF (its file does not start with %PDF)") +
                     "; nothing was written" + first_lines(chromium_errors(slurp_file(tmp.path / "err")), 5));
  if (!mark.empty()) bytes += (bytes.ends_with('\n') ? "%" : "\n%") + mark + kSelfHashPlaceholder + "\n";
  return bytes;
}

}  // namespace ttql
