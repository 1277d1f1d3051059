#include "locogen/symbolic/context.h"

#include <algorithm>
#include <stdexcept>

namespace locogen::gen {
namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

ir::Expr Half(ir::Graph& g, ir::Expr angle) { return g.Mul(g.Const(GiNaC::numeric(1, 2)), angle); }

// (c, s) of an angle sum: (c1, s1) * (c2, s2) as unit complex numbers.
std::pair<ex, ex> Rotate(const std::pair<ex, ex>& a, const std::pair<ex, ex>& b) {
  return {a.first * b.first - a.second * b.second, a.first * b.second + a.second * b.first};
}

}  // namespace

Context::Context(const ModelSpec& spec) : spec_(spec), momentum_dim_(std::max(0, 3 - spec.num_constraint_rows())) {
  const int s = spec.shape_dim();
  vars_.push_back({VarKind::kTheta, 0, "theta", "\\theta"});
  for (int j = 0; j < s; ++j) {
    const ShapeVariable& v = spec.shape[static_cast<std::size_t>(j)];
    vars_.push_back({VarKind::kShape, j, v.name, v.latex});
  }
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const Parameter& p = spec.parameters[k];
    vars_.push_back({VarKind::kParam, static_cast<int>(k), p.name, p.latex});
  }
  for (int j = 0; j < s; ++j) {
    const ShapeVariable& v = spec.shape[static_cast<std::size_t>(j)];
    vars_.push_back({VarKind::kShapeVelocity, j, v.name + "_dot", "\\dot{" + v.latex + "}"});
  }
  for (int j = 0; j < s; ++j) {
    const ShapeVariable& v = spec.shape[static_cast<std::size_t>(j)];
    vars_.push_back({VarKind::kShapeAcceleration, j, v.name + "_ddot", "\\ddot{" + v.latex + "}"});
  }
  for (int j = 0; j < s; ++j) {
    vars_.push_back({VarKind::kTorque, j, "tau" + std::to_string(j + 1), "\\tau_{" + std::to_string(j + 1) + "}"});
  }
  for (int i = 0; i < momentum_dim_; ++i) {
    vars_.push_back({VarKind::kMomentum, i, "p" + std::to_string(i + 1), "p_{" + std::to_string(i + 1) + "}"});
  }

  for (int j = 0; j < s; ++j) {
    Angle a;
    a.name = spec.shape[static_cast<std::size_t>(j)].name;
    a.t = GiNaC::symbol("t_" + a.name);
    a.shape_index = j;
    a.value = graph_.Var(ShapeVar(j));
    a.sin_half = graph_.Sin(Half(graph_, a.value));
    a.cos_half = graph_.Cos(Half(graph_, a.value));
    ring_index_[a.t] = static_cast<int>(ring_.size());
    ring_.push_back({RingVar::kHalfTangent, a.t, j, -1, false});
    angles_.push_back(std::move(a));
  }
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const Parameter& p = spec.parameters[k];
    ring_index_[p.symbol] = static_cast<int>(ring_.size());
    ring_.push_back(
        {RingVar::kParam, p.symbol, -1, graph_.Var(ParamVar(static_cast<int>(k))), p.domain == ParamDomain::kPositive});
  }
}

std::vector<double> Context::SampleVars(std::mt19937& rng) const {
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::vector<double> vars(vars_.size(), 0.0);
  for (std::size_t v = 0; v < vars.size(); ++v) {
    const VarInfo& info = vars_[v];
    if (info.kind == VarKind::kShape) vars[v] = angle(rng);
    if (info.kind == VarKind::kParam) vars[v] = spec_.parameters[static_cast<std::size_t>(info.index)].default_value;
  }
  return vars;
}

int Context::ShapeVelocityVar(int j) const { return shape_dim() + 1 + static_cast<int>(spec_.parameters.size()) + j; }
int Context::ShapeAccelerationVar(int j) const { return ShapeVelocityVar(0) + shape_dim() + j; }
int Context::TorqueVar(int j) const { return ShapeAccelerationVar(0) + shape_dim() + j; }
int Context::MomentumVar(int i) const { return TorqueVar(0) + shape_dim() + i; }

const GiNaC::ex& Context::Param(int k) const { return spec_.parameters[static_cast<std::size_t>(k)].symbol; }

const GiNaC::ex& Context::ShapeSymbol(int j) const { return spec_.shape[static_cast<std::size_t>(j)].symbol; }

int Context::RingIndex(const ex& symbol) const {
  auto it = ring_index_.find(symbol);
  return it == ring_index_.end() ? -1 : it->second;
}

