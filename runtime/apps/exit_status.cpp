// The exit-status convention of every `rapteam` command (command::kExitOk, kExitFailed,
// kExitUsage): CLI11 gives each kind of parse error an exit code of its own (105 for a value that
// fails a check, 106 for a missing argument, 109 for an unknown option); users and scripts get
// one meaning per status instead.
#include <string>

#include "commands.hpp"

namespace rapteam::cli {

void add_exit_status_help(CLI::App& cmd) {
  if (cmd.get_footer().find("Exit status") == std::string::npos) {
    const std::string footer = cmd.get_footer();
    cmd.footer(footer.empty() ? std::string(command::kExitStatusHelp)
                              : footer + "\n" + command::kExitStatusHelp);
  }
  for (CLI::App* sub : cmd.get_subcommands([](CLI::App*) { return true; })) {
    add_exit_status_help(*sub);
  }
}

int exit_status(CLI::App& app, const CLI::ParseError& error) {
  const int status = app.exit(error);  // prints help, the version, or what was wrong
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success) ||
      dynamic_cast<const CLI::RuntimeError*>(&error) != nullptr) {
    return status;
  }
  return command::kExitUsage;
}

}  // namespace rapteam::cli
