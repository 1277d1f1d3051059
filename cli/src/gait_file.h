// Gait files: a shape trajectory in YAML, as a Fourier series or as expressions in t. The format
// (also docs/gaits.md):
//
//   # r_j(t) = a0 + sum_k cos[k-1] cos(k t) + sin[k-1] sin(k t), t in [0, 2 pi)
//   gait: fourier
//   shape:
//     alpha1: {a0: 0.0, cos: [0.0], sin: [0.6]}
//     alpha2: {a0: 0.0, cos: [0.6], sin: [0.0]}
//
//   gait: expression
//   shape:
//     alpha1: "0.5*sin(t)"
//     alpha2: "0.5*cos(t)"
//
// The file is one YAML document, a map with exactly the keys `gait` (fourier | expression) and
// `shape`. `shape` maps every shape variable of the model, and nothing else, to its series or
// expression. A series is a map with the optional keys a0 (a number, default 0), cos and sin
// (lists of numbers, default empty, at most kMaxHarmonics entries each); numbers must be finite.
// An expression is a string in the language of locogen/runtime/expression.h with the variable t.
// Every problem is a gen::SpecError "FILE:LINE:COL: error: MESSAGE" at the offending node (1-based
// line and column); an expression error points at the offending character of the expression when
// the string is written on one line.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "locogen/runtime/gait.h"

namespace locogen::cli {

/// Most harmonics a Fourier series in a gait file may have (entries of `cos` or `sin`).
inline constexpr int kMaxHarmonics = 64;

/// Reads a gait file; throws locogen::gen::SpecError (file:line:col diagnostics, 1-based line and
/// column from yaml-cpp marks) on any problem, including an unreadable file (no line/column).
/// `shape_names` are the model's shape variables: the file must define exactly these.
/// Returns a runtime::FourierGait or a runtime::ExpressionGait (names in `shape_names` order).
std::unique_ptr<runtime::Gait> ReadGaitFile(const std::string& path, const std::vector<std::string>& shape_names);

/// As ReadGaitFile, for the text of a file; `display_path` names it in diagnostics.
std::unique_ptr<runtime::Gait> ReadGaitText(const std::string& text, const std::string& display_path,
                                            const std::vector<std::string>& shape_names);

}  // namespace locogen::cli
