// The readable closed forms of readable.h: the common denominator Delta of a quantity's entries
// (the known factors and those factor() finds, as atoms; the power of the determinant, or the
// fewest extra factors that make it even in every half angle) and every entry's numerator over it.
#include "readable.h"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "readable_internal.h"

namespace locogen::gen::latex {

using GiNaC::ex;
using GiNaC::is_a;
using GiNaC::numeric;
using ir::Expr;
using readable_internal::Content;
using readable_internal::kMaxDenominatorTerms;
using readable_internal::kMaxNodes;
using readable_internal::kMaxTerms;
using readable_internal::kMaxWork;
using readable_internal::Monomial;
using readable_internal::MonomialOrder;
using readable_internal::OverBudget;
using readable_internal::PolyAtom;
using readable_internal::RV;
using readable_internal::Terms;
using readable_internal::TrigPoly;

ReadableForms::Impl::Impl(const DerivedModel& model, IrForms& p, std::string name)
    : m(model), plain(p), g(p.graph()), det_name(std::move(name)) {
  const Context& ctx = *m.ctx;
  s = ctx.shape_dim();
  for (int j = 0; j < s; ++j) {
    t.push_back(GiNaC::realsymbol("t" + std::to_string(j)));
    sv.push_back(GiNaC::realsymbol("s" + std::to_string(j)));
    cv.push_back(GiNaC::realsymbol("c" + std::to_string(j)));
    z.push_back(GiNaC::symbol("z" + std::to_string(j)));
  }
  angle_of_var.assign(ctx.vars().size(), -1);
  var_sym.resize(ctx.vars().size());
  for (std::size_t v = 0; v < ctx.vars().size(); ++v) {
    if (ctx.vars()[v].kind == VarKind::kShape) {
      angle_of_var[v] = ctx.vars()[v].index;
    } else {
      var_sym[v] = GiNaC::realsymbol("v" + std::to_string(v));
      syms.push_back({var_sym[v], plain.Var(static_cast<int>(v))});
    }
  }
  det_c.assign(static_cast<std::size_t>(s), 0);
  try {
    for (const Factor& f : m.determinant.factors) AddAtom(f.expr, f.exponent);
    if (m.determinant_expr >= 0 && ShapeDep(m.determinant_expr)) det_rv = Convert(m.determinant_expr);
  } catch (const OverBudget&) {
    det_rv.reset();
  }
}

ex ReadableForms::Impl::Normal(const ex& e) {
  const ex q = GiNaC::normal(e).numer_denom();
  const ex nd = GiNaC::lst{q.op(0).expand(), q.op(1).expand()};
  const std::size_t n = Terms(nd.op(0)), d = Terms(nd.op(1));
  work += 1 + n + d;
  if (n > kMaxTerms || d > kMaxDenominatorTerms || work > kMaxWork) throw OverBudget();
  return nd.op(0) / nd.op(1);
}

// Adds the factor with IR `e` (exponent `det_exp` in the determinant, 0 otherwise) to the atoms.
void ReadableForms::Impl::AddAtom(Expr e, int det_exp) {
  if (!ShapeDep(e)) return;
  std::optional<RV> rv = Convert(e);
  if (!rv) return;
  const ex r = Normal(rv->r);
  const ex num = r.numer().expand();
  ex den = r.denom().expand();
  for (int j = 0; j < s; ++j) {  // (1 + t^2)^-1 = cos(r_j / 2)^2
    ex q;
    while (den.has(t[static_cast<std::size_t>(j)]) && GiNaC::divide(den, HalfTangentPower(j, 1).expand(), q)) {
      rv->c[static_cast<std::size_t>(j)] += 2;
      den = q.expand();
    }
  }
  if (HasAngle(den)) return;
  if (!HasAngle(num)) {  // a power of cos(r_j / 2)
    int nonzero = 0, j = -1;
    for (int a = 0; a < s; ++a) {
      if (rv->c[static_cast<std::size_t>(a)] != 0) {
        ++nonzero;
        j = a;
      }
    }
    if (nonzero == 1 && rv->c[static_cast<std::size_t>(j)] == 1) det_c[static_cast<std::size_t>(j)] += det_exp;
    return;
  }
  const std::vector<int> deg = Degrees(num);
  if (deg != rv->c) return;  // not a homogenised polynomial
  for (PolyAtom& a : atoms) {
    ex q;
    if (GiNaC::divide(num, a.poly, q) && !HasAngle(q) && GiNaC::divide(a.poly, num, q)) {
      a.det_exp += det_exp;
      return;
    }
  }
  atoms.push_back({num, deg, AtomForm(num, den, deg, plain.Of(e)), 1 / den, det_exp});
}

// A factor's printed form, num / den * prod_j cos(r_j / 2)^deg[j]: in the full angles where its
// degree is even in every half angle (m l^2 cos^2 phi + J sin^2 phi, not a quartic in phi / 2),
// else (or beyond the ring's budget) `half_angles`.
FormPtr ReadableForms::Impl::AtomForm(const ex& num, const ex& den, const std::vector<int>& deg, FormPtr half_angles) {
  for (int d : deg) {
    if (d % 2 != 0) return half_angles;
  }
  try {
    std::size_t terms = 0;
    return FullAngles(num, den, deg, &terms);
  } catch (const OverBudget&) {
    return half_angles;
  }
}

// A factor found by factor(): printed as its homogenised half-angle polynomial (in the full angles
// where it can be).
void ReadableForms::Impl::AddFoundAtom(const ex& poly) {
  const std::vector<int> deg = Degrees(poly);
  std::map<std::vector<int>, ex> terms;  // exponents of t -> coefficient
  const ex p = poly.expand();
  for (const ex& term : is_a<GiNaC::add>(p) ? p : ex(GiNaC::lst{p})) {
    std::vector<int> e = Degrees(term);
    ex c = term;
    for (int j = 0; j < s; ++j) {
      if (e[static_cast<std::size_t>(j)]) c = c.coeff(t[static_cast<std::size_t>(j)], e[static_cast<std::size_t>(j)]);
    }
    terms[e] += c;
  }
  const Context& ctx = *m.ctx;
  std::vector<FormPtr> parts;
  for (auto it = terms.rbegin(); it != terms.rend(); ++it) {
    std::vector<FormPtr> f{PolyForm(it->second)};
    for (int j = 0; j < s; ++j) {
      const int a = it->first[static_cast<std::size_t>(j)], d = deg[static_cast<std::size_t>(j)];
      f.push_back(Power(plain.Of(ctx.angle(j).sin_half), a));
      f.push_back(Power(plain.Of(ctx.angle(j).cos_half), d - a));
    }
    parts.push_back(Product(std::move(f)));
  }
  atoms.push_back({p, deg, AtomForm(p, 1, deg, Sum(std::move(parts))), 1, 0});
}

RV ReadableForms::Impl::Times(const RV& a, const RV& b) {
  RV r{a.r * b.r, a.c};
  for (int j = 0; j < s; ++j) r.c[static_cast<std::size_t>(j)] += b.c[static_cast<std::size_t>(j)];
  return r;
}

std::optional<Readable> ReadableForms::Impl::Of(const std::vector<Expr>& entries, const std::vector<Factor>& guard,
                                                bool allow_det) {
  work = 0;
  try {
    return Run(entries, guard, allow_det);
  } catch (const OverBudget&) {
    return std::nullopt;
  }
}

std::optional<Readable> ReadableForms::Impl::Run(const std::vector<Expr>& entries, const std::vector<Factor>& guard,
                                                 bool allow_det) {
  if (g.Reachable(entries, kMaxNodes).size() > kMaxNodes) return std::nullopt;
  for (const Factor& f : guard) AddAtom(f.expr, 0);
  struct Entry {
    RV value;
    std::vector<int> a;  // power of each atom in the denominator
    std::vector<int> h;  // power of cos(r_j / 2) in the denominator
    bool zero = false;
  };
  std::vector<Entry> es;
  for (Expr e : entries) {
    std::optional<RV> rv = Convert(e);
    if (!rv) return std::nullopt;
    Entry en{*rv, {}, std::vector<int>(static_cast<std::size_t>(s), 0)};
    const ex r = Normal(rv->r);
    if (r.is_zero()) {
      en.zero = true;
      es.push_back(en);
      continue;
    }
    const ex num = r.numer().expand();
    ex den = r.denom().expand();
    std::vector<int> b(static_cast<std::size_t>(s), 0);
    for (int pass = 0; pass < 2; ++pass) {
      en.a.resize(atoms.size(), 0);
      for (std::size_t k = 0; k < atoms.size(); ++k) {
        ex q;
        while (HasAngle(den) && GiNaC::divide(den, atoms[k].poly, q)) {
          ++en.a[k];
          den = q.expand();
        }
      }
      for (int j = 0; j < s; ++j) {
        ex q;
        while (den.has(t[static_cast<std::size_t>(j)]) && GiNaC::divide(den, HalfTangentPower(j, 1).expand(), q)) {
          ++b[static_cast<std::size_t>(j)];
          den = q.expand();
        }
      }
      if (!HasAngle(den)) break;
      if (pass == 1 || Terms(den) > 200) return std::nullopt;
      const ex f = GiNaC::factor(den);
      for (const ex& x : is_a<GiNaC::mul>(f) ? f : ex(GiNaC::lst{f})) {
        const ex base = is_a<GiNaC::power>(x) ? x.op(0) : x;
        if (HasAngle(base)) AddFoundAtom(base);
      }
    }
    for (int j = 0; j < s; ++j) {
      const auto J = static_cast<std::size_t>(j);
      int G = rv->c[J] + 2 * b[J];
      for (std::size_t k = 0; k < atoms.size(); ++k) G += en.a[k] * atoms[k].deg[J];
      en.h[J] = std::max(0, num.degree(t[J]) - G);
    }
    es.push_back(en);
  }
  // Delta: the largest powers.
  std::vector<int> A(atoms.size(), 0), H(static_cast<std::size_t>(s), 0);
  for (const Entry& en : es) {
    for (std::size_t k = 0; k < en.a.size(); ++k) A[k] = std::max(A[k], en.a[k]);
    for (int j = 0; j < s; ++j)
      H[static_cast<std::size_t>(j)] = std::max(H[static_cast<std::size_t>(j)], en.h[static_cast<std::size_t>(j)]);
  }
  // Is it a power of the determinant?
  int det_power = 0;
  if (allow_det && det_rv && entries.size() > 1) {
    int p = -1;
    bool ok = true;
    const auto check = [&](int have, int det_exp) {
      if (det_exp == 0) {
        ok = ok && have == 0;
      } else if (have % det_exp != 0) {
        ok = false;
      } else if (p < 0) {
        p = have / det_exp;
      } else {
        ok = ok && p == have / det_exp;
      }
    };
    for (std::size_t k = 0; k < atoms.size(); ++k) check(A[k], atoms[k].det_exp);
    for (int j = 0; j < s; ++j) check(H[static_cast<std::size_t>(j)], det_c[static_cast<std::size_t>(j)]);
    if (ok && p > 0) det_power = p;
  }
  if (!det_power) FixParity(&A, &H);
  Readable out;
  out.det_power = det_power;
  RV delta{1, std::vector<int>(static_cast<std::size_t>(s), 0)};
  const Context& ctx = *m.ctx;
  if (det_power) {
    delta = *det_rv;
    delta.r = GiNaC::pow(delta.r, det_power);
    for (int& c : delta.c) c *= det_power;
    const std::string det_twin = Twin(plain.Of(m.determinant_expr));
    out.denominator = det_power == 1 ? Atom(det_name, det_twin)
                                     : Atom("(" + det_name + ")^{" + std::to_string(det_power) + "}",
                                            "(" + det_twin + "^" + std::to_string(det_power) + ")");
  } else {
    std::vector<FormPtr> fs;
    for (std::size_t k = 0; k < atoms.size(); ++k) {
      if (!A[k]) continue;
      delta.r *= GiNaC::pow(atoms[k].kappa * atoms[k].poly, A[k]);
      for (int j = 0; j < s; ++j)
        delta.c[static_cast<std::size_t>(j)] += A[k] * atoms[k].deg[static_cast<std::size_t>(j)];
      fs.push_back(Power(atoms[k].form, A[k]));
    }
    for (int j = 0; j < s; ++j) {
      const int hj = H[static_cast<std::size_t>(j)];
      if (!hj) continue;
      delta.c[static_cast<std::size_t>(j)] += hj;
      fs.push_back(Power(plain.Of(ctx.angle(j).cos_half), hj));
    }
    if (!fs.empty()) out.denominator = Product(std::move(fs));
  }
  for (const Entry& en : es) {
    if (en.zero) {
      out.numerators.push_back(Number(0));
      continue;
    }
    const RV nv = Times(en.value, delta);
    const ex r = Normal(nv.r);
    const ex num = r.numer().expand();
    ex den = r.denom().expand();
    std::vector<int> T = nv.c;
    for (int j = 0; j < s; ++j) {
      ex q;
      while (den.has(t[static_cast<std::size_t>(j)]) && GiNaC::divide(den, HalfTangentPower(j, 1).expand(), q)) {
        T[static_cast<std::size_t>(j)] += 2;
        den = q.expand();
      }
    }
    if (HasAngle(den)) return std::nullopt;  // Delta does not cover a denominator
    out.numerators.push_back(FullAngles(num, den, T, &out.terms));
  }
  return out;
}

// Makes Delta even in every half angle with the fewest extra factors (atoms first, then
// cos(r_j / 2) for what is left), so that every numerator is a polynomial in full angles.
void ReadableForms::Impl::FixParity(std::vector<int>* A, std::vector<int>* H) {
  std::vector<int> parity(static_cast<std::size_t>(s), 0);
  for (int j = 0; j < s; ++j) {
    const auto J = static_cast<std::size_t>(j);
    int d = (*H)[J];
    for (std::size_t k = 0; k < atoms.size(); ++k) d += (*A)[k] * atoms[k].deg[J];
    parity[J] = d % 2;
  }
  const std::size_t n = std::min<std::size_t>(atoms.size(), 12);
  int best_cost = 1 << 30;
  unsigned best = 0;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    if (__builtin_popcount(mask) > 3) continue;
    std::vector<int> p = parity;
    for (std::size_t k = 0; k < n; ++k) {
      if (mask & (1u << k)) {
        for (int j = 0; j < s; ++j) p[static_cast<std::size_t>(j)] ^= atoms[k].deg[static_cast<std::size_t>(j)] % 2;
      }
    }
    int cost = __builtin_popcount(mask);
    for (int x : p) cost += x;
    if (cost < best_cost) {
      best_cost = cost;
      best = mask;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (best & (1u << k)) {
      ++(*A)[k];
      for (int j = 0; j < s; ++j) parity[static_cast<std::size_t>(j)] ^= atoms[k].deg[static_cast<std::size_t>(j)] % 2;
    }
  }
  for (int j = 0; j < s; ++j) (*H)[static_cast<std::size_t>(j)] += parity[static_cast<std::size_t>(j)];
}

FormPtr Readable::Entry(std::size_t i) const {
  return denominator ? Product({Fraction(Number(1), denominator), numerators[i]}) : numerators[i];
}

ReadableForms::ReadableForms(const DerivedModel& model, IrForms& plain, std::string det_name)
    : impl_(std::make_unique<Impl>(model, plain, std::move(det_name))) {}

ReadableForms::~ReadableForms() = default;

std::optional<Readable> ReadableForms::Of(const std::vector<ir::Expr>& entries, const std::vector<Factor>& guard,
                                          bool allow_det) {
  return impl_->Of(entries, guard, allow_det);
}

const std::string& ReadableForms::det_name() const { return impl_->det_name; }

}  // namespace locogen::gen::latex
