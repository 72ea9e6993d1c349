// The constrained Delaunay triangulation on an exact rational 2D oracle: validity, constraints
// present, Delaunay (perturbed) on every unconstrained edge, created crossing points, and the
// uniqueness that overlapping coplanar triangles rely on (insertion order does not matter).
#include "engine/arrangement/cdt.hpp"
#include "kernel/perturbed_incircle.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <set>

namespace csgeval::arrangement {
namespace {

using kernel::Sign;

Sign sign_q(const mpq_class& v) { return Sign(mpq_sgn(v.get_mpq_t())); }

struct Point2 {
  mpq_class x, y;
  friend bool operator<(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }
  friend bool operator==(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }
};

// Constraints are the segments between two given points; crossings are computed exactly.
struct RationalOracle {
  std::vector<Point2> p;
  std::vector<std::pair<int, int>> constraints;  // endpoints of each constraint's segment

  Sign orient2d(int a, int b, int c) const {
    return sign_q((p[b].x - p[a].x) * (p[c].y - p[a].y) - (p[b].y - p[a].y) * (p[c].x - p[a].x));
  }
  Sign raw_incircle(int a, int b, int c, int d) const {
    mpq_class adx = p[a].x - p[d].x, ady = p[a].y - p[d].y, bdx = p[b].x - p[d].x, bdy = p[b].y - p[d].y;
    mpq_class cdx = p[c].x - p[d].x, cdy = p[c].y - p[d].y;
    mpq_class al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
    return sign_q(al * (bdx * cdy - cdx * bdy) + bl * (cdx * ady - adx * cdy) + cl * (adx * bdy - bdx * ady));
  }
  // Simulation of Simplicity by lexicographic rank, as the arrangement's oracle does.
  Sign incircle(int a, int b, int c, int d) const {
    const int rows[4] = {a, b, c, d};
    return kernel::perturbed_incircle(
        raw_incircle(a, b, c, d), [&](int i, int j, int k) { return orient2d(rows[i], rows[j], rows[k]); },
        [&](int i, int j) { return p[rows[i]] < p[rows[j]]; });
  }
  int crossing(int c1, int c2) {
    auto [a, b] = constraints[c1];
    auto [c, d] = constraints[c2];
    mpq_class den = (p[b].x - p[a].x) * (p[d].y - p[c].y) - (p[b].y - p[a].y) * (p[d].x - p[c].x);
    mpq_class t = ((p[c].x - p[a].x) * (p[d].y - p[c].y) - (p[c].y - p[a].y) * (p[d].x - p[c].x)) / den;
    p.push_back({p[a].x + t * (p[b].x - p[a].x), p[a].y + t * (p[b].y - p[a].y)});
    return int(p.size()) - 1;
  }
};

using Cdt = ConstrainedDelaunay<RationalOracle>;

struct Built {
  RationalOracle oracle;
  std::vector<Cdt::Tri> tris;
  std::string validation;
};

// Triangulates points (after the corner triangle (0,0) (64,0) (0,64)) and segments, inserting
// points in the given order.
Built build(const std::vector<Point2>& points, const std::vector<std::pair<int, int>>& segments,
            const std::vector<int>& order) {
  Built b;
  b.oracle.p = {{0, 0}, {64, 0}, {0, 64}};
  b.oracle.constraints = {{1, 2}, {2, 0}, {0, 1}};
  for (const Point2& q : points) b.oracle.p.push_back(q);
  Cdt cdt(b.oracle, 0, 1, 2, 0, 1, 2);
  std::vector<int> vertex(points.size());
  for (int i : order) vertex[i] = cdt.insert_point(3 + i);
  for (auto [x, y] : segments) {
    b.oracle.constraints.push_back({vertex[x], vertex[y]});
    cdt.insert_constraint(vertex[x], vertex[y], int(b.oracle.constraints.size()) - 1);
  }
  b.validation = cdt.validate();
  b.tris = cdt.triangles();
  return b;
}

// The triangles as sets of point coordinates (independent of vertex numbering).
std::set<std::array<Point2, 3>> geometry(const Built& b) {
  std::set<std::array<Point2, 3>> out;
  for (const auto& t : b.tris) {
    std::array<Point2, 3> tri{b.oracle.p[t.v[0]], b.oracle.p[t.v[1]], b.oracle.p[t.v[2]]};
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    out.insert(tri);
  }
  return out;
}

mpq_class area2(const Built& b) {
  mpq_class a = 0;
  for (const auto& t : b.tris) {
    const Point2 &p = b.oracle.p[t.v[0]], &q = b.oracle.p[t.v[1]], &r = b.oracle.p[t.v[2]];
    a += (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  }
  return a;
}

// Every unconstrained interior edge is locally Delaunay under the perturbed predicate.
bool delaunay(const Built& b) {
  for (size_t t = 0; t < b.tris.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const auto& T = b.tris[t];
      if (T.n[i] < 0 || T.c[i] >= 0) continue;
      const auto& U = b.tris[T.n[i]];
      int j = U.n[0] == int(t) ? 0 : U.n[1] == int(t) ? 1 : 2;
      if (b.oracle.incircle(T.v[0], T.v[1], T.v[2], U.v[j]) == Sign::Positive) return false;
    }
  return true;
}

// Is the segment a b a union of constrained edges? Walk along edges collinear with it.
bool covered(const Built& b, Point2 a, Point2 c) {
  std::map<std::pair<int, int>, bool> edges;
  for (const auto& t : b.tris)
    for (int i = 0; i < 3; ++i)
      if (t.c[i] >= 0) edges[{t.v[(i + 1) % 3], t.v[(i + 2) % 3]}] = true;
  // Sum the lengths (as parameters along a c) of constrained edges on the segment.
  mpq_class dx = c.x - a.x, dy = c.y - a.y, len2 = dx * dx + dy * dy, covered = 0;
  std::set<std::pair<int, int>> seen;
  for (auto& [e, unused] : edges) {
    auto [u, v] = e;
    if (seen.count({v, u})) continue;
    const Point2 &p = b.oracle.p[u], &q = b.oracle.p[v];
    auto on = [&](const Point2& r) { return (r.x - a.x) * dy - (r.y - a.y) * dx == 0; };
    if (!on(p) || !on(q)) continue;
    mpq_class tp = ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, tq = ((q.x - a.x) * dx + (q.y - a.y) * dy) / len2;
    if (tp < 0 || tp > 1 || tq < 0 || tq > 1) continue;
    seen.insert({u, v});
    covered += abs(tq - tp);
  }
  return covered == 1;
}

std::vector<Point2> random_points(std::mt19937_64& rng, int n, int grid) {
  std::vector<Point2> pts;
  std::uniform_int_distribution<int> d(1, grid - 1);
  while (int(pts.size()) < n) {
    int x = d(rng), y = d(rng);
    if (x + y >= grid) continue;  // inside the corner triangle
    Point2 q{mpq_class(x * 64, grid), mpq_class(y * 64, grid)};
    q.x.canonicalize();
    q.y.canonicalize();
    if (std::find(pts.begin(), pts.end(), q) == pts.end()) pts.push_back(q);
  }
  return pts;
}

TEST(Cdt, RandomPointsAndCrossingConstraints) {
  for (uint64_t seed = 0; seed < 300; ++seed) {
    std::mt19937_64 rng(seed);
    // A coarse grid: collinear and co-circular points everywhere.
    int n = 4 + int(seed % (seed % 2 ? 12 : 20));  // the coarse grid holds 21 points
    std::vector<Point2> pts = random_points(rng, n, seed % 2 ? 8 : 40);
    std::vector<std::pair<int, int>> segs;
    for (int k = 0; k < n / 2; ++k) {
      int a = int(rng() % n), c = int(rng() % n);
      if (a != c) segs.push_back({a, c});
    }
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    Built b = build(pts, segs, order);
    ASSERT_EQ(b.validation, "") << "seed " << seed;
    ASSERT_EQ(area2(b), 64 * 64) << "seed " << seed;
    ASSERT_TRUE(delaunay(b)) << "seed " << seed;
    for (auto [x, y] : segs) ASSERT_TRUE(covered(b, pts[x], pts[y])) << "seed " << seed;
    // Same points and constraints in another order: the same triangulation.
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<std::pair<int, int>> shuffled = segs;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    Built c = build(pts, shuffled, order);
    ASSERT_EQ(geometry(b), geometry(c)) << "seed " << seed;
  }
}

TEST(Cdt, PointOnVertexReturnsIt) {
  RationalOracle o;
  o.p = {{0, 0}, {4, 0}, {0, 4}, {1, 1}, {1, 1}};
  Cdt cdt(o, 0, 1, 2, -1, -1, -1);
  EXPECT_EQ(cdt.insert_point(3), 3);
  EXPECT_EQ(cdt.insert_point(4), 3);
  EXPECT_EQ(cdt.triangles().size(), 3u);
}

TEST(Cdt, PointsOnTheBoundarySplitIt) {
  RationalOracle o;
  o.p = {{0, 0}, {4, 0}, {0, 4}, {2, 0}, {2, 2}, {0, 2}};
  o.constraints = {{1, 2}, {2, 0}, {0, 1}};
  Cdt cdt(o, 0, 1, 2, 0, 1, 2);
  for (int i = 3; i < 6; ++i) EXPECT_EQ(cdt.insert_point(i), i);
  EXPECT_EQ(cdt.triangles().size(), 4u);
  EXPECT_EQ(cdt.validate(), "");
  int boundary = 0;
  for (const auto& t : cdt.triangles())
    for (int i = 0; i < 3; ++i) boundary += t.n[i] < 0;
  EXPECT_EQ(boundary, 6);
}

TEST(Cdt, CrossingConstraintsCreateTheirPoint) {
  RationalOracle o;
  o.p = {{0, 0}, {8, 0}, {0, 8}, {1, 1}, {3, 3}, {1, 3}, {3, 1}};
  o.constraints = {{1, 2}, {2, 0}, {0, 1}, {3, 4}, {5, 6}};
  Cdt cdt(o, 0, 1, 2, 0, 1, 2);
  for (int i = 3; i < 7; ++i) cdt.insert_point(i);
  cdt.insert_constraint(3, 4, 3);
  cdt.insert_constraint(5, 6, 4);
  ASSERT_EQ(o.p.size(), 8u);  // the crossing (2, 2)
  EXPECT_EQ(o.p[7].x, 2);
  EXPECT_EQ(o.p[7].y, 2);
  EXPECT_EQ(cdt.validate(), "");
}

}  // namespace
}  // namespace csgeval::arrangement
