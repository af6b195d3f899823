#include "ttql/app/command_line.hpp"

#include <iostream>

#include "ttql/core/json_reader.hpp"

namespace ttql {

std::string output_directory_help(const std::string& default_dir) {
  return "output directory (default " + default_dir + "; only files ttql-certify wrote there are replaced)";
}

namespace {
// "leave --out out" is advice only where --out is optional.
const CLI::Validator kNonEmptyPath(
    [](std::string& s) { return s.empty() ? std::string("is empty: give a path, or leave --out out") : std::string(); },
    "PATH");
const CLI::Validator kNonEmptyRequiredPath(
    [](std::string& s) { return s.empty() ? std::string("is empty: give a path") : std::string(); }, "PATH");

// '-' means standard output only where the output is one file.
const CLI::Validator kNotStdout(
    [](std::string& s) {
      return s == "-" ? std::string("is '-', standard output, but this command writes a directory of files: give a directory path")
                      : std::string();
    },
    "");
}  // namespace

void add_output_options(CLI::App& app, OutputOptions& options, const OutputHelp& help) {
  CLI::Option* out = app.add_option("--out", options.out, help.out);
  if (help.out_required) out->required()->check(kNonEmptyRequiredPath);
  else out->check(kNonEmptyPath);
  if (!help.single_file) out->check(kNotStdout);
  app.add_flag("--force", options.force, help.force);
  if (help.json) app.add_flag("--json", options.json, std::string("print ") + help.json + " instead of the table");
  if (help.quiet)
    app.add_flag("-q,--quiet", options.quiet, std::string("quiet: no progress lines on stderr, and no table: ") + help.quiet);
}

std::string read_text_input(const std::string& path, std::size_t max_bytes, const std::string& option) {
  if (path != "-") return read_file_limited(path, max_bytes);
  std::string text(max_bytes + 1, '\0');
  std::cin.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(std::cin.gcount()));
  if (text.size() > max_bytes) throw UsageError(option + " -: standard input holds more than " + std::to_string(max_bytes) + " bytes");
  return text;
}

}  // namespace ttql
