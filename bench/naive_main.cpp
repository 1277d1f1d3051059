// locogen_naive_gen: writes the benchmark's naive baseline (naive_emitter.h) for a spec.
//   locogen_naive_gen SPEC --out FILE.h [--display-path PATH]
// Exit codes: 0 ok, 2 bad input (SPEC:LINE:COL: error: ...), 1 internal error.
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "locogen/core/diagnostics.h"
#include "locogen/driver/pipeline.h"
#include "naive_emitter.h"

int main(int argc, char** argv) {
  CLI::App app{"locogen_naive_gen: the unsimplified GiNaC-printed expressions of SPEC (benchmark baseline)"};
  std::string spec, out, display;
  app.add_option("spec", spec, "model spec (YAML)")->required();
  app.add_option("--out", out, "output header")->required();
  app.add_option("--display-path", display, "spec path printed in the header");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    locogen::gen::DerivedModel model = locogen::gen::DeriveSpecFile(spec);
    const std::string text =
        locogen::gen::EmitNaiveHeader(locogen::gen::BuildNaiveModel(model), display.empty() ? spec : display);
    std::ofstream file(out, std::ios::binary);
    file << text;
    file.close();
    if (!file) {
      std::cerr << "locogen_naive_gen: cannot write " << out << "\n";
      return 1;
    }
  } catch (const locogen::gen::SpecError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "locogen_naive_gen: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
