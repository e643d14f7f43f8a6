// seaprop: ship propulsion in waves, from the command line.
#include <iostream>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "engine/common/version.h"

int main(int argc, char** argv) {
  // Named, so that the usage line reads "seaprop", not the path it was run by
  // (the man page is made from this help).
  CLI::App app{"seaprop: ship propulsion in waves (actuator disk and blade-resolved propeller models)", "seaprop"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("seaprop ") + seaprop::engine_version_text());
  seaprop::cli::CommandRegistry::setup_all(app);
  // Built when --help prints, from the commands' own examples (cli/command_help.h).
  app.footer([&app] { return seaprop::cli::overview_footer(app); });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : seaprop::cli::kExitUsage;
  }
  return seaprop::cli::exit_code();
}
