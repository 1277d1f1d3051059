// Readable closed forms of kernel IR, for print only (the kernels keep their numerically chosen
// forms). A matrix of entries is written over one common denominator Delta, a product of powers of
// its denominators' factors (the constraint determinant det(omega_g)^k where that is what they
// are), with numerators that are trigonometric polynomials in the full shape angles: products of
// half-angle sines and cosines become sines and cosines of integer combinations of the angles
// ((sin a/2 - cos a/2)(sin a/2 + cos a/2) = -cos a, sin a/2 cos b/2 + ... = sin((a+b)/2)...),
// collected by parameter monomial.
//
// How: every entry goes to the exact ring of rational functions in t = tan(r/2) (times powers of
// cos(r/2), which keeps half-angle parity exact), where GiNaC's normal() is canonical; the
// denominator is divided by the known factors (the determinant's and the quantity's guard
// factors); Delta is their largest powers, with the fewest extra factors that make it even in
// every half angle (so that every numerator is a polynomial in full angles); each numerator
// Delta * entry is expanded in e^{i r} and read off as a sum of cos(k . r) and sin(k . r).
// Nothing depends on GiNaC's term order: terms are collected into ordered maps by exponents.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "form.h"
#include "ir_form.h"
#include "locogen/pipeline/derived_model.h"

namespace locogen::gen::latex {

struct Readable {
  /// The common denominator; null if there is none (every entry is its numerator).
  FormPtr denominator;
  /// Delta = det(omega_g)^det_power (the denominator prints as that); 0 if Delta is a product of
  /// other factors.
  int det_power = 0;
  std::vector<FormPtr> numerators;  ///< row-major
  std::size_t terms = 0;            ///< trigonometric terms over all numerators (a size measure)
  /// Entry i as one form: its numerator over the denominator.
  FormPtr Entry(std::size_t i) const;
};

class ReadableForms {
 public:
  /// `det_name`: the TeX name the determinant prints as ("\\det\\omega_g").
  ReadableForms(const DerivedModel& model, IrForms& plain, std::string det_name);
  ~ReadableForms();
  ReadableForms(const ReadableForms&) = delete;
  ReadableForms& operator=(const ReadableForms&) = delete;

  /// The readable form of `entries` over a common denominator, or nullopt if an entry is not a
  /// rational function of the half-angle sines and cosines (a bare angle, |x|, ...) or the ring
  /// computation grows beyond its budget. `guard`: factors the entries are known to divide by.
  std::optional<Readable> Of(const std::vector<ir::Expr>& entries, const std::vector<Factor>& guard,
                             bool allow_det = true);

  /// The TeX name of det(omega_g) and its form as the kernel computes it.
  const std::string& det_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace locogen::gen::latex
