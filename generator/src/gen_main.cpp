// locogen_gen: the build-time generator behind locogen_add_model().
//   locogen_gen derive SPEC --out DIR [--display-path PATH]
// Exit codes: 0 ok, 2 bad spec (SPEC:LINE:COL: error: ...), 1 internal error.
#include <iostream>

#include <CLI/CLI.hpp>

#include "locogen/core/diagnostics.h"
#include "locogen/model/pipeline.h"

int main(int argc, char** argv) {
  CLI::App app{"locogen_gen: derive a locogen model spec into C++ kernels and LaTeX"};
  app.require_subcommand(1);
  std::string spec, out, display;
  CLI::App* derive = app.add_subcommand("derive", "derive SPEC into DIR");
  derive->add_option("spec", spec, "model spec (YAML)")->required();
  derive->add_option("--out", out, "output directory")->required();
  derive->add_option("--display-path", display, "spec path printed in the generated headers");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    locogen::gen::DerivedModel model = locogen::gen::DeriveSpecFile(spec);
    locogen::gen::DiskSink sink(out);
    locogen::gen::EmitModel(model, display.empty() ? spec : display, sink);
  } catch (const locogen::gen::SpecError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "locogen_gen: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
