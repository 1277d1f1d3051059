#include "locogen/kinematics/kinematics.h"

#include "locogen/constraints/constraints.h"

namespace locogen::gen {
namespace {

using GiNaC::ex;

Direction Rotate(const Direction& a, const Direction& b) {
  return {GiNaC::normal(a.c * b.c - a.s * b.s), GiNaC::normal(a.s * b.c + a.c * b.s)};
}

Point Offset(const Point& p, const Direction& d, const ex& along, const ex& left) {
  // p + along * d + left * J d, J d = (-d.s, d.c)
  return {GiNaC::normal(p.x + along * d.c - left * d.s), GiNaC::normal(p.y + along * d.s + left * d.c)};
}

}  // namespace

Kinematics ComputeKinematics(Context& ctx) {
  const ModelSpec& spec = ctx.spec();
  CheckWheelCount(spec);  // before the geometry, which is expensive for long chains
  const int n = static_cast<int>(spec.links.size());
  const int s = spec.shape_dim();
  const int b = spec.body.link_index;
  Kinematics k;
  k.links.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    k.links[static_cast<std::size_t>(i)].length =
        ctx.ToRing(spec.links[static_cast<std::size_t>(i)].length.value);
    k.links[static_cast<std::size_t>(i)].heading_of.assign(static_cast<std::size_t>(s), 0);
  }
  auto link = [&](int i) -> LinkPose& { return k.links[static_cast<std::size_t>(i)]; };
  auto joint_turn = [&](int j, int direction) {
    // r_j = sign_j (phi_j - phi_{j+1}): phi_j = phi_{j+1} + sign_j r_j.
    const int sgn = spec.joints[static_cast<std::size_t>(j)].sign * direction;
    return Direction{ctx.Cos(ctx.ShapeAngle(j)), sgn * ctx.Sin(ctx.ShapeAngle(j))};
  };

  const ex body_pos = ctx.ToRing(spec.body.position.value);
  link(b).heading = {1, 0};
  link(b).centre = {-body_pos, 0};
  for (int i = b - 1; i >= 0; --i) {  // towards the head
    const int sign = spec.joints[static_cast<std::size_t>(i)].sign;
    link(i).heading = Rotate(link(i + 1).heading, joint_turn(i, +1));
    link(i).heading_of = link(i + 1).heading_of;
    link(i).heading_of[static_cast<std::size_t>(i)] += sign;
    const Point joint = Offset(link(i + 1).centre, link(i + 1).heading, link(i + 1).length / 2, 0);
    link(i).centre = Offset(joint, link(i).heading, link(i).length / 2, 0);
  }
  for (int i = b + 1; i < n; ++i) {  // towards the tail
    const int sign = spec.joints[static_cast<std::size_t>(i - 1)].sign;
    link(i).heading = Rotate(link(i - 1).heading, joint_turn(i - 1, -1));
    link(i).heading_of = link(i - 1).heading_of;
    link(i).heading_of[static_cast<std::size_t>(i - 1)] -= sign;
    const Point joint = Offset(link(i - 1).centre, link(i - 1).heading, -link(i - 1).length / 2, 0);
    link(i).centre = Offset(joint, link(i).heading, -link(i).length / 2, 0);
  }

  for (int i = 0; i < n; ++i) {
    const Link& l = spec.links[static_cast<std::size_t>(i)];
    if (!l.wheel) continue;
    WheelGeometry w;
    w.link = i;
    w.loc = l.wheel->loc;
    w.contact = Offset(link(i).centre, link(i).heading, ctx.ToRing(l.wheel->position.value),
                       ctx.ToRing(l.wheel->lateral.value));
    const ex beta = l.wheel->axle_angle.value;
    const ex cb = GiNaC::cos(beta), sb = GiNaC::sin(beta);
    auto rational = [](const ex& v) {
      return GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_rational();
    };
    if (rational(cb) && rational(sb)) {  // 0, pi/2, pi, ...: exact
      w.rolling = Rotate(link(i).heading, {cb, sb});
    } else {
      const auto [c, sn] = ctx.ParamAngleCosSin(beta);
      w.rolling = Rotate(link(i).heading, {c, sn});
      w.rolling = {ctx.ReduceTrig(GiNaC::numer(w.rolling.c)) / GiNaC::denom(w.rolling.c),
                   ctx.ReduceTrig(GiNaC::numer(w.rolling.s)) / GiNaC::denom(w.rolling.s)};
    }
    k.wheels.push_back(std::move(w));
  }
  return k;
}

}  // namespace locogen::gen
