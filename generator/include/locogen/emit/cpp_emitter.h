// C++ emitter: straight-line, CSE'd, templated kernels from the IR (STYLE.md section 5), the
// explicit instantiations and the model's registry entry. The kernel bodies are printed by
// emit/straight_line.h; the emitter takes the model as const.
#pragma once

#include <string>
#include <vector>

#include "locogen/emit/straight_line.h"
#include "locogen/pipeline/derived_model.h"

namespace locogen::gen {

struct EmitOptions {
  std::string spec_path;    ///< as shown in headers (relative to the project root)
  std::string spec_sha256;  ///< of the spec file's bytes
};

struct GeneratedFile {
  std::string name;  ///< relative to the output directory, e.g. "three_link_snake_kernels.h"
  std::string contents;
};

/// <model>_kernels.h, <model>_kernels-inl.h, <model>_kernels.cpp (double, the registry entry),
/// <model>_kernels_float.cpp (float): one scalar type per translation unit.
std::vector<GeneratedFile> EmitCpp(const DerivedModel& model, const EmitOptions& options);

}  // namespace locogen::gen
