// Displays of the LaTeX document: aligned equations whose long right-hand sides break over lines,
// and matrices as bmatrix where they fit the line, entry lists otherwise. Widths are estimated
// from the forms (form.h, an overestimate); the page is article 10pt, A4 with 1.5 cm margins (a
// text width of 510 pt), and tests/generator/latex_layout.cmake checks the result with pdflatex.
// Internal to the LaTeX emitter.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "form.h"

namespace locogen::gen::latex {

/// Width available to a display line, in points (text width 510 pt, less a margin).
constexpr double kDisplayWidth = 470;

/// Long blocks are set in \\small: 9pt, this size relative to the 10pt that widths are estimated in.
constexpr double kSmall = 0.9;

/// An align* display: one `lhs &= rhs` equation after another, right-hand sides broken to the
/// display width at font size `scale` (1 or kSmall).
class Align {
 public:
  explicit Align(double scale = 1) : scale_(scale) {}
  void Add(const std::string& lhs, const FormPtr& rhs);
  /// An equation whose right-hand side is TeX already (short).
  void AddTex(const std::string& lhs, const std::string& rhs);
  bool empty() const { return lines_.empty(); }
  std::string Tex() const;

 private:
  double scale_;
  std::vector<std::string> lines_;
};

/// The TeX subscript of entry (i, j) (1-based) of a rows x cols matrix: "_{12}", "_{3}" for
/// vectors, "_{1,12}" past 9; "" for a scalar.
std::string EntryIndex(int rows, int cols, int i, int j);

/// `lhs = prefix [entries]` as one bmatrix display, if it fits the line; else "".
std::string MatrixDisplay(const std::string& lhs, const std::string& prefix, const std::vector<FormPtr>& entries,
                          int rows, int cols, double scale = 1);

/// The left-hand side of entry (i, j), 1-based.
using EntryName = std::function<std::string(int i, int j)>;
/// name + EntryIndex.
EntryName Indexed(const std::string& name, int rows, int cols);

/// Entries as a list, `lhs(i, j) = ...`: zero entries left out (and said so), of a symmetric
/// matrix only i <= j. `value(k)` is the right-hand side of entry k (row-major).
std::string EntryList(const EntryName& lhs, const std::vector<FormPtr>& entries, int rows, int cols,
                      const std::function<FormPtr(const FormPtr&)>& rhs = nullptr, double scale = 1);

/// True if the square matrix is symmetric (equal twins).
bool Symmetric(const std::vector<FormPtr>& entries, int rows, int cols);

}  // namespace locogen::gen::latex
