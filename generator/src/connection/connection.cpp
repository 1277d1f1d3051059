#include "locogen/connection/connection.h"

#include <stdexcept>

namespace locogen::gen {

using GiNaC::ex;

std::vector<ex> Connection::Column(int j) const {
  return {K[0][static_cast<std::size_t>(j)], K[1][static_cast<std::size_t>(j)], K[2][static_cast<std::size_t>(j)]};
}

namespace {

using RingMatrix = std::vector<std::vector<ex>>;

// The adjugate of a square ring matrix of size 1 to 3: adj(A)(i, j) = cofactor(j, i).
RingMatrix Adjugate(const RingMatrix& a) {
  const std::size_t n = a.size();
  if (n == 1) return {{1}};
  if (n == 2) return {{a[1][1], -a[0][1]}, {-a[1][0], a[0][0]}};
  RingMatrix adj(3, std::vector<ex>(3));
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const std::size_t r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      adj[i][j] = a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0];
    }
  }
  return adj;
}

// det via the first row and the adjugate: sum_j a(0, j) adj(j, 0).
ex Determinant(const RingMatrix& a, const RingMatrix& adj) {
  ex d = 0;
  for (std::size_t j = 0; j < a.size(); ++j) d += a[0][j] * adj[j][0];
  return GiNaC::normal(d);
}

// X^{-1} Y = adj(X) Y / det(X), normalised (the adjugate formed once, the determinant from it).
RingMatrix Solve(const RingMatrix& x, const RingMatrix& y) {
  const RingMatrix adj = Adjugate(x);
  const ex det = Determinant(x, adj);
  const std::size_t cols = y.empty() ? 0 : y[0].size();
  RingMatrix out(x.size(), std::vector<ex>(cols));
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = 0; j < cols; ++j) {
      ex sum = 0;
      for (std::size_t m = 0; m < x.size(); ++m) sum += adj[i][m] * y[m][j];
      out[i][j] = GiNaC::normal(sum / det);
    }
  }
  return out;
}

}  // namespace

Connection ComputeConnection(Context& ctx, const VelocityPartition& v, const Constraints& c,
                             const Lagrangian& lagrangian) {
  const std::size_t k = c.body_rows.size();
  const std::vector<std::vector<ex>>& E = c.momentum_basis;  // m columns
  const std::size_t m = E.size();
  // The columns of a row over V: those of the dependent components and those of the inputs.
  const auto columns = [](const std::vector<ex>& row, const std::vector<int>& of) {
    std::vector<ex> out;
    for (int j : of) out.push_back(row[static_cast<std::size_t>(j)]);
    return out;
  };
  const auto negated = [](std::vector<ex> row) {
    for (ex& x : row) x = -x;
    return row;
  };
  Connection conn;
  if (m == 0) {
    // Omega = omega_dep: K = -Omega_dep^{-1} Omega_in.
    RingMatrix og, rhs;
    for (std::size_t i = 0; i < k; ++i) {
      og.push_back(columns(c.body_rows[i], v.dependent));
      rhs.push_back(negated(columns(c.body_rows[i], v.inputs)));
    }
    conn.K = Solve(og, rhs);
    return conn;
  }
  if (lagrangian.empty()) {
    throw SpecError(ctx.spec().links_loc,
                    "a system with " + std::to_string(k) + " wheel constraint" + (k == 1 ? "" : "s") + " has " +
                        std::to_string(m) + " momentum component" + (m == 1 ? "" : "s") +
                        " and its motion depends on the inertia: give the links masses and inertias (or a "
                        "lagrangian matrix)");
  }
  const RingMatrix& M = lagrangian.M;
  // E^T M over V (m x (3 + s)), its dependent columns E^T M_xixi and its input columns E^T M_xir.
  RingMatrix etm(m), etmr(m);
  for (std::size_t a = 0; a < m; ++a) {
    std::vector<ex> row(static_cast<std::size_t>(v.size()));
    for (std::size_t j = 0; j < row.size(); ++j) {
      ex sum = 0;
      for (std::size_t i = 0; i < 3; ++i) sum += E[a][i] * M[i][j];
      row[j] = GiNaC::normal(sum);
    }
    etm[a] = columns(row, v.dependent);
    etmr[a] = columns(row, v.inputs);
  }
  RingMatrix omega, rhs;  // Omega K = -[omega_in; E^T M_xir]
  for (std::size_t i = 0; i < k; ++i) {
    omega.push_back(columns(c.body_rows[i], v.dependent));
    rhs.push_back(negated(columns(c.body_rows[i], v.inputs)));
  }
  for (std::size_t a = 0; a < m; ++a) {
    omega.push_back(etm[a]);
    rhs.push_back(negated(etmr[a]));
  }
  conn.K = Solve(omega, rhs);
  // Gamma = E (E^T M_xixi E)^{-1}: G^{-1} E^T, transposed (G symmetric).
  RingMatrix gram(m, std::vector<ex>(m)), et(m, std::vector<ex>(3));
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = 0; b < m; ++b) {
      ex sum = 0;
      for (std::size_t i = 0; i < 3; ++i) sum += etm[a][i] * E[b][i];
      gram[a][b] = GiNaC::normal(sum);
    }
    for (std::size_t i = 0; i < 3; ++i) et[a][i] = E[a][i];
  }
  const RingMatrix gt = Solve(gram, et);  // m x 3
  conn.Gamma.assign(3, std::vector<ex>(m));
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t a = 0; a < m; ++a) conn.Gamma[i][a] = gt[a][i];
  }
  return conn;
}

