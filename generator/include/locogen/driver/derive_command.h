// The `derive` command, one implementation for both generator executables: `locogen derive`
// (the CLI) and `locogen_gen derive` (the build-time tool behind locogen_add_model).
//   derive SPEC --out DIR [--display-path PATH] [--bracket-depth N] [--quiet] [--progress-after S]
// A derivation that runs longer than 2 s reports each stage it enters on stderr with the elapsed
// time ("locogen: derive: 2.4 s: dynamics"); --quiet silences it.
// Exit codes: 0 success; 2 bad input (a command-line error, an unusable --out, or a bad or
// unsupported spec with SPEC:LINE:COL: error: ...); 1 internal error.
#pragma once

#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace locogen::gen {

/// The options of the derive command.
struct DeriveCommandArgs {
  std::string spec;           ///< the model spec (YAML)
  std::string out;            ///< output directory
  std::string display_path;   ///< spec path printed in the generated files; empty: `spec` as given
  int bracket_depth = 0;      ///< DeriveOptions::bracket_depth (0: automatic)
  bool quiet = false;         ///< no progress report on stderr
  double progress_after = 2;  ///< seconds before the first progress line (then every 2 s)
};

/// Adds the `derive` subcommand to `app`; parsing fills `args`.
CLI::App* AddDeriveCommand(CLI::App& app, DeriveCommandArgs& args);

/// Why `dir` cannot be an output directory, or "" if it can: an empty path, an existing file that
/// is not a directory, a path whose nearest existing ancestor is not a directory, or a directory
/// (the nearest existing one) in which no file can be created (checked by creating and removing a
/// probe file). Creates nothing else.
std::string OutputDirectoryProblem(const std::string& dir);

/// Derives args.spec and writes <model>_kernels.h, <model>_kernels-inl.h, <model>_kernels.cpp,
/// <model>_kernels_float.cpp and <model>.tex to args.out (files whose contents are unchanged are not rewritten), then
/// prints a summary of the model to stdout. Diagnostics go to stderr, an internal error as
/// "<program>: internal error: ...". Returns the exit code (see above).
int RunDeriveCommand(const DeriveCommandArgs& args, const std::string& program);

}  // namespace locogen::gen
