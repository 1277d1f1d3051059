// libFuzzer target: gait files (`locogen simulate --gait-file F`, cli/src/gait_file.h),
// YAML with Fourier series or expressions. Contract: returns a gait with the model's shape
// variables or throws SpecError "fuzz-gait.yaml:L:C: error: ..." (line and column >= 1); the
// gait evaluates to finite or NaN values. Anything else is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "finding.h"
#include "gait_file.h"
#include "locogen/core/diagnostics.h"

using locogen::fuzz::Finding;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string path = "fuzz-gait.yaml";
  try {
    const std::unique_ptr<locogen::runtime::Gait> gait = locogen::cli::ReadGaitText(text, path, {"alpha1", "alpha2"});
    if (!gait || gait->shape_dim() != 2) Finding("gait with the wrong dimension", text);
    double r[2], rdot[2], rddot[2];
    for (double t : {0.0, 1.0, 3.0, 6.2}) {
      gait->Evaluate(t, r, rdot, rddot);
      for (double v : {r[0], r[1], rdot[0], rdot[1], rddot[0], rddot[1]}) {
        if (std::isinf(v)) Finding("gait value is inf", text);
      }
    }
    (void)gait->Describe();
  } catch (const locogen::gen::SpecError& e) {
    const std::string what = e.what();
    const std::string prefix =
        path + ":" + std::to_string(e.loc().line) + ":" + std::to_string(e.loc().column) + ": error: ";
    if (e.loc().line < 1 || e.loc().column < 1 || what.rfind(prefix, 0) != 0) {
      Finding("diagnostic without FILE:LINE:COL", what);
    }
  }
  return 0;
}
