#include "naive_emitter.h"

#include <algorithm>
#include <array>
#include <sstream>
#include <stdexcept>

#include "locogen/inertia/inertia.h"

namespace locogen::gen {
namespace {

using GiNaC::ex;

using ExMatrix = std::vector<std::vector<ex>>;

// Cofactor (Laplace) expansion along the first row: no normal(), no expand().
ex Det(const ExMatrix& a) {
  const std::size_t n = a.size();
  if (n == 1) return a[0][0];
  if (n == 2) return a[0][0] * a[1][1] - a[0][1] * a[1][0];
  ex det = 0;
  for (std::size_t c = 0; c < n; ++c) {
    ExMatrix minor;
    for (std::size_t i = 1; i < n; ++i) {
      std::vector<ex> row;
      for (std::size_t j = 0; j < n; ++j) {
        if (j != c) row.push_back(a[i][j]);
      }
      minor.push_back(std::move(row));
    }
    det += ((c % 2 == 0) ? 1 : -1) * a[0][c] * Det(minor);
  }
  return det;
}

std::string Indexed(const char* base, int i) { return std::string(base) + "[" + std::to_string(i) + "]"; }

}  // namespace

const NaiveQuantity* NaiveModel::Find(const std::string& function) const {
  for (const NaiveQuantity& q : quantities) {
    if (q.function == function) return &q;
  }
  return nullptr;
}

NaiveModel BuildNaiveModel(const DerivedModel& m) {
  const Context& ctx = *m.ctx;
  const ModelSpec& spec = *m.spec;
  for (const RingVar& v : ctx.ring()) {
    if (v.kind == RingVar::kDerived) {
      throw std::runtime_error(
          "naive: models with derived parameter expressions (axle angles, sqrt, ...) are not supported");
    }
  }
  const int s = ctx.shape_dim();
  const std::size_t us = static_cast<std::size_t>(s);
  NaiveModel n;
  n.name = spec.name;
  for (int j = 0; j < s; ++j) {
    n.shape_names.push_back(spec.shape[static_cast<std::size_t>(j)].name);
    n.r.emplace_back(Indexed("r", j));
    n.rdot.emplace_back(Indexed("rdot", j));
    n.rddot.emplace_back(Indexed("rddot", j));
    n.tau.emplace_back(Indexed("tau", j));
  }
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    n.param_names.push_back(spec.parameters[k].name);
    n.p.emplace_back(Indexed("p", static_cast<int>(k)));
  }
  // The ring -> the inputs: t_j = tan(r_j / 2), parameter symbols -> p[k].
  GiNaC::exmap to_inputs;
  for (int a = 0; a < ctx.num_angles(); ++a) {
    const Angle& angle = ctx.angle(a);
    to_inputs[angle.t] = GiNaC::tan(ex(n.r[static_cast<std::size_t>(angle.shape_index)]) / 2);
  }
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) to_inputs[ctx.Param(static_cast<int>(k))] = n.p[k];
  auto in = [&to_inputs](const ex& e) { return e.subs(to_inputs, GiNaC::subs_options::no_pattern); };

  auto add = [&n](const char* function, const char* description, int rows, int cols, std::vector<ex> entries) {
    NaiveQuantity q;
    q.function = function;
    q.description = description;
    q.rows = rows;
    q.cols = cols;
    q.entries = std::move(entries);
    n.quantities.push_back(std::move(q));
    return &n.quantities.back();
  };

  add("ConstraintDeterminant", "det of the SE(2) block of the body-frame constraint matrix", 1, 1,
      {in(m.constraints.determinant)});

  ExMatrix K(3, std::vector<ex>(us));
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < us; ++j) K[i][j] = in(m.connection.K[i][j]);
  }
  {
    std::vector<ex> a;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < us; ++j) a.push_back(-K[i][j]);
    }
    add("LocalConnection", "local connection A(r) = -K(r), 3 x s", 3, s, std::move(a));
  }

  // Height functions H_ij (closed-form brackets only).
  std::vector<std::array<ex, 3>> H;
  for (const RingVec3& h : m.brackets.height) H.push_back({in(h[0]), in(h[1]), in(h[2])});
  if (!H.empty()) {
    std::vector<ex> flat;
    for (const auto& h : H) flat.insert(flat.end(), h.begin(), h.end());
    add("HeightFunction", "height functions, one row [H_x, H_y, H_theta] per pair i < j", static_cast<int>(H.size()), 3,
        std::move(flat));
    const ex c = GiNaC::cos(ex(n.theta)), sn = GiNaC::sin(ex(n.theta));
    std::vector<ex> lie{c * H[0][0] - sn * H[0][1], sn * H[0][0] + c * H[0][1], H[0][2]};
    for (int j = 0; j < s; ++j) lie.push_back(0);
    add("LieBracket", "[X1, X2] in world coordinates (x, y, theta, r)", 3 + s, 1, std::move(lie))->theta = true;
    if (s == 2 && m.brackets.second.size() >= 2) {
      std::array<std::array<ex, 3>, 3> cols{
          H[0],
          {in(m.brackets.second[0][0]), in(m.brackets.second[0][1]), in(m.brackets.second[0][2])},
          {in(m.brackets.second[1][0]), in(m.brackets.second[1][1]), in(m.brackets.second[1][2])}};
      ExMatrix a(3, std::vector<ex>(3));
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) a[i][j] = cols[j][i];
      }
      add("LarcDeterminant", "det[H12, [X1,[X1,X2]], [X2,[X1,X2]]] (group parts)", 1, 1, {Det(a)});
    }
  }

  // ---- dynamics: Mt = [K; I]^T M [K; I], C from Christoffel symbols, N from the height functions.
  const Lagrangian& lag = m.lagrangian;
  if (lag.M.empty() || H.size() != us * (us - 1) / 2) return n;
  const std::size_t nn = 3 + us;
  GiNaC::matrix M(static_cast<unsigned>(nn), static_cast<unsigned>(nn)),
      A(static_cast<unsigned>(nn), static_cast<unsigned>(us));
  for (std::size_t a = 0; a < nn; ++a) {
    for (std::size_t b = 0; b < nn; ++b) M(static_cast<unsigned>(a), static_cast<unsigned>(b)) = in(lag.M[a][b]);
  }
  for (std::size_t a = 0; a < nn; ++a) {
    for (std::size_t j = 0; j < us; ++j) {
      A(static_cast<unsigned>(a), static_cast<unsigned>(j)) = a < 3 ? K[a][j] : ex(a - 3 == j ? 1 : 0);
    }
  }
  const GiNaC::matrix Mt = A.transpose().mul(M).mul(A);
  auto mt = [&Mt](std::size_t i, std::size_t j) { return Mt(static_cast<unsigned>(i), static_cast<unsigned>(j)); };
  {
    std::vector<ex> flat;
    for (std::size_t i = 0; i < us; ++i) {
      for (std::size_t j = 0; j < us; ++j) flat.push_back(mt(i, j));
    }
    add("MassMatrix", "constrained reduced mass matrix Mt = [K; I]^T M [K; I]", s, s, std::move(flat));
  }
  // dMt[k](i, j) = d Mt_ij / d r_k (GiNaC::diff through tan(r_k / 2)).
  std::vector<ExMatrix> dMt(us, ExMatrix(us, std::vector<ex>(us)));
  for (std::size_t k = 0; k < us; ++k) {
    for (std::size_t i = 0; i < us; ++i) {
      for (std::size_t j = 0; j < us; ++j) dMt[k][i][j] = mt(i, j).diff(n.r[k]);
    }
  }
  std::vector<ex> C(us), N(us);
  for (std::size_t i = 0; i < us; ++i) {
    ex c = 0;
    for (std::size_t j = 0; j < us; ++j) {
      for (std::size_t k = 0; k < us; ++k) {
        c += (dMt[k][i][j] - ex(1) / 2 * dMt[i][j][k]) * n.rdot[j] * n.rdot[k];
      }
    }
    C[i] = c;
  }
  std::vector<ex> xi(3), mu(3);
  for (std::size_t a = 0; a < 3; ++a) {
    ex t = 0;
    for (std::size_t j = 0; j < us; ++j) t += K[a][j] * n.rdot[j];
    xi[a] = t;
  }
  for (std::size_t a = 0; a < 3; ++a) {
    ex t = 0;
    for (std::size_t b = 0; b < 3; ++b) t += M(static_cast<unsigned>(a), static_cast<unsigned>(b)) * xi[b];
    for (std::size_t j = 0; j < us; ++j) t += M(static_cast<unsigned>(a), static_cast<unsigned>(3 + j)) * n.rdot[j];
    mu[a] = t;
  }
  auto pair_index = [s](int i, int j) {  // i < j, lexicographic
    int idx = 0;
    for (int a = 0; a < i; ++a) idx += s - 1 - a;
    return idx + (j - i - 1);
  };
  for (int k = 0; k < s; ++k) {
    ex t = 0;
    for (int j = 0; j < s; ++j) {
      if (j == k) continue;
      const int sign = k < j ? 1 : -1;
      const auto& h = H[static_cast<std::size_t>(pair_index(std::min(k, j), std::max(k, j)))];
      for (std::size_t a = 0; a < 3; ++a) t += sign * n.rdot[static_cast<std::size_t>(j)] * mu[a] * h[a];
    }
    N[static_cast<std::size_t>(k)] = t;
  }
  {
    // Cramer's rule on Mt x = tau - C - N.
    ExMatrix mtx(us, std::vector<ex>(us));
    for (std::size_t i = 0; i < us; ++i) {
      for (std::size_t j = 0; j < us; ++j) mtx[i][j] = mt(i, j);
    }
    const ex det = Det(mtx);
    std::vector<ex> acc;
    for (std::size_t c = 0; c < us; ++c) {
      ExMatrix replaced = mtx;
      for (std::size_t i = 0; i < us; ++i) replaced[i][c] = n.tau[i] - C[i] - N[i];
      acc.push_back(Det(replaced) / det);
    }
    NaiveQuantity* q = add("ForwardDynamics", "rddot = Mt^{-1} (tau - C - N) (Cramer's rule)", s, 1, std::move(acc));
    q->rdot = q->tau = true;
  }
  {
    std::vector<ex> tq;
    for (std::size_t i = 0; i < us; ++i) {
      ex t = C[i] + N[i];
      for (std::size_t j = 0; j < us; ++j) t += mt(i, j) * n.rddot[j];
      tq.push_back(t);
    }
    NaiveQuantity* q = add("InverseDynamics", "tau = Mt rddot + C + N", s, 1, std::move(tq));
    q->rdot = q->rddot = true;
  }
  return n;
}

