// The numerators of the readable forms (readable_internal.h) as trigonometric polynomials: a
// polynomial in the half-angle sines and cosines expanded in e^{i r_j} and read off as sums of
// cos(k . r) and sin(k . r) per monomial of the other symbols, and their forms: parameter
// monomials sharing one trigonometric polynomial (up to a factor) collected into one group.
#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "readable_internal.h"

namespace locogen::gen::latex {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;
using readable_internal::Content;
using readable_internal::kMaxFourier;
using readable_internal::Monomial;
using readable_internal::MonomialOrder;
using readable_internal::OverBudget;
using readable_internal::TrigKey;
using readable_internal::TrigPoly;

namespace readable_internal {

numeric Content(const std::vector<numeric>& cs) {  // sign of the first, gcd / lcm
  numeric num = 0, den = 1;
  for (const numeric& c : cs) {
    num = GiNaC::gcd(num, c.numer());
    den = GiNaC::lcm(den, c.denom());
  }
  if (num.is_zero()) return 1;
  const numeric r = GiNaC::abs(num) / den;
  return cs.front().is_negative() ? -r : r;
}

}  // namespace readable_internal

namespace {

// The common monomial (least exponents) of some monomials.
Monomial Gcd(const std::vector<Monomial>& ms) {
  Monomial g = ms.front();
  for (const Monomial& m : ms) {
    for (std::size_t i = 0; i < g.size(); ++i) g[i] = std::min(g[i], i < m.size() ? m[i] : 0);
  }
  return g;
}

Monomial Divide(Monomial a, const Monomial& b) {
  for (std::size_t i = 0; i < b.size(); ++i) a[i] -= b[i];
  return a;
}

}  // namespace

// sin(u)^2 = 1 - cos(u)^2 for the opaque sines and cosines of one argument u (a parameter angle).
ex ReadableForms::Impl::Reduce(const ex& e) {
  ex x = e;
  for (const auto& [arg, sc] : trig_pairs) {
    if (sc.first.is_zero() || sc.second.is_zero()) continue;
    x = x.subs(GiNaC::pow(sc.first, 2) == 1 - GiNaC::pow(sc.second, 2), GiNaC::subs_options::algebraic).expand();
  }
  return x;
}

// A polynomial in the non-angle symbols as a form, monomials in MonomialOrder.
std::map<Monomial, numeric, MonomialOrder> ReadableForms::Impl::Monomials(const ex& poly) {
  std::map<Monomial, numeric, MonomialOrder> out;
  const ex p = poly.expand();
  if (p.is_zero()) return out;
  for (const ex& term : is_a<GiNaC::add>(p) ? p : ex(GiNaC::lst{p})) {
    Monomial mono;
    ex c = term;
    for (const Sym& y : syms) {
      const int d = term.degree(y.sym);
      mono.push_back(d);
      if (d) c = c.coeff(y.sym, d);
    }
    if (!is_a<numeric>(c)) throw std::logic_error("readable form: a coefficient is not a polynomial");
    out[mono] += ex_to<numeric>(c);
  }
  for (auto it = out.begin(); it != out.end();) it = it->second.is_zero() ? out.erase(it) : std::next(it);
  return out;
}

FormPtr ReadableForms::Impl::MonomialForm(const Monomial& mono) {
  std::vector<FormPtr> f;
  for (std::size_t i = 0; i < mono.size(); ++i) {
    if (mono[i]) f.push_back(Power(syms[i].form, mono[i]));
  }
  return Product(std::move(f));
}

FormPtr ReadableForms::Impl::PolyForm(const ex& poly) {
  std::vector<FormPtr> terms;
  for (const auto& [mono, c] : Monomials(poly)) terms.push_back(Product({Number(c), MonomialForm(mono)}));
  return Sum(std::move(terms));
}

const std::map<int, numeric>& ReadableForms::Impl::FourierOf(int a,
                                                             int b) {  // s^a c^b = sum_k coef_k e^{i k r}, a + b even
  auto it = fourier_cache.find({a, b});
  if (it != fourier_cache.end()) return it->second;
  const GiNaC::symbol w("w");
  const ex x = (GiNaC::pow((w - 1 / w) / (2 * GiNaC::I), a) * GiNaC::pow((w + 1 / w) / 2, b)).expand();
  std::map<int, numeric> out;
  for (int k = -(a + b); k <= a + b; k += 2) {
    const ex c = x.coeff(w, k);
    if (!c.is_zero()) out[k / 2] = ex_to<numeric>(c);
  }
  return fourier_cache[{a, b}] = out;
}

// A numerator, polynomial in s_j, c_j (even degree in each angle), as trig polynomials per
// monomial of the other symbols.
std::map<Monomial, TrigPoly, MonomialOrder> ReadableForms::Impl::Fourier(const ex& nsc) {
  // Collect the monomials in (s, c) first: coefficient polynomials in the other symbols.
  std::map<std::vector<int>, ex> by_angles;  // (a_0, b_0, a_1, b_1, ...) -> coefficient
  const ex p = nsc.expand();
  for (const ex& term : is_a<GiNaC::add>(p) ? p : ex(GiNaC::lst{p})) {
    std::vector<int> key;
    ex c = term;
    for (int j = 0; j < s; ++j) {
      const auto J = static_cast<std::size_t>(j);
      const int a = term.degree(sv[J]), b = term.degree(cv[J]);
      if (term.ldegree(cv[J]) < 0 || (a + b) % 2 != 0) throw std::logic_error("readable form: odd half-angle degree");
      key.push_back(a);
      key.push_back(b);
      if (a) c = c.coeff(sv[J], a);
      if (b) c = c.coeff(cv[J], b);
    }
    by_angles[key] += c;
  }
  // Laurent coefficients in e^{i r_j}: complex numbers times coefficient polynomials.
  std::map<std::vector<int>, std::pair<ex, ex>> acc;  // k -> (real, imaginary) coefficient
  for (const auto& [key, c] : by_angles) {
    std::vector<std::pair<std::vector<int>, numeric>> combos{{{}, numeric(1)}};
    for (int j = 0; j < s; ++j) {
      const auto& f = FourierOf(key[2 * static_cast<std::size_t>(j)], key[2 * static_cast<std::size_t>(j) + 1]);
      std::vector<std::pair<std::vector<int>, numeric>> next;
      for (const auto& [k, v] : combos) {
        for (const auto& [kj, vj] : f) {
          std::vector<int> k2 = k;
          k2.push_back(kj);
          next.push_back({k2, v * vj});
        }
      }
      combos = std::move(next);
      if (combos.size() * by_angles.size() > 50 * kMaxFourier) throw OverBudget();
    }
    for (const auto& [k, v] : combos) {
      auto& slot = acc[k];
      slot.first += c * v.real();
      slot.second += c * v.imag();
    }
  }
  if (acc.size() > kMaxFourier) throw OverBudget();
  std::map<Monomial, TrigPoly, MonomialOrder> out;
  for (const auto& [k, v] : acc) {
    int lead = 0;
    for (int x : k) {
      if (x != 0) {
        lead = x;
        break;
      }
    }
    if (lead < 0) continue;  // the conjugate of a term with lead > 0
    std::vector<std::pair<TrigKey, ex>> parts;
    if (lead == 0) {
      parts.push_back({{k, 0}, v.first});
    } else {
      parts.push_back({{k, 1}, 2 * v.first});
      parts.push_back({{k, 2}, -2 * v.second});
    }
    for (const auto& [key, c] : parts) {
      for (const auto& [mono, q] : Monomials(Reduce(c))) out[mono][key] += q;
    }
  }
  for (auto& [mono, tp] : out) {
    for (auto it = tp.begin(); it != tp.end();) it = it->second.is_zero() ? tp.erase(it) : std::next(it);
  }
  for (auto it = out.begin(); it != out.end();) it = it->second.empty() ? out.erase(it) : std::next(it);
  return out;
}

FormPtr ReadableForms::Impl::TrigForm(const TrigKey& key) {
  if (key.kind == 0) return Number(1);
  const Context& ctx = *m.ctx;
  std::vector<FormPtr> arg;
  for (int j = 0; j < s; ++j) {
    const int kj = key.k[static_cast<std::size_t>(j)];
    if (kj) arg.push_back(Product({Number(kj), plain.Var(ctx.ShapeVar(j))}));
  }
  const bool cosine = key.kind == 1 || key.kind == 3;
  FormPtr f = cosine ? Call("\\cos", "cos", Sum(std::move(arg))) : Call("\\sin", "sin", Sum(std::move(arg)));
  return key.kind >= 3 ? Power(std::move(f), 2) : f;
}

namespace {

// A trigonometric polynomial c (1 + cos 2u) or c (1 - cos 2u) (u = k . r / 2 with integer k / 2)
// as 2 c cos^2 u or 2 c sin^2 u: the square and its coefficient 2 c; nullopt otherwise.
std::optional<std::pair<TrigKey, numeric>> Square(const TrigPoly& tp) {
  if (tp.size() != 2) return std::nullopt;
  const auto& [k0, c0] = *tp.begin();
  const auto& [k1, c1] = *std::next(tp.begin());
  if (k0.kind != 0 || k1.kind != 1 || (c1 != c0 && c1 != -c0)) return std::nullopt;
  TrigKey half{k1.k, c1 == c0 ? 3 : 4};
  for (int& x : half.k) {
    if (x % 2 != 0) return std::nullopt;
    x /= 2;
  }
  return std::pair{half, 2 * c0};
}

}  // namespace

FormPtr ReadableForms::Impl::TrigPolyForm(const TrigPoly& tp) {
  std::vector<FormPtr> terms;
  for (const auto& [key, c] : tp) terms.push_back(Product({Number(c), TrigForm(key)}));
  return Sum(std::move(terms));
}

// content * monomial * sum over groups of parameter monomials sharing one trigonometric
// polynomial (up to a factor), each group as content * monomial * polynomial * trig polynomial;
// over `den` (a shape-free polynomial form) if given.
FormPtr ReadableForms::Impl::Collected(std::map<Monomial, TrigPoly, MonomialOrder> f, const FormPtr& den,
                                       std::size_t* terms) {
  for (auto& [mono, tp] : f) {
    if (const auto sq = Square(tp)) tp = {{sq->first, sq->second}};
  }
  std::vector<Monomial> monos;
  std::vector<numeric> cs;
  for (const auto& [mono, tp] : f) {
    monos.push_back(mono);
    for (const auto& [k, c] : tp) cs.push_back(c);
    *terms += tp.size();
  }
  const Monomial common = Gcd(monos);
  const numeric content = Content(cs);
  struct Group {
    TrigPoly trig;  // content 1, first coefficient positive
    std::map<Monomial, numeric, MonomialOrder> params;
  };
  std::vector<Group> groups;
  std::map<TrigPoly, std::size_t> index;
  for (const auto& [mono, tp] : f) {
    std::vector<numeric> ts;
    for (const auto& [k, c] : tp) ts.push_back(c);
    const numeric tc = Content(ts);
    TrigPoly normal;
    for (const auto& [k, c] : tp) normal[k] = c / tc;
    auto [it, fresh] = index.emplace(normal, groups.size());
    if (fresh) groups.push_back({normal, {}});
    groups[it->second].params[Divide(mono, common)] += tc / content;
  }
  std::vector<FormPtr> out;
  for (const Group& gr : groups) {
    std::vector<Monomial> pm;
    std::vector<numeric> pc;
    for (const auto& [mono, c] : gr.params) {
      pm.push_back(mono);
      pc.push_back(c);
    }
    const Monomial gm = Gcd(pm);
    const numeric gc = Content(pc);
    std::vector<FormPtr> ps;
    for (const auto& [mono, c] : gr.params) ps.push_back(Product({Number(c / gc), MonomialForm(Divide(mono, gm))}));
    out.push_back(Product({Number(gc), MonomialForm(gm), Sum(std::move(ps)), TrigPolyForm(gr.trig)}));
  }
  const FormPtr body = Sum(std::move(out));
  if (den) {
    const FormPtr head =
        Fraction(Product({Number(content.numer()), MonomialForm(common)}), Product({Number(content.denom()), den}));
    return Product({head, body});
  }
  return Product({Number(content), MonomialForm(common), body});
}

FormPtr ReadableForms::Impl::FullAngles(const ex& num, const ex& den, const std::vector<int>& T, std::size_t* terms) {
  // num(t -> s / c) * prod c^T: a polynomial in s, c of even degree in each angle.
  GiNaC::exmap to_sc;
  ex scale = 1;
  for (int j = 0; j < s; ++j) {
    const auto J = static_cast<std::size_t>(j);
    to_sc[t[J]] = sv[J] / cv[J];
    scale *= GiNaC::pow(cv[J], T[J]);
  }
  const ex nsc = (num.subs(to_sc) * scale).expand();
  std::map<Monomial, TrigPoly, MonomialOrder> f = Fourier(nsc);
  // The shape-free denominator: its numeric content goes into the coefficients.
  const std::map<Monomial, numeric, MonomialOrder> dm = Monomials(den);
  std::vector<numeric> dcs;
  for (const auto& [mono, c] : dm) dcs.push_back(c);
  const numeric dc = dcs.empty() ? numeric(1) : Content(dcs);
  for (auto& [mono, tp] : f) {
    for (auto& [k, c] : tp) c = c / dc;
  }
  const bool has_den = !(dm.size() == 1 && dm.begin()->first == Monomial(syms.size(), 0));
  return f.empty() ? Number(0) : Collected(std::move(f), has_den ? PolyForm(den / dc) : nullptr, terms);
}

}  // namespace locogen::gen::latex
