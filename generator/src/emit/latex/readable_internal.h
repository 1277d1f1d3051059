// The ring computation behind the readable closed forms (readable.h), shared by its files:
// readable.cpp (the common denominator Delta: its atoms, its parity, the entries over it),
// readable_ring.cpp (IR to the ring of rational functions in t = tan(r/2)) and readable_trig.cpp
// (numerators as trigonometric polynomials, collected by parameter monomial, and their forms).
// Internal to the readable forms.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "readable.h"

namespace locogen::gen::latex {
namespace readable_internal {

using GiNaC::ex;
using GiNaC::is_a;
using GiNaC::numeric;

/// The ring computation outgrew its budget: the quantity is printed another way.
struct OverBudget : std::runtime_error {
  OverBudget() : std::runtime_error("over budget") {}
};

// Budgets (deterministic, so that the output is): terms of any numerator or denominator in the
// ring, IR nodes of one quantity's entries, Laurent terms of one numerator, and the work of one
// quantity (the terms of every normalised intermediate, summed).
constexpr std::size_t kMaxTerms = 600;
constexpr std::size_t kMaxDenominatorTerms = 120;
constexpr std::size_t kMaxNodes = 2500;
constexpr std::size_t kMaxFourier = 4000;
constexpr std::size_t kMaxWork = 4000;

inline std::size_t Terms(const ex& p) { return is_a<GiNaC::add>(p) ? p.nops() : 1; }

/// r * prod_j cos(r_j / 2)^c[j], r rational in t_j = tan(r_j / 2): the exact value of an IR node.
struct RV {
  ex r;
  std::vector<int> c;
};

/// A polynomial factor of denominators: the IR factor is kappa * poly^h, poly^h the homogenised
/// half-angle form c^deg poly(s / c).
struct PolyAtom {
  ex poly;
  std::vector<int> deg;
  FormPtr form;
  ex kappa = 1;
  int det_exp = 0;
};

/// A term of a trigonometric polynomial: 1, cos(k . r) or sin(k . r); in a printed group also
/// cos(k . r)^2 or sin(k . r)^2 (1 + cos 2u = 2 cos^2 u, 1 - cos 2u = 2 sin^2 u).
struct TrigKey {
  std::vector<int> k;
  int kind = 0;  // 0: constant, 1: cos, 2: sin, 3: cos^2, 4: sin^2
  bool operator<(const TrigKey& o) const {
    const auto l1 = [](const std::vector<int>& v) {
      int s = 0, nnz = 0;
      for (int x : v) {
        s += std::abs(x);
        nnz += x != 0;
      }
      return std::pair{s, nnz};
    };
    const auto a = l1(k), b = l1(o.k);
    if (a != b) return a < b;
    if (k != o.k) return k > o.k;
    return kind < o.kind;
  }
  bool operator==(const TrigKey& o) const { return k == o.k && kind == o.kind; }
};

using TrigPoly = std::map<TrigKey, numeric>;
using Monomial = std::vector<int>;  // exponents over the non-angle symbols
struct MonomialOrder {              // total degree descending, then lexicographic descending
  bool operator()(const Monomial& a, const Monomial& b) const {
    int da = 0, db = 0;
    for (int x : a) da += x;
    for (int x : b) db += x;
    if (da != db) return da > db;
    return a > b;
  }
};

/// Coefficients, and trigonometric polynomials, by parameter monomial.
using MonomialCoefficients = std::map<Monomial, numeric, MonomialOrder>;
using TrigPolys = std::map<Monomial, TrigPoly, MonomialOrder>;

/// The content of rational coefficients: the sign of the first times gcd of the numerators / lcm
/// of the denominators; 1 if they are all zero (readable_trig.cpp).
numeric Content(const std::vector<numeric>& cs);

}  // namespace readable_internal

struct ReadableForms::Impl {
  const DerivedModel& m;
  IrForms& plain;
  ir::Graph& g;
  std::string det_name;
  int s = 0;
  std::vector<GiNaC::ex> t, sv, cv, z;  // per angle: tan, sin, cos of the half angle; e^{i r / 2}
  std::vector<int> angle_of_var;        // IR variable -> angle, or -1
  std::vector<GiNaC::ex> var_sym;       // IR variable -> ring symbol (non-shape variables)
  struct Sym {
    GiNaC::ex sym;
    FormPtr form;
  };
  std::vector<Sym> syms;  // non-angle symbols in printing order (variables, then opaque)
  std::map<ir::Expr, GiNaC::ex> opaque;
  std::unordered_map<ir::Expr, bool> shape_dep;
  std::unordered_map<ir::Expr, std::optional<readable_internal::RV>> memo;
  std::vector<readable_internal::PolyAtom> atoms;
  std::vector<int> det_c;  // exponent of cos(r_j / 2) in the determinant
  std::optional<readable_internal::RV> det_rv;
  std::map<std::pair<int, int>, std::map<int, GiNaC::numeric>> fourier_cache;
  std::map<ir::Expr, std::pair<GiNaC::ex, GiNaC::ex>> trig_pairs;  // argument -> (sin, cos) symbols of opaque atoms
  std::size_t work = 0;

