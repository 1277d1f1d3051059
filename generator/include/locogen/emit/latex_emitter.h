// LaTeX emitter: one standalone document per model with every derived quantity, printed from the
// same IR the kernels are emitted from (docs/latex.md). Each quantity is printed in the first of
// these forms that is short enough for a page:
//   - a closed form: a matrix over one common, factored denominator (powers of det(omega_g) where
//     that is what it is), numerators as trigonometric polynomials in the full angles collected by
//     parameter (print only: the kernels keep their half-angle forms);
//   - in terms of named intermediates that are printed too (K = -omega_g^{-1} omega_r, C through
//     its Christoffel symbols, the dynamics through Mt, C and N, ...);
//   - the kernel's IR as it is (half-angle products), or as a numbered straight-line program
//     (t_1 = ..., every shared subexpression once).
// Every printed formula has a machine-readable twin (GiNaC syntax) printed from the same form, or
// for a relation the items it names (the tests evaluate a relation from their values, with numeric
// twins of their own: tests/generator/latex_relation_twins.cpp), so that tests can check the
// document against the kernels.
#pragma once

#include <string>
#include <vector>

#include "locogen/emit/cpp_emitter.h"
#include "locogen/pipeline/derived_model.h"

namespace locogen::gen {

/// One printed item: a quantity of the catalogue, or a named intermediate that a relation uses.
struct LatexItem {
  std::string key;     ///< catalogue name, or "latex:<name>" for an intermediate
  std::string kernel;  ///< the catalogue quantity this item must equal ("" for an intermediate)
  int rows = 1;
  int cols = 1;
  std::string form;  ///< how it is printed: "closed form", "named intermediates", ...
  std::string tex;   ///< its block of the document
  /// Printed entry by entry: each entry's TeX right-hand side and its twin (GiNaC syntax in the
  /// variables v<IR variable index> and the temporaries of `definitions`).
  std::vector<std::string> entry_tex;
  std::vector<std::string> entry_twins;
  /// Straight-line program temporaries (twin name, twin expression), in order.
  std::vector<std::pair<std::string, std::string>> definitions;
  /// A quantity on its own, with every intermediate it names: what `locogen latex` prints.
  std::string standalone;
  /// Printed as a relation: in terms of other items (its TeX names them), no entry twins.
  bool relation = false;
};

struct LatexFormulas {
  std::string document;
  std::vector<LatexItem> items;  ///< every quantity and intermediate the document prints
};

/// The document and its items.
LatexFormulas PrintLatex(const DerivedModel& model, const EmitOptions& options);

/// <model>.tex
std::string EmitLatex(const DerivedModel& model, const EmitOptions& options);

/// The document's sentence on where the constraint determinant vanishes: the singular set as a
/// list of conditions, or that it never vanishes.
std::string SingularSetTex(const DerivedModel& model);

/// The LaTeX of one quantity (its item's `standalone`), or of its entry (row, col), 1-based, as
/// the document prints them (the same temporaries): for `locogen latex`. Throws std::out_of_range for a quantity the model
/// does not have or an entry outside it.
std::string LatexOfQuantity(const DerivedModel& model, const std::string& quantity, int row = 0, int col = 0);

}  // namespace locogen::gen
