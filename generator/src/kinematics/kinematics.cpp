#include "locogen/kinematics/kinematics.h"

#include <array>

#include "locogen/symbolic/algebra.h"

namespace locogen::gen {
namespace {

using GiNaC::ex;

Direction Rotate(const Direction& a, const Direction& b) {
  return {GiNaC::normal(a.c * b.c - a.s * b.s), GiNaC::normal(a.s * b.c + a.c * b.s)};
}

// The point `along` the direction (c, s) and `left` of it from (x, y): p + along d + left J d,
// J d = (-s, c) (a wheel's contact point on its link), in either algebra.
template <class A, class T = typename A::T>
std::array<T, 2> Offset(const A& a, const T& x, const T& y, const T& c, const T& s, const T& along, const T& left) {
  return {a.Boundary(a.Sum({x, a.Mul(along, c), a.Neg(a.Mul(left, s))})),
          a.Boundary(a.Sum({y, a.Mul(along, s), a.Mul(left, c)}))};
}

// The link centres in the body frame from the body link b outwards, in either algebra: c_b =
// (-position, 0); towards the head c_i = c_{i+1} + l_{i+1}/2 u_{i+1} + l_i/2 u_i, towards the tail
// c_i = c_{i-1} - (l_{i-1}/2 u_{i-1} + l_i/2 u_i), u_i = dir(i) = {cos, sin} of link i's heading.
template <class A, class DirFn, class T = typename A::T>
std::vector<std::array<T, 2>> LinkCentres(const A& a, const ModelSpec& spec, DirFn dir) {
  const int n = static_cast<int>(spec.links.size()), b = spec.body.link_index;
  std::vector<std::array<T, 2>> p(static_cast<std::size_t>(n));
  const auto half_length = [&](int i) {
    const T length = a.Param(spec.links[static_cast<std::size_t>(i)].length.value);
    return a.Mul(a.Rational(1, 2), length);
  };
  p[static_cast<std::size_t>(b)] = {a.Neg(a.Param(spec.body.position.value)), a.Zero()};
  for (int i = b - 1; i >= 0; --i) {  // towards the head
    const std::array<T, 2>& q = p[static_cast<std::size_t>(i + 1)];
    const std::array<T, 2> uq = dir(i + 1), ur = dir(i);
    for (std::size_t k = 0; k < 2; ++k) {
      p[static_cast<std::size_t>(i)][k] =
          a.Boundary(a.Sum({q[k], a.Mul(half_length(i + 1), uq[k]), a.Mul(half_length(i), ur[k])}));
    }
  }
  for (int i = b + 1; i < n; ++i) {  // towards the tail
    const std::array<T, 2>& q = p[static_cast<std::size_t>(i - 1)];
    const std::array<T, 2> uq = dir(i - 1), ur = dir(i);
    for (std::size_t k = 0; k < 2; ++k) {
      p[static_cast<std::size_t>(i)][k] =
          a.Boundary(a.Sub(q[k], a.Add(a.Mul(half_length(i - 1), uq[k]), a.Mul(half_length(i), ur[k]))));
    }
  }
  return p;
}

}  // namespace

Kinematics ComputeKinematics(Context& ctx, bool exact) {
  const ModelSpec& spec = ctx.spec();
  const int n = static_cast<int>(spec.links.size());
  const int s = spec.shape_dim();
  const int b = spec.body.link_index;
  Kinematics k;
  k.links.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    k.links[static_cast<std::size_t>(i)].length = ctx.ToRing(spec.links[static_cast<std::size_t>(i)].length.value);
    k.links[static_cast<std::size_t>(i)].heading_of.assign(static_cast<std::size_t>(s), 0);
  }
  auto link = [&](int i) -> LinkPose& { return k.links[static_cast<std::size_t>(i)]; };
  auto joint_turn = [&](int j, int direction) {
    // r_j = sign_j (phi_j - phi_{j+1}): phi_j = phi_{j+1} + sign_j r_j.
    const int sgn = spec.joints[static_cast<std::size_t>(j)].sign * direction;
    return Direction{ctx.Cos(ctx.ShapeAngle(j)), sgn * ctx.Sin(ctx.ShapeAngle(j))};
  };