  Impl(const DerivedModel& model, IrForms& p, std::string name);

  // ---- readable.cpp: the common denominator and the entries over it ----------------------------
  GiNaC::ex Normal(const GiNaC::ex& e);
  void AddAtom(ir::Expr e, int det_exp);
  void AddFoundAtom(const GiNaC::ex& poly);
  FormPtr AtomForm(const GiNaC::ex& num, const GiNaC::ex& den, const std::vector<int>& deg, FormPtr half_angles);
  readable_internal::RV Times(const readable_internal::RV& a, const readable_internal::RV& b);
  std::optional<Readable> Of(const std::vector<ir::Expr>& entries, const std::vector<Factor>& guard, bool allow_det);
  std::optional<Readable> Run(const std::vector<ir::Expr>& entries, const std::vector<Factor>& guard, bool allow_det);
  void FixParity(std::vector<int>* A, std::vector<int>* H);

  // ---- readable_ring.cpp: IR to the ring -------------------------------------------------------
  bool ShapeDep(ir::Expr e);
  GiNaC::ex Opaque(ir::Expr e);
  GiNaC::ex ShapeFree(ir::Expr e);
  bool Linear(ir::Expr e, const GiNaC::numeric& scale, std::map<int, GiNaC::numeric>* coef,
              std::vector<ir::Expr>* rest);
  std::optional<readable_internal::RV> Trig(ir::Op op, ir::Expr arg);
  GiNaC::ex HalfTangentPower(int j, int k);
  std::optional<readable_internal::RV> Convert(ir::Expr e);
  std::optional<readable_internal::RV> Build(ir::Expr e);
  bool HasAngle(const GiNaC::ex& p) const;
  std::vector<int> Degrees(const GiNaC::ex& p) const;

  // ---- readable_trig.cpp: numerators as trigonometric polynomials, and their forms -------------
  GiNaC::ex Reduce(const GiNaC::ex& e);
  readable_internal::MonomialCoefficients Monomials(const GiNaC::ex& poly);
  FormPtr MonomialForm(const readable_internal::Monomial& mono);
  FormPtr PolyForm(const GiNaC::ex& poly);
  const std::map<int, GiNaC::numeric>& FourierOf(int a, int b);
  readable_internal::TrigPolys Fourier(const GiNaC::ex& nsc);
  FormPtr TrigForm(const readable_internal::TrigKey& key);
  FormPtr TrigPolyForm(const readable_internal::TrigPoly& tp);
  FormPtr Collected(readable_internal::TrigPolys f, const FormPtr& den, std::size_t* terms);
  /// num / den * prod_j cos(r_j / 2)^T[j] (num in t, den shape-free, every T[j] at least num's
  /// degree in t_j and even) as a trigonometric polynomial in the full angles, collected.
  FormPtr FullAngles(const GiNaC::ex& num, const GiNaC::ex& den, const std::vector<int>& T, std::size_t* terms);
};

}  // namespace locogen::gen::latex
