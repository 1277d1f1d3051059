// locogen's command line: the commands wired to their parsers and exit codes (cli_main.h).
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli_main.h"
#include "commands/commands.h"
#include "locogen/core/diagnostics.h"
#include "locogen/driver/derive_command.h"

namespace locogen::cli {

int Main(int argc, char** argv) {
  CLI::App app{"locogen: geometric mechanics of nonholonomic locomotion systems"};
  app.require_subcommand(1);
  app.allow_extras(false);

  // Each command: its arguments, filled by the parser, and what runs it.
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
  const auto add = [&]<class Args>(CLI::App* (*add_command)(CLI::App&, Args&), int (*run)(const Args&)) {
    auto args = std::make_shared<Args>();
    commands.emplace_back(add_command(app, *args), [args, run] { return run(*args); });
  };
  commands.emplace_back(app.add_subcommand("models", "list the built-in models as JSON"), RunModels);
  add(
      locogen::gen::AddDeriveCommand,
      +[](const locogen::gen::DeriveCommandArgs& a) { return locogen::gen::RunDeriveCommand(a, "locogen"); });
  add(AddEvalCommand, RunEval);
  add(AddSimulateCommand, RunSimulate);
  add(AddReportCommand, RunReport);
  add(AddDrawCommand, RunDraw);
  add(AddOptimizeGaitCommand, RunOptimizeGait);
  add(AddLatexCommand, RunLatex);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help
    std::cerr << "locogen: error: " << ParseErrorMessage(app, e) << "\n";
    return kExitBadInput;
  }
  try {
    for (const auto& [command, run] : commands) {
      if (command->parsed()) return run();
    }
  } catch (const locogen::gen::SpecError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::cerr << "locogen: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const SingularError& e) {
    std::cerr << "locogen: " << e.what() << "\n";
    return kExitSingular;
  } catch (const ToolError& e) {
    std::cerr << "locogen: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "locogen: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace locogen::cli
