// locogen: the command-line interface (README "The CLI"); one file per command in commands/.
// Exit codes: 0 success (also --help); 2 bad input (unknown names, malformed or non-finite
// numbers, a command line the argument parser rejects, unusable output paths, bad spec, gait or
// torque); 3 singular configuration; 1 internal error or a missing tool.
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/commands.h"
#include "locogen/core/diagnostics.h"
#include "locogen/driver/derive_command.h"

namespace cli = locogen::cli;

int main(int argc, char** argv) {
  CLI::App app{"locogen: geometric mechanics of nonholonomic locomotion systems"};
  app.require_subcommand(1);
  app.allow_extras(false);

  // Each command: its arguments, filled by the parser, and what runs it.
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
  const auto add = [&]<class Args>(CLI::App* (*add_command)(CLI::App&, Args&), int (*run)(const Args&)) {
    auto args = std::make_shared<Args>();
    commands.emplace_back(add_command(app, *args), [args, run] { return run(*args); });
  };
  commands.emplace_back(app.add_subcommand("models", "list the built-in models as JSON"), cli::RunModels);
  add(
      locogen::gen::AddDeriveCommand,
      +[](const locogen::gen::DeriveCommandArgs& a) { return locogen::gen::RunDeriveCommand(a, "locogen"); });
  add(cli::AddEvalCommand, cli::RunEval);
  add(cli::AddSimulateCommand, cli::RunSimulate);
  add(cli::AddReportCommand, cli::RunReport);
  add(cli::AddDrawCommand, cli::RunDraw);
  add(cli::AddOptimizeGaitCommand, cli::RunOptimizeGait);
  add(cli::AddLatexCommand, cli::RunLatex);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help
    std::cerr << "locogen: error: " << cli::ParseErrorMessage(app, e) << "\n";
    return cli::kExitBadInput;
  }
  try {
    for (const auto& [command, run] : commands) {
      if (command->parsed()) return run();
    }
  } catch (const locogen::gen::SpecError& e) {
    std::cerr << e.what() << "\n";
    return cli::kExitBadInput;
  } catch (const cli::UsageError& e) {
    std::cerr << "locogen: error: " << e.what() << "\n";
    return cli::kExitBadInput;
  } catch (const cli::SingularError& e) {
    std::cerr << "locogen: " << e.what() << "\n";
    return cli::kExitSingular;
  } catch (const cli::ToolError& e) {
    std::cerr << "locogen: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "locogen: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