std::vector<ex> Context::HalfTangentFactors() const {
  std::vector<ex> out;
  for (const Angle& a : angles_) out.push_back(1 + a.t * a.t);
  return out;
}

std::pair<ex, ex> Context::ParamAngleCosSin(const ex& definition) {
  ex base = definition;
  long k = 1;
  if (is_a<GiNaC::mul>(definition)) {
    for (const ex& c : definition) {
      if (is_a<GiNaC::numeric>(c) && ex_to<GiNaC::numeric>(c).is_integer()) {
        k = ex_to<GiNaC::numeric>(c).to_long();
        base = definition / c;
      }
    }
  }
  auto it = trig_pairs_.find(base);
  if (it == trig_pairs_.end()) {
    it = trig_pairs_.emplace(base, std::make_pair(ToRing(GiNaC::cos(base)), ToRing(GiNaC::sin(base)))).first;
  }
  const auto [c, s] = it->second;
  std::pair<ex, ex> rot{1, 0};
  const std::pair<ex, ex> unit{c, k >= 0 ? s : -s};
  for (long i = 0; i < std::abs(k); ++i) rot = Rotate(rot, unit);
  return {ReduceTrig(GiNaC::expand(rot.first)), ReduceTrig(GiNaC::expand(rot.second))};
}

ex Context::ReduceTrig(const ex& polynomial) const {
  ex p = GiNaC::expand(polynomial);
  for (const auto& [base, cs] : trig_pairs_) {
    const ex& c = cs.first;
    const ex& s = cs.second;
    const int d = p.degree(s);
    if (d < 2) continue;
    ex reduced = 0;
    for (int k = 0; k <= d; ++k) {
      reduced += p.coeff(s, k) * GiNaC::pow(s, k % 2) * GiNaC::pow(1 - c * c, k / 2);
    }
    p = GiNaC::expand(reduced);
  }
  return p;
}

ex Context::Sin(int a) const {
  const ex& t = angle(a).t;
  return 2 * t / (1 + t * t);
}

ex Context::Cos(int a) const {
  const ex& t = angle(a).t;
  return (1 - t * t) / (1 + t * t);
}

ex Context::DiffShape(const ex& e, int j) const {
  const GiNaC::symbol& t = angle(ShapeAngle(j)).t;
  return GiNaC::normal((1 + t * t) / 2 * e.diff(t));
}

ex Context::ToRing(const ex& e) {
  if (is_a<GiNaC::numeric>(e)) {
    if (!ex_to<GiNaC::numeric>(e).is_rational()) {
      throw std::logic_error("Context::ToRing: inexact number in a spec expression");
    }
    return e;
  }
  if (is_a<GiNaC::symbol>(e)) {
    if (RingIndex(e) < 0) throw std::logic_error("Context::ToRing: unknown symbol");
    return e;
  }
  if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
    GiNaC::exvector ops;
    for (const ex& op : e) ops.push_back(ToRing(op));
    return is_a<GiNaC::add>(e) ? ex(GiNaC::add(ops)) : ex(GiNaC::mul(ops));
  }
  if (is_a<GiNaC::power>(e) && is_a<GiNaC::numeric>(e.op(1)) && ex_to<GiNaC::numeric>(e.op(1)).is_integer()) {
    return GiNaC::pow(ToRing(e.op(0)), e.op(1));
  }
  // Anything else (sqrt, sin, pi, ...) becomes a derived ring variable.
  auto it = derived_.find(e);
  if (it != derived_.end()) return it->second;
  GiNaC::realsymbol sym("_derived" + std::to_string(derived_.size()));
  ring_index_[sym] = static_cast<int>(ring_.size());
  ring_.push_back({RingVar::kDerived, sym, -1, ParamExprToIR(e), false});
  derived_[e] = sym;
  return sym;
}