  link(b).heading = {1, 0};
  for (int i = b - 1; i >= 0; --i) {  // towards the head
    const int sign = spec.joints[static_cast<std::size_t>(i)].sign;
    link(i).heading_of = link(i + 1).heading_of;
    link(i).heading_of[static_cast<std::size_t>(i)] += sign;
    if (exact) link(i).heading = Rotate(link(i + 1).heading, joint_turn(i, +1));
  }
  for (int i = b + 1; i < n; ++i) {  // towards the tail
    const int sign = spec.joints[static_cast<std::size_t>(i - 1)].sign;
    link(i).heading_of = link(i - 1).heading_of;
    link(i).heading_of[static_cast<std::size_t>(i - 1)] -= sign;
    if (exact) link(i).heading = Rotate(link(i - 1).heading, joint_turn(i - 1, -1));
  }
  if (exact) {
    const RingAlgebra ring{ctx};
    const auto centres = LinkCentres(ring, spec, [&](int i) {
      const Direction& d = link(i).heading;
      return std::array<ex, 2>{d.c, d.s};
    });
    for (int i = 0; i < n; ++i)
      link(i).centre = {centres[static_cast<std::size_t>(i)][0], centres[static_cast<std::size_t>(i)][1]};
  }

  for (int i = 0; i < n; ++i) {
    const Link& l = spec.links[static_cast<std::size_t>(i)];
    for (std::size_t wi = 0; wi < l.wheels.size(); ++wi) {
      const Wheel& wheel = l.wheels[wi];
      WheelGeometry w;
      w.link = i;
      w.index = static_cast<int>(wi);
      w.loc = wheel.loc;
      if (exact) {
        const LinkPose& p = link(i);
        const RingAlgebra ring{ctx};
        const ex along = ring.Param(wheel.position.value), left = ring.Param(wheel.lateral.value);
        const auto [x, y] = Offset(ring, p.centre.x, p.centre.y, p.heading.c, p.heading.s, along, left);
        w.contact = {x, y};
      }
      // axle angle = sum_j c_j steer_j + beta (beta a parameter expression)
      w.heading_of = link(i).heading_of;
      Direction turn{1, 0};
      ex beta = wheel.axle_angle.value;
      for (int j = 0; j < s; ++j) {
        if (spec.shape[static_cast<std::size_t>(j)].kind != ShapeKind::kSteering) continue;
        const ex& symbol = ctx.ShapeSymbol(j);
        const int c = static_cast<int>(GiNaC::ex_to<GiNaC::numeric>(beta.coeff(symbol, 1)).to_int());
        if (c == 0) continue;
        beta = GiNaC::expand(beta - c * symbol);
        w.heading_of[static_cast<std::size_t>(j)] += c;
        const Direction unit{ctx.Cos(ctx.ShapeAngle(j)), (c > 0 ? 1 : -1) * ctx.Sin(ctx.ShapeAngle(j))};
        for (int m = 0; m < std::abs(c); ++m) turn = Rotate(turn, unit);
      }
      w.axle = beta;
      if (!exact) {
        k.wheels.push_back(std::move(w));
        continue;
      }
      const ex cb = GiNaC::cos(beta), sb = GiNaC::sin(beta);
      auto rational = [](const ex& v) {
        return GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_rational();
      };
      const Direction heading = Rotate(link(i).heading, turn);
      if (rational(cb) && rational(sb)) {  // 0, pi/2, pi, ...: exact
        w.rolling = Rotate(heading, {cb, sb});
      } else {
        const auto [c, sn] = ctx.ParamAngleCosSin(beta);
        w.rolling = Rotate(heading, {c, sn});
        w.rolling = {ctx.ReduceTrig(GiNaC::numer(w.rolling.c)) / GiNaC::denom(w.rolling.c),
                     ctx.ReduceTrig(GiNaC::numer(w.rolling.s)) / GiNaC::denom(w.rolling.s)};
      }
      k.wheels.push_back(std::move(w));
    }
  }
  for (int j = 0; j < s; ++j) {
    const ShapeVariable& v = spec.shape[static_cast<std::size_t>(j)];
    if (v.kind != ShapeKind::kRotor) continue;
    const Rotor& rotor = spec.rotors[static_cast<std::size_t>(v.index)];
    RotorGeometry r{rotor.link_index, link(rotor.link_index).heading_of};
    r.heading_of[static_cast<std::size_t>(j)] += 1;
    k.rotors.push_back(std::move(r));
  }
  return k;
}

ir::Expr HeadingIR(Context& ctx, const std::vector<int>& heading_of, const ex& axle, bool theta) {
  ir::Graph& g = ctx.graph();
  std::vector<ir::Expr> terms;
  if (theta) terms.push_back(g.Var(ctx.ThetaVar()));
  for (std::size_t j = 0; j < heading_of.size(); ++j) {
    if (heading_of[j] != 0) {
      terms.push_back(g.Mul(g.Int(heading_of[j]), g.Var(ctx.ShapeVar(static_cast<int>(j)))));
    }
  }
  if (!axle.is_zero()) terms.push_back(ctx.ParamExprToIR(axle));
  return g.Add(std::move(terms));
}