std::string EmitNaiveHeader(const NaiveModel& naive, const std::string& display_path) {
  std::ostringstream os;
  os << "// GENERATED by locogen_naive_gen (GiNaC " << GINACLIB_MAJOR_VERSION << "." << GINACLIB_MINOR_VERSION << "."
     << GINACLIB_MICRO_VERSION << "). DO NOT EDIT.\n"
     << "// Model: " << naive.name << " (spec " << display_path << ")\n"
     << "// Benchmark baseline only: the unsimplified ring expressions of the derivation with\n"
     << "// t_j -> tan(r_j/2), printed by GiNaC's C printer (print_csrc_double). No CSE, no half-angle\n"
     << "// simplification, no singularity guard. Term order varies between runs (GiNaC hashing).\n"
     << "// r = (";
  for (std::size_t j = 0; j < naive.shape_names.size(); ++j) os << (j ? ", " : "") << naive.shape_names[j];
  os << "); p = (";
  for (std::size_t k = 0; k < naive.param_names.size(); ++k) os << (k ? ", " : "") << naive.param_names[k];
  os << ")\n#pragma once\n\n#include <cmath>\n\nnamespace locogen::naive::" << naive.name << " {\n\n"
     << "[[maybe_unused]] constexpr double Pi = 3.141592653589793238462643383279502884;\n";
  for (const NaiveQuantity& q : naive.quantities) {
    std::vector<std::string> args{"const double* r"};
    if (q.theta) args.push_back("double theta");
    if (q.rdot) args.push_back("const double* rdot");
    if (q.rddot) args.push_back("const double* rddot");
    if (q.tau) args.push_back("const double* tau");
    args.push_back("const double* p");
    args.push_back("double* out");
    os << "\n/// " << q.description << " (" << q.rows << " x " << q.cols << ", row-major).\n"
       << "inline void " << q.function << "(";
    for (std::size_t i = 0; i < args.size(); ++i) os << (i ? ", " : "") << args[i];
    os << ") noexcept {\n  using std::cos; using std::pow; using std::sin; using std::sqrt; using std::tan;\n";
    for (const std::string& a : args) {
      const std::string name = a.substr(a.find_last_of(' ') + 1);
      if (name != "out") os << "  (void)" << name << ";\n";
    }
    for (std::size_t i = 0; i < q.entries.size(); ++i) {
      os << "  out[" << i << "] = ";
      q.entries[i].print(GiNaC::print_csrc_double(os));
      os << ";\n";
    }
    os << "}\n";
  }
  os << "\n}  // namespace locogen::naive::" << naive.name << "\n";
  return os.str();
}

}  // namespace locogen::gen
