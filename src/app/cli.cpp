#include "ttql/app/cli.hpp"

#include <vector>

#include "ttql/app/command_line.hpp"
#include "ttql/core/excerpt.hpp"

namespace ttql {

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App root{"", "ttql-certify"};
  root.set_version_flag("--version", version_text());
  root.require_subcommand(0, 1);
  std::vector<Command> commands{add_certify_command(root, out, err), add_rates_command(root, out, err),
                                add_experiment_command(root, out, err), add_audit_command(root, out, err),
                                add_import_command(root, out, err), add_report_command(root, out, err),
                                add_coq_command(root, out, err)};
  for (auto& c : commands)
    if (c.app != &root) c.app->set_version_flag("--version", version_text());
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForVersion& e) {
    out << e.what() << "\n";
    return kExitDecided;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help: of the subcommand given, if any
      out << root.help();
      return kExitDecided;
    }
    std::string name = "ttql-certify";
    for (const auto* sub : root.get_subcommands()) name += " " + sub->get_name();
    // CLI11's message quotes the value it refused (a 1 MB --precision, say): an excerpt of it.
    err << name << ": " << excerpt(e.what(), 2 * kExcerptChars) << "\n(run " << name << " --help)\n";
    return kExitBadInput;
  }
  const Command* chosen = &commands.front();
  for (const auto& c : commands)
    if (c.app != &root && c.app->parsed()) chosen = &c;
  try {
    return chosen->run();
  } catch (...) {
    return report_current_exception(err, chosen->program, chosen->input ? chosen->input() : "");
  }
}

}  // namespace ttql