std::vector<ir::Expr> RotateToWorld(Context& ctx, const std::vector<ir::Expr>& body, int cols) {
  ir::Graph& g = ctx.graph();
  const ir::Expr c = g.Cos(g.Var(ctx.ThetaVar())), sn = g.Sin(g.Var(ctx.ThetaVar()));
  auto at = [&](int i, int j) { return body[static_cast<std::size_t>(i * cols + j)]; };
  std::vector<ir::Expr> out;
  for (int j = 0; j < cols; ++j) out.push_back(g.Sub(g.Mul(c, at(0, j)), g.Mul(sn, at(1, j))));
  for (int j = 0; j < cols; ++j) out.push_back(g.Add(g.Mul(sn, at(0, j)), g.Mul(c, at(1, j))));
  for (int j = 0; j < cols; ++j) out.push_back(at(2, j));
  return out;
}

std::vector<IrWheel> WheelsIR(Context& ctx, const Kinematics& kin, const std::vector<IrPose>& poses) {
  ir::Graph& g = ctx.graph();
  const ModelSpec& spec = ctx.spec();
  std::vector<IrWheel> out;
  for (const WheelGeometry& w : kin.wheels) {
    const Wheel& wheel = spec.links[static_cast<std::size_t>(w.link)].wheels[static_cast<std::size_t>(w.index)];
    const IrPose& p = poses[static_cast<std::size_t>(w.link)];
    const IrAlgebra irs{g, ctx};
    const ir::Expr along = irs.Param(wheel.position.value), left = irs.Param(wheel.lateral.value);
    const auto [x, y] = Offset(irs, p.x, p.y, p.c, p.s, along, left);
    out.push_back({x, y, HeadingIR(ctx, w.heading_of, w.axle, false)});
  }
  return out;
}

std::vector<IrPose> LinkPosesIR(Context& ctx, const Kinematics& kin) {
  ir::Graph& g = ctx.graph();
  const ModelSpec& spec = ctx.spec();
  const int n = static_cast<int>(spec.links.size());
  std::vector<IrPose> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    IrPose& q = p[static_cast<std::size_t>(i)];
    q.heading = HeadingIR(ctx, kin.links[static_cast<std::size_t>(i)].heading_of, 0, false);
    q.c = g.Cos(q.heading);
    q.s = g.Sin(q.heading);
  }
  const auto centres = LinkCentres(IrAlgebra{g, ctx}, spec, [&p](int i) {
    const IrPose& q = p[static_cast<std::size_t>(i)];
    return std::array<ir::Expr, 2>{q.c, q.s};
  });
  for (int i = 0; i < n; ++i) {
    p[static_cast<std::size_t>(i)].x = centres[static_cast<std::size_t>(i)][0];
    p[static_cast<std::size_t>(i)].y = centres[static_cast<std::size_t>(i)][1];
  }
  return p;
}

std::vector<ParameterCheck> ParameterChecks(Context& ctx) {
  ir::Graph& g = ctx.graph();
  std::vector<ParameterCheck> out;
  auto check = [&](const ex& e, const std::string& relation, const std::string& message) {
    const ir::Expr x = ctx.ParamExprToIR(e);
    if (g.IsConst(x)) return;
    for (const ParameterCheck& c : out) {
      if (c.expr == x && c.relation == relation) return;
    }
    out.push_back({x, relation, message});
  };
  for (const Link& l : ctx.spec().links) {
    check(l.length.value, " > 0", "link '" + l.name + "': length must be > 0");
    check(l.mass.value, " >= 0", "link '" + l.name + "': mass must be >= 0");
    check(l.inertia.value, " >= 0", "link '" + l.name + "': inertia must be >= 0");
  }
  return out;
}

