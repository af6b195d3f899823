#include "ttql/app/cli.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <vector>

#include "ttql/app/command_line.hpp"
#include "ttql/core/excerpt.hpp"
#include "ttql/core/json_reader.hpp"

namespace ttql {

Rational tolerance_option(const std::string& text) {
  std::string why;
  const auto t = parse_rational(text, why);
  if (!t || *t < 0)
    throw UsageError("--normalize-tolerance must be an exact rational >= 0, not " + quote_text(text, '\'', 60) +
                     (why.empty() ? "" : " (" + why + ")"));
  return *t;
}

namespace {

// --version on a command and on every subcommand below it (import prism included).
void add_version_flags(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({})) {
    sub->set_version_flag("--version", version_text());
    add_version_flags(*sub);
  }
}

// For "argument(s) not expected: --outt": the nearest option of the command that was parsed,
// or, for a word, the nearest subcommand there ("(did you mean --out?)"), else "".
std::string suggestion(const CLI::App& root, const CLI::App& parsed, const std::string& message) {
  const std::size_t colon = message.rfind(": ");
  if (colon == std::string::npos) return "";
  std::istringstream words(message.substr(colon + 2));
  std::string word, w;  // the first that looks like an option, else the first
  while (words >> w)
    if (word.empty() || (w.rfind("-", 0) == 0 && word.rfind("-", 0) != 0)) word = w;
  std::vector<std::string> names;
  if (word.rfind("-", 0) == 0) {
    for (const CLI::Option* o : parsed.get_options()) {
      for (const auto& n : o->get_lnames()) names.push_back("--" + n);
      for (const auto& n : o->get_snames()) names.push_back("-" + n);
    }
  } else {
    for (const CLI::App* sub : (&parsed == &root ? root : parsed).get_subcommands({})) names.push_back(sub->get_name());
  }
  const std::string near = nearest_key(word, names);
  return near.empty() ? "" : " (did you mean " + near + "?)";
}

// The main job's PAIR.json that is no file but nearly a subcommand's name ("rate").
std::string subcommand_meant(const CLI::App& root, const std::string& path) {
  std::error_code ec;
  if (path.empty() || path == "standard input" || std::filesystem::exists(path, ec)) return "";
  std::vector<std::string> names;
  for (const CLI::App* sub : root.get_subcommands({})) names.push_back(sub->get_name());
  return nearest_key(path, names);
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App root{"", "ttql-certify"};
  root.set_version_flag("--version", version_text());
  root.require_subcommand(0, 1);
  std::vector<Command> commands{add_certify_command(root, out, err), add_rates_command(root, out, err),
                                add_experiment_command(root, out, err), add_audit_command(root, out, err),
                                add_import_command(root, out, err), add_report_command(root, out, err),
                                add_coq_command(root, out, err), add_campaign_command(root, out, err)};
  add_version_flags(root);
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
    const CLI::App* parsed = &root;
    // Each subcommand by the name it was given: an alias as typed ("import storm").
    auto typed = [&](const CLI::App* sub) {
      for (const std::string& alias : sub->get_aliases())
        if (std::find(argv + 1, argv + argc, alias) != argv + argc) return alias;
      return sub->get_name();
    };
    for (const auto* sub = &root; !sub->get_subcommands().empty();) name += " " + typed(sub = parsed = sub->get_subcommands().front());
    // CLI11's message quotes the value it refused (a 1 MB --precision, say): an excerpt of it.
    std::string what = e.what();
    // A mistyped option explains a missing required one ("--sourse"), and a mistyped
    // subcommand a missing subcommand ("import prizm"): CLI11 checks requirements before it
    // complains about arguments it did not expect, so name that argument first.
    if (!dynamic_cast<const CLI::ExtrasError*>(&e)) {
      std::string unexpected;
      for (const std::string& extra : parsed->remaining())
        if (unexpected.empty() && ((extra.size() > 1 && extra[0] == '-') || !parsed->get_subcommands({}).empty())) unexpected = extra;
      if (!unexpected.empty()) what = "The following argument was not expected: " + unexpected;
    }
    const bool extras = dynamic_cast<const CLI::ExtrasError*>(&e) || what != e.what();
    const std::string near = extras ? suggestion(root, *parsed, what) : "";
    err << name << ": " << excerpt(what, 2 * kExcerptChars) << near << "\n(run " << name << " --help)\n";
    return kExitBadInput;
  }
  const Command* chosen = &commands.front();
  for (const auto& c : commands)
    if (c.app != &root && c.app->parsed()) chosen = &c;
  // The main job's options (and PAIR.json) before a subcommand's name belong to the main job,
  // which does not run: refused, not silently dropped (`ttql-certify --out D rates ...`).
  if (chosen != &commands.front())
    for (const CLI::Option* o : root.get_options())
      if (o->count() > 0) {
        err << chosen->program << ": " << (o->get_name().empty() ? o->get_name(true) : o->get_name())
            << " is the main job's, given before '" << chosen->app->get_name()
            << "': put the subcommand's options after its name\n(run " << chosen->program << " --help)\n";
        return kExitBadInput;
      }
  if (chosen == &commands.front())
    if (const std::string near = subcommand_meant(root, chosen->input()); !near.empty()) {
      err << "ttql-certify: " << excerpt(chosen->input(), kExcerptChars) << ": no such file (did you mean the subcommand "
          << near << "?)\n(run ttql-certify --help)\n";
      return kExitBadInput;
    }
  try {
    return chosen->run();
  } catch (...) {
    return report_current_exception(err, chosen->program, chosen->input ? chosen->input() : "");
  }
}

}  // namespace ttql