ir::Expr Context::ParamExprToIR(const ex& e) {
  ir::Graph& g = graph_;
  if (is_a<GiNaC::numeric>(e)) return g.Const(ex_to<GiNaC::numeric>(e));
  if (is_a<GiNaC::constant>(e)) {
    if (e.is_equal(GiNaC::Pi)) return g.Pi();
    throw std::logic_error("Context::ParamExprToIR: unsupported constant");
  }
  if (is_a<GiNaC::symbol>(e)) {
    const int r = RingIndex(e);
    if (r < 0 || ring_[static_cast<std::size_t>(r)].kind == RingVar::kHalfTangent) {
      throw std::logic_error("Context::ParamExprToIR: not a parameter");
    }
    return ring_[static_cast<std::size_t>(r)].value;
  }
  if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
    std::vector<ir::Expr> ops;
    for (const ex& op : e) ops.push_back(ParamExprToIR(op));
    return is_a<GiNaC::add>(e) ? g.Add(std::move(ops)) : g.Mul(std::move(ops));
  }
  if (is_a<GiNaC::power>(e)) {
    if (!is_a<GiNaC::numeric>(e.op(1)) || !ex_to<GiNaC::numeric>(e.op(1)).is_rational()) {
      throw std::logic_error("Context::ParamExprToIR: non-rational exponent");
    }
    return g.Pow(ParamExprToIR(e.op(0)), ex_to<GiNaC::numeric>(e.op(1)));
  }
  if (is_a<GiNaC::function>(e)) {
    const std::string name = ex_to<GiNaC::function>(e).get_name();
    const ir::Expr arg = ParamExprToIR(e.op(0));
    if (name == "sin") return g.Call(ir::Op::kSin, arg);
    if (name == "cos") return g.Call(ir::Op::kCos, arg);
    if (name == "tan") return g.Call(ir::Op::kTan, arg);
    if (name == "exp") return g.Call(ir::Op::kExp, arg);
    if (name == "log") return g.Call(ir::Op::kLog, arg);
    if (name == "abs") return g.Call(ir::Op::kAbs, arg);
    throw std::logic_error("Context::ParamExprToIR: unsupported function " + name);
  }
  throw std::logic_error("Context::ParamExprToIR: unsupported expression");
}

std::map<std::string, ex> Context::SpecSymbols(bool with_shape) const {
  std::map<std::string, ex> table;
  for (const Parameter& p : spec_.parameters) table[p.name] = p.symbol;
  if (with_shape) {
    for (const ShapeVariable& v : spec_.shape) table[v.name] = v.symbol;
  }
  return table;
}

ex Context::ShapeExprToRing(const ex& e, const SourceLoc& loc) {
  auto has_shape = [this](const ex& x) {
    for (int j = 0; j < shape_dim(); ++j) {
      if (x.has(ShapeSymbol(j))) return true;
    }
    return false;
  };
  if (!has_shape(e)) return ToRing(e);
  if (is_a<GiNaC::symbol>(e)) {
    throw SpecError(
        loc, "shape variable '" + ex_to<GiNaC::symbol>(e).get_name() + "' may appear only inside sin() or cos()");
  }
  if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
    GiNaC::exvector ops;
    for (const ex& op : e) ops.push_back(ShapeExprToRing(op, loc));
    return is_a<GiNaC::add>(e) ? ex(GiNaC::add(ops)) : ex(GiNaC::mul(ops));
  }
  if (is_a<GiNaC::power>(e) && is_a<GiNaC::numeric>(e.op(1)) && ex_to<GiNaC::numeric>(e.op(1)).is_integer()) {
    return GiNaC::pow(ShapeExprToRing(e.op(0), loc), e.op(1));
  }
  if (is_a<GiNaC::function>(e)) {
    const std::string name = ex_to<GiNaC::function>(e).get_name();
    if (name == "sin" || name == "cos") {
      ex arg = GiNaC::expand(e.op(0));
      std::pair<ex, ex> rot{1, 0};
      for (int j = 0; j < shape_dim(); ++j) {
        const ex n = arg.coeff(ShapeSymbol(j), 1);
        if (!is_a<GiNaC::numeric>(n) || !ex_to<GiNaC::numeric>(n).is_integer()) {
          throw SpecError(loc, "the argument of " + name +
                                   "() must be an integer combination of shape variables "
                                   "plus a parameter expression");
        }
        arg -= n * ShapeSymbol(j);
        const int k = ex_to<GiNaC::numeric>(n).to_int();
        const std::pair<ex, ex> unit{Cos(ShapeAngle(j)), k >= 0 ? Sin(ShapeAngle(j)) : -Sin(ShapeAngle(j))};
        for (int i = 0; i < std::abs(k); ++i) rot = Rotate(rot, unit);
      }
      arg = GiNaC::expand(arg);
      if (has_shape(arg)) {
        throw SpecError(loc, "the argument of " + name + "() must be linear in the shape variables");
      }
      if (!arg.is_zero()) rot = Rotate(rot, ParamAngleCosSin(arg));
      return GiNaC::normal(name == "sin" ? rot.second : rot.first);
    }
  }
  throw SpecError(loc,
                  "unsupported dependence on the shape variables (use polynomials in "
                  "sin() and cos() of integer combinations of them)");
}

}  // namespace locogen::gen
