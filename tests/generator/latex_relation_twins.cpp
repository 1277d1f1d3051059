// The numeric twins of the LaTeX document's relations (generator/src/emit/latex/relations.cpp prints
// them): each relation's value from the printed values of the items it names, in long double, so
// that LatexTest checks a relation's formula against the kernel it prints. Written independently
// of the printer: if the printed relation and this twin disagree, the test fails.
#include <cmath>

#include <Eigen/Dense>

#include "latex_relation_twins.h"

namespace locogen::gen {
namespace {

using Mat = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using Vec = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
using Vec3 = Eigen::Matrix<long double, 3, 1>;

std::vector<long double> Flat(const Mat& x) {
  std::vector<long double> v;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (Eigen::Index j = 0; j < x.cols(); ++j) v.push_back(x(i, j));
  }
  return v;
}

Mat Rows(const std::vector<long double>& v, int rows, int cols) {
  if (v.size() != static_cast<std::size_t>(rows * cols)) throw std::logic_error("latex relation: wrong size");
  Mat x(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) x(i, j) = v[static_cast<std::size_t>(i * cols + j)];
  }
  return x;
}

// The se(2) bracket of body twists (brackets.h).
Vec3 Se2(const Vec3& u, const Vec3& v) { return {-u(2) * v(1) + v(2) * u(1), u(2) * v(0) - v(2) * u(0), 0}; }

// Pairs i < j, lexicographic: the rows of the height functions.
std::vector<std::pair<int, int>> Pairs(int s) {
  std::vector<std::pair<int, int>> p;
  for (int i = 0; i < s; ++i) {
    for (int j = i + 1; j < s; ++j) p.push_back({i, j});
  }
  return p;
}

}  // namespace

