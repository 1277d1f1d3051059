#include "locogen/connection/connection.h"

namespace locogen::gen {

using GiNaC::ex;

std::vector<ex> Connection::Column(int j) const {
  return {K[0][static_cast<std::size_t>(j)], K[1][static_cast<std::size_t>(j)],
          K[2][static_cast<std::size_t>(j)]};
}

Connection ComputeConnection(Context& ctx, const Constraints& c) {
  const int s = ctx.shape_dim();
  auto og = [&](int i, int j) -> const ex& {
    return c.body_rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  };
  // adj(Og)(i, j) = cofactor(j, i)
  ex adj[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      adj[i][j] = og(r0, c0) * og(r1, c1) - og(r0, c1) * og(r1, c0);
    }
  }
  Connection conn;
  conn.K.assign(3, std::vector<ex>(static_cast<std::size_t>(s)));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < s; ++j) {
      ex sum = 0;
      for (int m = 0; m < 3; ++m) sum += adj[i][m] * og(m, 3 + j);
      conn.K[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
          GiNaC::normal(-sum / c.determinant);
    }
  }
  return conn;
}

}  // namespace locogen::gen