namespace {

// K = -adj(O_dep) O_in / det(O_dep) on the IR of the constraint entries (the rows' columns of
// the partition's dependent components and inputs) and the factored determinant; the guard is
// the determinant's configuration-dependent factors. The determinant is the constraint
// determinant, the one of the group block: the dependent components must be the group's.
RationalMatrix StructuredK(ir::Graph& g, const VelocityPartition& v, const ConstraintsIR& c) {
  if (v.dependent != std::vector<int>{0, 1, 2}) {
    throw std::logic_error("connection: the structured K is formed for xi dependent only");
  }
  auto og = [&](int i, int j) {
    return c.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(v.dependent[static_cast<std::size_t>(j)])];
  };
  auto oin = [&](int i, int j) {
    return c.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(v.inputs[static_cast<std::size_t>(j)])];
  };
  const int inputs = static_cast<int>(v.inputs.size());
  const ir::Expr inv_det = g.Pow(c.determinant_expr, -1);
  RationalMatrix k;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < inputs; ++j) {
      std::vector<ir::Expr> sum;
      for (int mm = 0; mm < 3; ++mm) {
        // adj(O_dep)(i, mm) = cofactor(mm, i)
        const int r0 = (mm + 1) % 3, r1 = (mm + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
        const ir::Expr cof = g.Sub(g.Mul(og(r0, c0), og(r1, c1)), g.Mul(og(r0, c1), og(r1, c0)));
        sum.push_back(g.Mul(cof, oin(mm, j)));
      }
      k.entries.push_back(g.Mul({g.Int(-1), g.Add(std::move(sum)), inv_det}));
    }
  }
  for (const Factor& f : c.determinant.factors) {
    if (!f.positive) k.guard.push_back(f);
  }
  return k;
}

}  // namespace

ir::Vec3 ConnectionIR::Column(int j) const {
  const int s = static_cast<int>(K.entries.size() / 3);
  return {K.entries[static_cast<std::size_t>(j)], K.entries[static_cast<std::size_t>(s + j)],
          K.entries[static_cast<std::size_t>(2 * s + j)]};
}

ConnectionIR ConnectionOnIR(const Plan& plan, HalfAngleForms& forms, const Connection& conn,
                            const ConstraintsIR& constraints) {
  ir::Graph& g = forms.graph();
  const int s = plan.shape_dim;
  ConnectionIR out;
  // K in closed form (exact, factored, accurate next to the singular set) when its numerators
  // are small; otherwise as -adj(Og) Or / det on the IR of the (small) constraint entries, whose
  // size grows polynomially with the chain instead of exponentially.
  if (plan.connection_closed_form) {
    std::vector<ex> ring;
    for (const auto& row : conn.K) ring.insert(ring.end(), row.begin(), row.end());
    out.K = forms.Matrix(ring);
  } else {
    out.K = StructuredK(g, plan.velocity, constraints);
  }
  const bool momentum = !plan.kinematic();
  if (s > 0) {
    RationalMatrix a{{}, out.K.guard};
    for (ir::Expr e : out.K.entries) a.entries.push_back(g.Neg(e));
    out.quantities.push_back(MakeQuantity(QuantityId::kBodyVelocityMatrix, 3, s, out.K, momentum));
    out.quantities.push_back(MakeQuantity(QuantityId::kWorldVelocityMatrix, 3, s,
                                          {RotateToWorld(forms.ctx(), out.K.entries, s), out.K.guard}));
    out.quantities.push_back(MakeQuantity(QuantityId::kLocalConnection, 3, s, a, momentum));
    RationalMatrix dk{{}, out.K.guard};  // row 3 i + a, column j: d K_aj / d r_i
    for (int i = 0; i < s; ++i) {
      for (ir::Expr e : out.K.entries) dk.entries.push_back(g.Diff(e, forms.ctx().ShapeVar(i)));
    }
    out.quantities.push_back(MakeQuantity(QuantityId::kBodyVelocityMatrixJacobian, 3 * s, s, dk));
  }
  if (momentum) {
    std::vector<ex> ring;
    for (const auto& row : conn.Gamma) ring.insert(ring.end(), row.begin(), row.end());
    out.Gamma = forms.Matrix(ring);
    out.quantities.push_back(MakeQuantity(QuantityId::kMomentumConnection, 3, plan.momentum_dim, out.Gamma));
  }
  for (Quantity& q : out.quantities) q.closed_form = plan.connection_closed_form;
  if (s > 0) out.quantities[3].closed_form = false;  // differentiated on the IR
  return out;
}

}  // namespace locogen::gen
