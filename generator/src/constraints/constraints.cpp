#include "locogen/constraints/constraints.h"

#include <cmath>
#include <sstream>

namespace locogen::gen {
namespace {

using GiNaC::ex;

ex Det3(const std::vector<std::vector<ex>>& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// The exact rational value of a finite double (GiNaC::numeric(double) is a CLN float, whose
// arithmetic throws on underflow for tiny defaults).
GiNaC::numeric ExactValue(double v) {
  if (v == 0) return 0;
  int exponent = 0;
  const double mantissa = std::frexp(v, &exponent);  // v = mantissa * 2^exponent, |m| in [0.5, 1)
  const auto digits = static_cast<long>(std::ldexp(mantissa, 53));
  return GiNaC::numeric(digits) * GiNaC::numeric(2).power(exponent - 53);
}

// The value of a ring element at the default parameters and a few fixed irrational-ish shapes,
// with the half-angle tangents substituted.
bool VanishesAtDefaults(const Context& ctx, const ex& e) {
  GiNaC::exmap defaults;
  for (int k = 0; k < static_cast<int>(ctx.spec().parameters.size()); ++k) {
    defaults[ctx.Param(k)] =
        ExactValue(ctx.spec().parameters[static_cast<std::size_t>(k)].default_value);
  }
  const ex at = GiNaC::normal(e.subs(defaults));
  return at.is_zero();
}

}  // namespace

void CheckWheelCount(const ModelSpec& spec) {
  const int s = spec.shape_dim();
  const int k = spec.num_wheels();
  if (k != 3) {
    std::ostringstream msg;
    msg << "the model has " << k << " wheel" << (k == 1 ? "" : "s") << ", i.e. " << k
        << " no-slip constraint" << (k == 1 ? "" : "s") << " on SE(2) x " << s
        << " shape variable" << (s == 1 ? "" : "s") << "; ";
    if (k < 3) {
      msg << "fewer than 3 makes it a mixed nonholonomic system (its motion depends on momentum, "
             "not only on the shape velocity), which locogen does not support: it needs exactly 3 "
             "independent wheel constraints (a principally kinematic system)";
    } else {
      msg << "more than 3 makes it over-constrained (the constraints also restrict the shape "
             "velocities), which locogen does not support: it needs exactly 3 independent wheel "
             "constraints (a principally kinematic system)";
    }
    throw SpecError(spec.links_loc, msg.str());
  }
}

Constraints ComputeConstraints(Context& ctx, const Kinematics& kin) {
  const ModelSpec& spec = ctx.spec();
  const int s = spec.shape_dim();
  CheckWheelCount(spec);

  Constraints c;
  for (const WheelGeometry& w : kin.wheels) {
    const LinkPose& link = kin.links[static_cast<std::size_t>(w.link)];
    const ex nx = w.rolling.s, ny = -w.rolling.c;
    std::vector<ex> row{nx, ny, GiNaC::normal(-nx * w.contact.y + ny * w.contact.x)};
    for (int j = 0; j < s; ++j) {
      row.push_back(GiNaC::normal(nx * ctx.DiffShape(w.contact.x, j) +
                                  ny * ctx.DiffShape(w.contact.y, j)));
    }
    c.body_rows.push_back(std::move(row));
    c.heading_of.push_back(link.heading_of);
    c.axle_angle.push_back(
        spec.links[static_cast<std::size_t>(w.link)].wheel->axle_angle.value);
  }
  std::vector<std::vector<ex>> block(3, std::vector<ex>(3));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      block[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
          c.body_rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    }
  }
  c.determinant = GiNaC::normal(Det3(block));
  // Its factors are the expected denominators of everything derived from K.
  const ex factored = GiNaC::factor(GiNaC::numer(c.determinant));
  for (const ex& f : GiNaC::is_a<GiNaC::mul>(factored) ? factored : GiNaC::ex(GiNaC::lst{factored})) {
    const ex base = GiNaC::is_a<GiNaC::power>(f) ? f.op(0) : f;
    if (!GiNaC::is_a<GiNaC::numeric>(base)) ctx.AddKnownFactor(base);
  }
  if (c.determinant.is_zero()) {
    throw SpecError(spec.links_loc,
                    "the 3 wheel constraints are dependent at every configuration (the "
                    "determinant of their SE(2) block is identically zero: e.g. all axles meet "
                    "in one point or are parallel for every shape), so the reconstruction "
                    "equation does not exist anywhere");
  }
  if (VanishesAtDefaults(ctx, c.determinant)) {
    throw SpecError(spec.links_loc,
                    "the 3 wheel constraints are dependent at every configuration for the default "
                    "parameter values (the determinant of their SE(2) block vanishes identically "
                    "there)");
  }
  return c;
}

}  // namespace locogen::gen
