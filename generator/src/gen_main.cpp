// locogen_gen: the build-time generator behind locogen_add_model().
//   locogen_gen derive SPEC --out DIR [--display-path PATH] [--bracket-depth N]   (as `locogen derive`)
// Exit codes: 0 ok, 2 bad input (SPEC:LINE:COL: error: ...), 1 internal error.
#include <CLI/CLI.hpp>

#include "locogen/driver/derive_command.h"

int main(int argc, char** argv) {
  CLI::App app{"locogen_gen: derive a locogen model spec into C++ kernels and LaTeX"};
  app.require_subcommand(1);
  locogen::gen::DeriveCommandArgs derive_args;
  locogen::gen::AddDeriveCommand(app, derive_args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return locogen::gen::RunDeriveCommand(derive_args, "locogen_gen");
}
