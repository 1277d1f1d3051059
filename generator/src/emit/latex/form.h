// The printed form of a formula: a small tree that the LaTeX document, its line breaker and the
// machine-readable twin are all rendered from. Every display transformation (common denominators,
// full-angle trigonometry, signs pulled out of sums, fractions) happens while a Form is built;
// rendering only writes it out, in TeX or in GiNaC's input syntax (the twin, which the tests parse
// back and evaluate against the kernels). Internal to the LaTeX emitter.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace locogen::gen::latex {

struct Form;
using FormPtr = std::shared_ptr<const Form>;

enum class FormKind {
  kNumber,    ///< a nonnegative rational
  kAtom,      ///< a symbol: a variable, a named intermediate, an opaque constant
  kNeg,       ///< -arg
  kSum,       ///< args, each printed with its own sign (a kNeg term prints as " - ...")
  kProduct,   ///< juxtaposed factors (a leading kNumber is the coefficient)
  kFraction,  ///< args[0] / args[1]
  kPower,     ///< args[0] ^ exponent
  kCall,      ///< function `name` of args[0]
};

struct Form {
  FormKind kind = FormKind::kNumber;
  GiNaC::numeric value = 0;  ///< kNumber; kPower exponent
  std::string tex;           ///< kAtom: TeX; kCall: the TeX function name ("\\sin")
  std::string twin;          ///< kAtom: twin name; kCall: GiNaC function name ("sin")
  std::vector<FormPtr> args;
};

// ---- construction (light simplification only: flattening, 0 and 1) -------------------------
FormPtr Number(const GiNaC::numeric& v);  ///< a negative v becomes Neg(Number(-v))
FormPtr Atom(std::string tex, std::string twin);
FormPtr Neg(FormPtr a);                         ///< Neg(Neg(x)) = x
FormPtr Sum(std::vector<FormPtr> terms);        ///< flattens sums; a single term is returned as is
FormPtr Product(std::vector<FormPtr> factors);  ///< flattens; pulls Neg out; 1 factors dropped
FormPtr Fraction(FormPtr num, FormPtr den);
FormPtr Power(FormPtr base, const GiNaC::numeric& exponent);
FormPtr Call(std::string tex, std::string twin, FormPtr arg);

bool IsNeg(const FormPtr& f);
bool IsZero(const FormPtr& f);
/// Strips one Neg.
FormPtr Positive(const FormPtr& f);

// ---- rendering -------------------------------------------------------------------------------
/// TeX (math mode). Parentheses where precedence needs them.
std::string Tex(const FormPtr& f);
/// GiNaC input syntax, fully parenthesised: the twin.
std::string Twin(const FormPtr& f);
/// A rational as GiNaC writes it ("3", "-1/2").
std::string NumText(const GiNaC::numeric& v);
/// Prints as a symbol (an atom, or an atom to a positive integer power): goes into a coefficient's
/// fraction, and stays in front when a product breaks.
bool IsSimple(const FormPtr& f);

/// Estimated width in points of TeX math at 10pt (display style); an overestimate by design.
double TexWidth(const std::string& tex);
double Width(const FormPtr& f);

/// Breaks `f` into pieces of at most `width` points, each a string of TeX that can end a line of
/// an aligned display: sums break before their signs (inside a product's parentheses, which
/// become \Bigl( \Bigr)), long products between factors (the next line starts with \cdot), and a
/// fraction with a long numerator is written as 1/den times the numerator. A piece is wider than
/// `width` only if no break exists inside it.
std::vector<std::string> Break(const FormPtr& f, double width);

}  // namespace locogen::gen::latex