RelationTwin Twin(const DerivedModel& m, const std::string& key) {
  const Context& ctx = *m.ctx;
  const int s = ctx.shape_dim();
  const int mdim = ctx.momentum_dim();
  const int k = m.spec->num_wheels();
  const int n = 3 + s;
  const bool kinematic = mdim == 0;
  const bool has_dynamics = m.Find("lagrangian-matrix") != nullptr;
  const int theta = ctx.ThetaVar();
  std::vector<int> rdot, rddot, tau, p;
  for (int j = 0; j < s && m.Find("kinetic-energy"); ++j) {
    rdot.push_back(ctx.ShapeVelocityVar(j));
    rddot.push_back(ctx.ShapeAccelerationVar(j));
    tau.push_back(ctx.TorqueVar(j));
  }
  for (int i = 0; i < mdim && m.Find("kinetic-energy"); ++i) p.push_back(ctx.MomentumVar(i));
  const auto vec = [](const std::vector<long double>& vars, const std::vector<int>& idx) {
    Vec x(static_cast<Eigen::Index>(idx.size()));
    for (std::size_t i = 0; i < idx.size(); ++i)
      x(static_cast<Eigen::Index>(i)) = vars[static_cast<std::size_t>(idx[i])];
    return x;
  };
  RelationTwin eval;
  // K and the Lagrangian matrix, as matrices.
  const auto K = [s](const LatexValueFn& v, const std::vector<long double>& x) {
    return Rows(v("body-velocity-matrix", x), 3, s);
  };
  const auto M = [n](const LatexValueFn& v, const std::vector<long double>& x) {
    return Rows(v("lagrangian-matrix", x), n, n);
  };
  const auto dK = [s](const LatexValueFn& v, const std::vector<long double>& x, int i) {
    return Mat(Rows(v("body-velocity-matrix-jacobian", x), 3 * s, s).middleRows(3 * i, 3));
  };
  const auto S = [s, K](const LatexValueFn& v, const std::vector<long double>& x) {
    Mat out(3 + s, s);
    out << K(v, x), Mat::Identity(s, s);
    return out;
  };
  const auto Rot = [theta](const std::vector<long double>& x) {
    const long double c = std::cos(x[static_cast<std::size_t>(theta)]),
                      sn = std::sin(x[static_cast<std::size_t>(theta)]);
    Mat r = Mat::Identity(3, 3);
    r(0, 0) = c;
    r(0, 1) = -sn;
    r(1, 0) = sn;
    r(1, 1) = c;
    return r;
  };
  const auto at_theta0 = [theta](std::vector<long double> x) {
    x[static_cast<std::size_t>(theta)] = 0;
    return x;
  };
  // Omega = [omega_xi; E^T M_xixi], B = [omega_r; E^T M_xir] (K = -Omega^{-1} B) and their
  // derivatives d_i: for three wheels omega_g and omega_r.
  struct Blocks {
    Mat omega, b;
  };
  const auto blocks = [s, k, mdim, n, at_theta0](const LatexValueFn& v, const std::vector<long double>& x, int i) {
    Blocks out{Mat(3, 3), Mat(3, s)};
    if (k > 0) {
      const Mat w = i < 0 ? Rows(v("constraint-matrix", at_theta0(x)), k, n)
                          : Mat(Rows(v("latex:constraint-jacobian", x), k * s, n).middleRows(k * i, k));
      out.omega.topRows(k) = w.leftCols(3);
      out.b.topRows(k) = w.rightCols(s);
    }
    if (mdim > 0) {
      const Mat mm = Rows(v("lagrangian-matrix", x), n, n);
      const Mat e = Rows(v("momentum-basis", x), 3, mdim);
      if (i < 0) {
        out.omega.bottomRows(mdim) = e.transpose() * mm.topLeftCorner(3, 3);
        out.b.bottomRows(mdim) = e.transpose() * mm.topRightCorner(3, s);
      } else {
        const Mat dm = Rows(v("latex:lagrangian-jacobian", x), n * s, n).middleRows(n * i, n);
        const Mat de = Rows(v("latex:momentum-basis-jacobian", x), 3 * s, mdim).middleRows(3 * i, 3);
        out.omega.bottomRows(mdim) = de.transpose() * mm.topLeftCorner(3, 3) + e.transpose() * dm.topLeftCorner(3, 3);
        out.b.bottomRows(mdim) = de.transpose() * mm.topRightCorner(3, s) + e.transpose() * dm.topRightCorner(3, s);
      }
    }
    return out;
  };
  const bool has_k = kinematic ? k == 3 : has_dynamics;  // K is defined (mixed systems: through M)
  if (key == "body-velocity-matrix" && has_k) {
    eval = [blocks](const LatexValueFn& v, const std::vector<long double>& x) {
      const Blocks b = blocks(v, x, -1);
      return Flat(-b.omega.lu().solve(b.b));
    };
  } else if (key == "world-velocity-matrix") {
    eval = [K, Rot](const LatexValueFn& v, const std::vector<long double>& x) { return Flat(Rot(x) * K(v, x)); };
  } else if (key == "local-connection") {
    eval = [K](const LatexValueFn& v, const std::vector<long double>& x) { return Flat(-K(v, x)); };
  } else if (key == "body-velocity-matrix-jacobian" && has_k) {
    eval = [s, K, blocks](const LatexValueFn& v, const std::vector<long double>& x) {
      const Blocks b = blocks(v, x, -1);
      const Mat kk = K(v, x);
      Mat out(3 * s, s);
      for (int i = 0; i < s; ++i) {
        const Blocks d = blocks(v, x, i);
        out.middleRows(3 * i, 3) = -b.omega.lu().solve(d.b + d.omega * kk);
      }
      return Flat(out);
    };
  } else if (key == "momentum-connection") {
    eval = [mdim, M](const LatexValueFn& v, const std::vector<long double>& x) {
      const Mat e = Rows(v("momentum-basis", x), 3, mdim);
      const Mat mxx = M(v, x).topLeftCorner(3, 3);
      return Flat(e * (e.transpose() * mxx * e).inverse());
    };
  } else if (key == "lie-bracket") {
    eval = [s, Rot](const LatexValueFn& v, const std::vector<long double>& x) {
      const Mat h = Rows(v("height-function", x), static_cast<int>(Pairs(s).size()), 3);
      Vec out = Vec::Zero(3 + s);
      out.head(3) = Rot(x) * h.row(0).transpose();
      return Flat(out);
    };
  } else if (key == "height-function") {
    eval = [](const LatexValueFn& v, const std::vector<long double>& x) {
      std::vector<long double> a = v("height-function-exterior-derivative", x);
      const std::vector<long double> b = v("height-function-bracket-term", x);
      for (std::size_t i = 0; i < a.size(); ++i) a[i] += b[i];
      return a;
    };
  } else if (key == "height-function-exterior-derivative") {
    eval = [s, dK](const LatexValueFn& v, const std::vector<long double>& x) {
      std::vector<long double> out;
      for (auto [i, j] : Pairs(s)) {
        const Vec3 d = dK(v, x, i).col(j) - dK(v, x, j).col(i);
        out.insert(out.end(), d.data(), d.data() + 3);
      }
      return out;
    };
  } else if (key == "height-function-bracket-term") {
    eval = [s, K](const LatexValueFn& v, const std::vector<long double>& x) {
      const Mat kk = K(v, x);
      std::vector<long double> out;
      for (auto [i, j] : Pairs(s)) {
        const Vec3 b = Se2(kk.col(i), kk.col(j));
        out.insert(out.end(), b.data(), b.data() + 3);
      }
      return out;
    };
  } else if (key == "larc-determinant") {
    eval = [](const LatexValueFn& v, const std::vector<long double>& x) {
      return std::vector<long double>{Rows(v("larc-matrix", x), 3, 3).determinant()};
    };
  } else if (key == "fiber-controllability-determinant") {
    eval = [s, K](const LatexValueFn& v, const std::vector<long double>& x) {
      Mat a(3, 3);
      a << K(v, x).leftCols(2), Rows(v("height-function", x), static_cast<int>(Pairs(s).size()), 3).row(0).transpose();
      return std::vector<long double>{a.determinant()};
    };
  } else if (key == "larc-singular-values") {
    eval = [cols = m.Find("larc-matrix")->cols](const LatexValueFn& v, const std::vector<long double>& x) {
      const Vec sv = Eigen::JacobiSVD<Mat>(Rows(v("larc-matrix", x), 3, cols)).singularValues();
      return std::vector<long double>(sv.data(), sv.data() + sv.size());
    };
  } else if (key == "mass-matrix" && has_dynamics) {
    eval = [S, M](const LatexValueFn& v, const std::vector<long double>& x) {
      const Mat ss = S(v, x);
      return Flat(ss.transpose() * M(v, x) * ss);
    };
  } else if (key == "mass-matrix-jacobian" && has_dynamics) {
    eval = [s, n, S, M, dK](const LatexValueFn& v, const std::vector<long double>& x) {
      const Mat ss = S(v, x), mm = M(v, x);
      const Mat dm = Rows(v("latex:lagrangian-jacobian", x), n * s, n);
      Mat out(s * s, s);
      for (int i = 0; i < s; ++i) {
        Mat ds = Mat::Zero(n, s);
        ds.topRows(3) = dK(v, x, i);
        out.middleRows(s * i, s) =
            ds.transpose() * mm * ss + ss.transpose() * dm.middleRows(n * i, n) * ss + ss.transpose() * mm * ds;
      }
      return Flat(out);
    };
  } else if (key == "paper-eq21-mass-matrix") {
    eval = [s, K, M](const LatexValueFn& v, const std::vector<long double>& x) {
      const Mat mm = M(v, x), kk = K(v, x);
      return Flat(mm.bottomRightCorner(s, s) - kk.transpose() * mm.topLeftCorner(3, 3) * kk);
    };
  } else if (key == "latex:christoffel") {
    eval = [s](const LatexValueFn& v, const std::vector<long double>& x) {
      const Mat d = Rows(v("mass-matrix-jacobian", x), s * s, s);
      const auto dm = [&](int i, int a, int b) { return d(s * i + a, b); };
      std::vector<long double> out;
      for (int kk = 0; kk < s; ++kk) {
        for (int i = 0; i < s; ++i) {
          for (int j = 0; j < s; ++j) out.push_back(0.5 * (dm(j, kk, i) + dm(i, kk, j) - dm(kk, i, j)));
        }
      }
      return out;
    };
  } else if (key == "coriolis") {
    eval = [s, rdot, vec](const LatexValueFn& v, const std::vector<long double>& x) {
      const Mat gam = Rows(v("latex:christoffel", x), s * s, s);
      const Vec rd = vec(x, rdot);
      std::vector<long double> out;
      for (int kk = 0; kk < s; ++kk) out.push_back(rd.dot(gam.middleRows(s * kk, s) * rd));
      return out;
    };
  } else if (key == "nonholonomic-term" && kinematic) {
    eval = [s, K, M, rdot, vec](const LatexValueFn& v, const std::vector<long double>& x) {
      const Mat mm = M(v, x);
      const Vec rd = vec(x, rdot);
      const Vec3 mu = mm.topLeftCorner(3, 3) * K(v, x) * rd + mm.topRightCorner(3, s) * rd;
      const std::vector<std::pair<int, int>> pairs = Pairs(s);
      const Mat h = Rows(v("height-function", x), static_cast<int>(pairs.size()), 3);
      std::vector<long double> out(static_cast<std::size_t>(s), 0.0);
      for (std::size_t r = 0; r < pairs.size(); ++r) {
        const auto [i, j] = pairs[r];
        const long double w = mu.dot(h.row(static_cast<Eigen::Index>(r)).transpose());
        out[static_cast<std::size_t>(i)] += rd(j) * w;  // N_i gets rdot_j <mu, H_ij>
        out[static_cast<std::size_t>(j)] -= rd(i) * w;  // N_j gets rdot_i <mu, H_ji> = -rdot_i <mu, H_ij>
      }
      return out;
    };
  } else if (key == "forward-dynamics") {
    eval = [s, tau, vec](const LatexValueFn& v, const std::vector<long double>& x) {
      const Vec c = Rows(v("coriolis", x), s, 1), nn = Rows(v("nonholonomic-term", x), s, 1);
      return Flat(Rows(v("mass-matrix", x), s, s).lu().solve(vec(x, tau) - c - nn));
    };
  } else if (key == "inverse-dynamics") {
    eval = [s, rddot, vec](const LatexValueFn& v, const std::vector<long double>& x) {
      return Flat(Rows(v("mass-matrix", x), s, s) * vec(x, rddot) + Rows(v("coriolis", x), s, 1) +
                  Rows(v("nonholonomic-term", x), s, 1));
    };
  } else if (key == "kinetic-energy" && (kinematic || s > 0)) {
    if (kinematic) {
      eval = [s, rdot, vec](const LatexValueFn& v, const std::vector<long double>& x) {
        const Vec rd = vec(x, rdot);
        return std::vector<long double>{0.5 * rd.dot(Rows(v("mass-matrix", x), s, s) * rd)};
      };
    } else {
      eval = [mdim, n, K, M, rdot, p, vec](const LatexValueFn& v, const std::vector<long double>& x) {
        Vec vv(n);
        vv << K(v, x) * vec(x, rdot) + Rows(v("momentum-connection", x), 3, mdim) * vec(x, p), vec(x, rdot);
        return std::vector<long double>{0.5 * vv.dot(M(v, x) * vv)};
      };
    }
  } else if (key == "body-velocity" && (kinematic || s > 0)) {
    eval = [kinematic, mdim, K, rdot, p, vec](const LatexValueFn& v, const std::vector<long double>& x) {
      Vec xi = K(v, x) * vec(x, rdot);
      if (!kinematic) xi += Rows(v("momentum-connection", x), 3, mdim) * vec(x, p);
      return Flat(xi);
    };
  } else if (key == "latex:momentum-connection-jacobian") {
    eval = [s, n, mdim, M](const LatexValueFn& v, const std::vector<long double>& x) {
      const Mat e = Rows(v("momentum-basis", x), 3, mdim), mxx = M(v, x).topLeftCorner(3, 3);
      const Mat de = Rows(v("latex:momentum-basis-jacobian", x), 3 * s, mdim);
      const Mat dm = Rows(v("latex:lagrangian-jacobian", x), n * s, n);
      const Mat gg = (e.transpose() * mxx * e).inverse();
      Mat out(3 * s, mdim);
      for (int i = 0; i < s; ++i) {
        const Mat dei = de.middleRows(3 * i, 3), dmi = dm.middleRows(n * i, n).topLeftCorner(3, 3);
        const Mat dg = -gg * (dei.transpose() * mxx * e + e.transpose() * dmi * e + e.transpose() * mxx * dei) * gg;
        out.middleRows(3 * i, 3) = dei * gg + e * dg;
      }
      return Flat(out);
    };
  } else if (key == "momentum-equation" && s > 0) {
    eval = [s, mdim, K, M, rdot, p, vec](const LatexValueFn& v, const std::vector<long double>& x) {
      const Vec rd = vec(x, rdot);
      const Vec3 xi = K(v, x) * rd + Rows(v("momentum-connection", x), 3, mdim) * vec(x, p);
      const Mat mm = M(v, x);
      const Vec3 mu = mm.topLeftCorner(3, 3) * xi + mm.topRightCorner(3, s) * rd;
      const Mat e = Rows(v("momentum-basis", x), 3, mdim);
      const Mat de = Rows(v("latex:momentum-basis-jacobian", x), 3 * s, mdim);
      std::vector<long double> out;
      for (int i = 0; i < mdim; ++i) {
        Vec3 u = Se2(xi, e.col(i));
        for (int a = 0; a < s; ++a) u += de.middleRows(3 * a, 3).col(i) * rd(a);
        out.push_back(mu.dot(u));
      }
      return out;
    };
  } else if (key == "nonholonomic-term" && !kinematic && has_dynamics) {
    eval = [s, n, mdim, K, M, dK, rdot, p, vec](const LatexValueFn& v, const std::vector<long double>& x) {
      const Vec rd = vec(x, rdot);
      const Mat kk = K(v, x), mm = M(v, x);
      const Mat dm = Rows(v("latex:lagrangian-jacobian", x), n * s, n);
      const Vec3 xi0 = kk * rd, xip = Rows(v("momentum-connection", x), 3, mdim) * vec(x, p);
      Vec v0(n);
      v0 << xi0, rd;
      const Vec3 mu0 = (mm * v0).head(3), mup = mm.topLeftCorner(3, 3) * xip;
      const auto ad = [](const Vec3& xi, const Vec3& mu) {
        return Vec3(xi(2) * mu(1), -xi(2) * mu(0), mu(0) * xi(1) - mu(1) * xi(0));
      };
      const std::vector<std::pair<int, int>> pairs = Pairs(s);
      const Mat h = s >= 2 ? Rows(v("height-function", x), static_cast<int>(pairs.size()), 3) : Mat();
      std::vector<long double> out(static_cast<std::size_t>(s), 0.0);
      for (std::size_t r = 0; r < pairs.size(); ++r) {
        const auto [i, j] = pairs[r];
        const long double w = mu0.dot(h.row(static_cast<Eigen::Index>(r)).transpose());
        out[static_cast<std::size_t>(i)] += rd(j) * w;
        out[static_cast<std::size_t>(j)] -= rd(i) * w;
      }
      for (int kq = 0; kq < s; ++kq) {
        Vec3 kdot = Vec3::Zero();
        for (int l = 0; l < s; ++l) kdot += dK(v, x, l).col(kq) * rd(l);
        const Mat dmk = dm.middleRows(n * kq, n);
        long double t = -kdot.dot(mup) - kk.col(kq).dot(ad(xi0, mup) + ad(xip, mu0) + ad(xip, mup));
        t -= v0.dot(dmk.leftCols(3) * xip) + 0.5 * xip.dot(dmk.topLeftCorner(3, 3) * xip);
        out[static_cast<std::size_t>(kq)] += t;
      }
      return out;
    };
  } else if (key == "body-acceleration" && !kinematic && has_dynamics && s > 0) {
    eval = [s, mdim, K, dK, rdot, rddot, p, vec](const LatexValueFn& v, const std::vector<long double>& x) {
      const Vec rd = vec(x, rdot), pp = vec(x, p);
      const Mat dg = Rows(v("latex:momentum-connection-jacobian", x), 3 * s, mdim);
      Vec a = K(v, x) * vec(x, rddot) + Rows(v("momentum-connection", x), 3, mdim) *
                                            Eigen::Map<const Vec>(v("momentum-equation", x).data(), mdim);
      for (int i = 0; i < s; ++i) a += dK(v, x, i) * rd * rd(i) + dg.middleRows(3 * i, 3) * pp * rd(i);
      return Flat(a);
    };
  } else if (key == "body-acceleration" && kinematic) {
    eval = [s, K, dK, rdot, rddot, vec](const LatexValueFn& v, const std::vector<long double>& x) {
      const Vec rd = vec(x, rdot);
      Vec a = K(v, x) * vec(x, rddot);
      for (int i = 0; i < s; ++i) a += dK(v, x, i) * rd * rd(i);
      return Flat(a);
    };
  }
  return eval;
}

}  // namespace locogen::gen
