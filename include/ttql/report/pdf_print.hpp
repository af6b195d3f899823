// The reviewer's report as PDF: its HTML page printed by headless Chromium.
#pragma once
#include <filesystem>
#include <string>

namespace ttql {

// The Chromium to print with: `given` if not empty (it must be an executable file), else
// chromium or chromium-browser on $PATH. Throws UsageError saying what was looked for and how
// to get one (scripts/setup.sh installs chromium), so that a PDF is refused before any work.
std::filesystem::path find_chromium(const std::string& given);

// The PDF of `html`, a self-contained page whose relative links are relative to `link_base`
// (an absolute directory): the page gets <base href="file://link_base/"> so that the PDF's links
// reach the files they name, and every <details> open (paper has no click), is written into a private directory and printed there by
// `chromium --headless --no-sandbox --no-pdf-header-footer --print-to-pdf=...` with a fresh
// profile; the PDF's bytes are read back. `mark` (if not empty) is appended after the final
// %%EOF as a PDF comment line, "%" + mark + the self-hash placeholder, which the output rule
// stamps (output_file.hpp). Throws UsageError with Chromium's first lines of stderr if it
// exits non-zero or writes no file that starts with %PDF.
std::string print_pdf(const std::filesystem::path& chromium, const std::string& html, const std::filesystem::path& link_base,
                      const std::string& mark);

}  // namespace ttql
