// The appendix of the paper's snake: Lipták et al. (2016), eqs. (6)/(8), (12), (14), (20), (21),
// (23), (25)-(26), (27)-(28) as printed, next to the derived quantities, with the verdicts of
// docs/paper-differences.md. Internal to the LaTeX emitter.
#pragma once

#include <string>

#include "printer.h"

namespace locogen::gen::latex {

/// The appendix for the paper's snake (models three_link_snake and three_link_snake_paper); ""
/// for every other model.
std::string PaperAppendix(Printer& printer);

}  // namespace locogen::gen::latex
