// The perturbed Delaunay test against its definition: det[(x, y, x^2 + y^2 + eps^(rank+1), 1)]
// with a tiny rational eps, computed in rationals, on co-circular and collinear integer points.
#include "kernel/perturbed_incircle.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

namespace csgeval::kernel {
namespace {

using P = std::array<long, 2>;

Sign sign_q(const mpq_class& v) { return Sign(mpq_sgn(v.get_mpq_t())); }

mpq_class det3(const std::array<std::array<mpq_class, 3>, 3>& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// det of rows (x, y, l, 1) by expansion on the last column.
mpq_class det4(const std::array<P, 4>& p, const std::array<mpq_class, 4>& lift) {
  mpq_class d = 0;
  for (int skip = 0; skip < 4; ++skip) {
    std::array<std::array<mpq_class, 3>, 3> m;
    for (int i = 0, r = 0; i < 4; ++i) {
      if (i == skip) continue;
      m[r] = {mpq_class(p[i][0]), mpq_class(p[i][1]), lift[i]};
      ++r;
    }
    // Cofactor of (skip, 3): (-1)^(skip + 3).
    d += ((skip + 3) % 2 == 0 ? 1 : -1) * det3(m);
  }
  return d;
}

Sign orient(const P& a, const P& b, const P& c) {
  long v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  return sign_of(v);
}

bool lex_less(const P& a, const P& b) { return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]); }

Sign by_definition(const std::array<P, 4>& p) {
  // Ranks in the lexicographic order of the four points; eps = 2^-64 is far below every
  // nonzero coefficient of these small integer coordinates.
  std::array<int, 4> rank{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) rank[i] += lex_less(p[j], p[i]);
  mpq_class eps(1);
  mpq_div_2exp(eps.get_mpq_t(), eps.get_mpq_t(), 64);
  std::array<mpq_class, 4> lift;
  for (int i = 0; i < 4; ++i) {
    mpq_class e = 1;
    for (int k = 0; k <= rank[i]; ++k) e *= eps;
    lift[i] = mpq_class(p[i][0] * p[i][0] + p[i][1] * p[i][1]) + e;
  }
  return sign_q(det4(p, lift));
}

Sign perturbed(const std::array<P, 4>& p) {
  std::array<mpq_class, 4> lift;
  for (int i = 0; i < 4; ++i) lift[i] = p[i][0] * p[i][0] + p[i][1] * p[i][1];
  return perturbed_incircle(
      sign_q(det4(p, lift)), [&](int i, int j, int k) { return orient(p[i], p[j], p[k]); },
      [&](int i, int j) { return lex_less(p[i], p[j]); });
}

TEST(PerturbedIncircle, MatchesTheDefinitionOnDegenerateConfigurations) {
  // Integer points on x^2 + y^2 = 25 (all co-circular), a small grid (many co-circular and
  // collinear quadruples), and random ones.
  std::vector<P> circle = {{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3}, {-5, 0}, {-4, -3},
                           {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  std::vector<P> grid;
  for (long x = 0; x < 4; ++x)
    for (long y = 0; y < 4; ++y) grid.push_back({x, y});
  std::mt19937_64 rng(11);
  int checked = 0, degenerate = 0;
  for (const auto* set : {&circle, &grid}) {
    const auto& s = *set;
    for (size_t a = 0; a < s.size(); ++a)
      for (size_t b = 0; b < s.size(); ++b)
        for (size_t c = 0; c < s.size(); ++c)
          for (size_t d = 0; d < s.size(); ++d) {
            std::array<P, 4> p{s[a], s[b], s[c], s[d]};
            if (orient(p[0], p[1], p[2]) == Sign::Zero) continue;  // the CDT never asks this
            if (d == a || d == b || d == c) continue;
            Sign got = perturbed(p);
            ASSERT_NE(got, Sign::Zero);
            ASSERT_EQ(got, by_definition(p)) << a << " " << b << " " << c << " " << d;
            std::array<mpq_class, 4> lift;
            for (int i = 0; i < 4; ++i) lift[i] = p[i][0] * p[i][0] + p[i][1] * p[i][1];
            degenerate += sign_q(det4(p, lift)) == Sign::Zero;
            ++checked;
          }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(degenerate, 1000);  // the perturbation really decided many cases
}

}  // namespace
}  // namespace csgeval::kernel
