// kinsynth: kinematic models fit for calibration, and code that identifies them.
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/version.hpp"
#include "error/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"kinsynth: analyse, synthesise and generate code for kinematic calibration models"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("kinsynth ") + kinsynth::cli::version);
  try {
    kinsynth::cli::register_commands(app);
  } catch (const kinsynth::Error& e) {
    // Only a command-line specification that disagrees with the commands'
    // code (an InternalError) gets here.
    std::cerr << e.diagnostic() << "\n";
    return e.exit_status();
  }
  // CLI11 would answer an unknown command with "a subcommand is required";
  // name the word that was not understood instead.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->check_name(argv[1]);
    if (!known) {
      std::cerr << "kinsynth: error: unknown command '" << argv[1] << "' (see kinsynth --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; misuse of the command line (an unknown
    // option, a value out of its range) exits 2, a failure of the work 1.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const kinsynth::Error& e) {
    // A user error exits 1, a broken invariant (InternalError) 3.
    std::cerr << e.diagnostic() << "\n";
    return e.exit_status();
  } catch (const std::exception& e) {
    // From a library below kinsynth (the file system, the allocator): the
    // work failed, whatever the input.
    std::cerr << "kinsynth: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
