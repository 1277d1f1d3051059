// The generator pipeline end to end: spec file -> derived model -> files in a sink.
#pragma once

#include <string>

#include "locogen/core/output_sink.h"
#include "locogen/pipeline/derived_model.h"

namespace locogen::gen {

/// Parses and derives the spec at `spec_path` (diagnostics name it as given).
DerivedModel DeriveSpecFile(const std::string& spec_path, const DeriveOptions& options = {});

/// Parses the spec at `spec_path` and derives its geometry only (DeriveGeometry).
DerivedModel DeriveGeometrySpecFile(const std::string& spec_path);

/// Writes <model>_kernels.h, <model>_kernels-inl.h, <model>_kernels.cpp, <model>_kernels_float.cpp
/// and <model>.tex.
/// `display_path` is the spec path printed in the files' headers.
void EmitModel(const DerivedModel& model, const std::string& display_path, OutputSink& sink);

/// The model's LaTeX document (as EmitModel writes it).
std::string LatexDocument(const DerivedModel& model, const std::string& display_path);

/// A short human-readable summary: classification, determinant, singular set, kernels.
std::string Summary(const DerivedModel& model);

}  // namespace locogen::gen
