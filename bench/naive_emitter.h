// The "naive" baseline for the benchmarks (bench/): the quantities of a derived model as the
// unsimplified GiNaC expressions a user would print without locogen's half-angle simplification
// and CSE. The ring expressions of the derivation (rational functions of t_j = tan(r_j / 2) and
// the parameters) are combined with plain GiNaC arithmetic (no normal(), no expand()), t_j is
// replaced by tan(r_j / 2), and each entry is printed by GiNaC's C printer (print_csrc_double):
// one plain function per quantity, no singularity guard.
//
// Quantities: ConstraintDeterminant, LocalConnection (-K), HeightFunction (H_12 ... per pair),
// LieBracket ([X1, X2], world coordinates), LarcDeterminant (two shape variables with
// closed-form brackets only), MassMatrix (Mt = [K; I]^T M [K; I]), ForwardDynamics
// (Mt^{-1} (tau - C - N) by Cramer's rule) and InverseDynamics (Mt rddot + C + N), the last three
// only for models with a Lagrangian. C and N are formed as in dynamics.h, differentiating the
// unsimplified Mt with GiNaC::diff.
//
// Used by `locogen_naive_gen SPEC --out FILE.h` and, for the interpretive (evalf) baseline, by
// the benchmark binary itself.
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "locogen/pipeline/derived_model.h"

namespace locogen::gen {

struct NaiveQuantity {
  std::string function;     ///< C++ function name, e.g. "LocalConnection"
  std::string description;  ///< one line
  int rows = 1;
  int cols = 1;
  bool theta = false;  ///< inputs beyond r and p
  bool rdot = false;
  bool rddot = false;
  bool tau = false;
  /// Row-major entries in the input symbols of NaiveModel (r, theta, p, rdot, rddot, tau):
  /// t_j already replaced by tan(r_j / 2). Unsimplified.
  std::vector<GiNaC::ex> entries;
};

struct NaiveModel {
  std::string name;
  std::vector<std::string> shape_names, param_names;
  /// Input symbols, printed as C array accesses: "r[0]", "theta", "p[0]", "rdot[0]", ...
  std::vector<GiNaC::symbol> r, p, rdot, rddot, tau;
  GiNaC::symbol theta{"theta"};
  std::vector<NaiveQuantity> quantities;
  const NaiveQuantity* Find(const std::string& function) const;
};

/// Builds the naive expressions from a derived model's exact stage results. Throws std::runtime_error for models whose
/// ring has derived parameter variables (axle angles, non-rational parameter expressions): not supported here.
NaiveModel BuildNaiveModel(const DerivedModel& model);

/// The header `locogen_naive_gen` writes: namespace locogen::naive::<model>, one inline function
/// per quantity, e.g. `void LocalConnection(const double* r, const double* p, double* out)`;
/// argument order r, theta, rdot, rddot, tau, p, out (only those the quantity uses).
std::string EmitNaiveHeader(const NaiveModel& naive, const std::string& display_path);

}  // namespace locogen::gen