namespace {

// Centre of mass in closed form; equal weights on the link centres when the spec gives no masses.
RationalMatrix CenterOfMassClosedForm(HalfAngleForms& forms, const Kinematics& kin) {
  Context& ctx = forms.ctx();
  const ModelSpec& spec = ctx.spec();
  ex total = 0, comx = 0, comy = 0;
  for (std::size_t i = 0; i < kin.links.size(); ++i) {
    const LinkPose& l = kin.links[i];
    const ex mass = ctx.ToRing(spec.links[i].mass.value);
    const ex com = ctx.ToRing(spec.links[i].com.value);
    total += mass;
    comx += mass * (l.centre.x + com * l.heading.c);
    comy += mass * (l.centre.y + com * l.heading.s);
  }
  if (GiNaC::normal(total).is_zero()) {
    total = 0;
    comx = comy = 0;
    for (const LinkPose& l : kin.links) {
      total += 1;
      comx += l.centre.x;
      comy += l.centre.y;
    }
  }
  return forms.Matrix({GiNaC::normal(comx / total), GiNaC::normal(comy / total)});
}

// The same on the IR poses; guarded by the total mass where it is not a constant.
RationalMatrix CenterOfMassIR(Context& ctx, const std::vector<IrPose>& poses) {
  ir::Graph& g = ctx.graph();
  const ModelSpec& spec = ctx.spec();
  const int n = static_cast<int>(poses.size());
  std::vector<ir::Expr> total, sx, sy;
  for (int i = 0; i < n; ++i) {
    const Link& link = spec.links[static_cast<std::size_t>(i)];
    const IrPose& q = poses[static_cast<std::size_t>(i)];
    const ir::Expr mass = ctx.ParamExprToIR(link.mass.value), com = ctx.ParamExprToIR(link.com.value);
    total.push_back(mass);
    sx.push_back(g.Mul(mass, g.Add(q.x, g.Mul(com, q.c))));
    sy.push_back(g.Mul(mass, g.Add(q.y, g.Mul(com, q.s))));
  }
  ir::Expr mass_sum = g.Add(total);
  if (g.IsZero(mass_sum)) {  // no masses: the centroid of the link centres
    mass_sum = g.Int(n);
    sx.clear();
    sy.clear();
    for (const IrPose& q : poses) {
      sx.push_back(q.x);
      sy.push_back(q.y);
    }
  }
  const ir::Expr inv = g.Pow(mass_sum, -1);
  RationalMatrix c{{g.Mul(g.Add(sx), inv), g.Mul(g.Add(sy), inv)}, {}};
  if (!g.IsConst(mass_sum)) c.guard.push_back({mass_sum, 1, false, false});
  return c;
}

}  // namespace

std::vector<Quantity> GeometryQuantities(const Plan& plan, HalfAngleForms& forms, const Kinematics& kin,
                                         const std::vector<IrPose>& poses) {
  Context& ctx = forms.ctx();
  const bool structured = !plan.connection_closed_form;
  const int n = static_cast<int>(kin.links.size());
  std::vector<ir::Expr> cx(static_cast<std::size_t>(n)), cy(static_cast<std::size_t>(n));
  std::vector<Factor> pose_guard;
  if (structured) {
    for (int i = 0; i < n; ++i) {
      cx[static_cast<std::size_t>(i)] = poses[static_cast<std::size_t>(i)].x;
      cy[static_cast<std::size_t>(i)] = poses[static_cast<std::size_t>(i)].y;
    }
  } else {
    std::vector<ex> ring;
    for (const LinkPose& l : kin.links) {
      ring.push_back(l.centre.x);
      ring.push_back(l.centre.y);
    }
    const RationalMatrix xy = forms.Matrix(ring);
    for (int i = 0; i < n; ++i) {
      cx[static_cast<std::size_t>(i)] = xy.entries[static_cast<std::size_t>(2 * i)];
      cy[static_cast<std::size_t>(i)] = xy.entries[static_cast<std::size_t>(2 * i + 1)];
    }
    pose_guard = xy.guard;
  }
  std::vector<ir::Expr> entries;
  for (int i = 0; i < n; ++i) {
    entries.push_back(cx[static_cast<std::size_t>(i)]);
    entries.push_back(cy[static_cast<std::size_t>(i)]);
    entries.push_back(HeadingIR(ctx, kin.links[static_cast<std::size_t>(i)].heading_of, 0, false));
    entries.push_back(ctx.ParamExprToIR(ctx.spec().links[static_cast<std::size_t>(i)].length.value));
  }
  std::vector<Quantity> out;
  out.push_back(MakeQuantity(QuantityId::kLinkPoses, n, 4, {entries, pose_guard}));
  out.back().closed_form = !structured;
  out.push_back(MakeQuantity(QuantityId::kCenterOfMass, 2, 1,
                             structured ? CenterOfMassIR(ctx, poses) : CenterOfMassClosedForm(forms, kin)));
  out.back().closed_form = !structured;
  if (kin.wheels.empty()) return out;
  RationalMatrix wheels;
  if (structured) {
    for (const IrWheel& w : WheelsIR(ctx, kin, poses))
      wheels.entries.insert(wheels.entries.end(), {w.x, w.y, w.heading});
  } else {
    std::vector<ex> ring;
    for (const WheelGeometry& w : kin.wheels) ring.insert(ring.end(), {w.contact.x, w.contact.y});
    const RationalMatrix xy = forms.Matrix(ring);
    for (std::size_t i = 0; i < kin.wheels.size(); ++i) {
      wheels.entries.insert(wheels.entries.end(),
                            {xy.entries[2 * i], xy.entries[2 * i + 1],
                             HeadingIR(ctx, kin.wheels[i].heading_of, kin.wheels[i].axle, false)});
    }
    wheels.guard = xy.guard;
  }
  out.push_back(MakeQuantity(QuantityId::kWheelContactPoints, static_cast<int>(kin.wheels.size()), 3, wheels));
  out.back().closed_form = !structured;
  return out;
}

}  // namespace locogen::gen
