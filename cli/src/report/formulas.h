// The formulas of index.html: blocks of the model's LaTeX document, cut at their markers
// ("% locogen-begin NAME" ... "% locogen-end NAME"), typeset by latex and dvisvgm into inline SVG
// with the glyphs as paths, so that the page stays self-contained and shows the same LaTeX as the
// PDF.
#pragma once

#include <string>
#include <vector>

namespace locogen::cli::report {

/// The blocks the report shows: the reconstruction (K, the local connection), the constraint
/// determinant and the singular set, the height functions and the mass matrix.
const std::vector<std::string>& FormulaBlocks();

/// An HTML section with the blocks `names` of `document` (those it has) as inline SVG; empty if
/// it has none of them; without latex or dvisvgm on PATH, or if they fail, a note saying so.
/// Uses a temporary directory and leaves nothing behind.
std::string FormulasHtml(const std::string& document, const std::vector<std::string>& names = FormulaBlocks());

}  // namespace locogen::cli::report
