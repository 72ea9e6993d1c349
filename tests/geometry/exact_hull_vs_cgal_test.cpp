// exact_hull_3d against CGAL 5.5's convex_hull_3 into a Polyhedron_3 on Epick (what OpenSCAD
// 2021.01 runs): the same vertex set exactly, the same volume in rationals, a closed convex
// surface with only extreme vertices; a flat hull triangle for triangle as CGAL writes it; no
// facets where CGAL gives none. Inputs: random points, lattice cubes and their surfaces, cube
// corners with points on faces and edges, lattice points on polytope faces, OpenSCAD's snapped
// sphere points, repeats, points one ulp off a plane, coplanar sets in each projection,
// collinear and repeated points.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <list>
#include <map>
#include <set>
#include <random>

#include "engine/geometry/exact_hull_3d.hpp"
#include "engine/geometry/geometry.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::geometry::test {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

TriangleMesh cgal_hull(const std::vector<Vec3>& points) {
  std::list<Epick::Point_3> pts;
  for (const Vec3& p : points) pts.emplace_back(p.x, p.y, p.z);
  CGAL::Polyhedron_3<Epick> r;
  CGAL::convex_hull_3(pts.begin(), pts.end(), r);
  TriangleMesh m;
  std::map<Vec3, uint32_t> index;
  for (auto f = r.facets_begin(); f != r.facets_end(); ++f) {
    Triangle t{};
    int k = 0;
    auto h = f->facet_begin(), end = h;
    do {
      const auto& p = h->vertex()->point();
      const Vec3 v{p.x(), p.y(), p.z()};
      auto [it, inserted] = index.emplace(v, uint32_t(m.vertices.size()));
      if (inserted) m.vertices.push_back(v);
      EXPECT_LT(k, 3) << "CGAL facet with more than 3 vertices";
      if (k < 3) t[k++] = it->second;
    } while (++h != end);
    m.triangles.push_back(t);
  }
  return m;
}

std::vector<Vec3> sorted_vertices(const TriangleMesh& m) {
  std::vector<Vec3> v = m.vertices;
  std::sort(v.begin(), v.end());
  return v;
}

// Six times the volume, exactly: coordinates as integers times one power of two.
mpq_class volume6(const TriangleMesh& m) {
  auto split = [](double v, int& exponent) {  // v = mantissa * 2^exponent, mantissa an integer
    int e;
    const double f = std::frexp(v, &e);
    exponent = e - 53;
    return mpz_class(std::ldexp(f, 53));
  };
  int low = 0;
  for (const Vec3& v : m.vertices)
    for (int k = 0; k < 3; ++k) {
      int e;
      if (v[k] != 0) split(v[k], e), low = std::min(low, e);
    }
  std::vector<std::array<mpz_class, 3>> z(m.vertices.size());
  for (size_t i = 0; i < z.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      int e = 0;
      z[i][k] = m.vertices[i][k] == 0 ? mpz_class(0) : split(m.vertices[i][k], e);
      if (m.vertices[i][k] != 0) mpz_mul_2exp(z[i][k].get_mpz_t(), z[i][k].get_mpz_t(), unsigned(e - low));
    }
  mpz_class sum = 0;
  for (const Triangle& t : m.triangles) {
    const auto &a = z[t[0]], &b = z[t[1]], &c = z[t[2]];
    sum += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  mpq_class scale = 1;
  mpz_mul_2exp(scale.get_den_mpz_t(), scale.get_den_mpz_t(), unsigned(-3 * low));
  return mpq_class(sum) * scale;
}

// Every directed edge once, with its reverse; V - E + F = 2.
void expect_closed_sphere(const TriangleMesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (const Triangle& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : edges) {
    ASSERT_EQ(n, 1) << "edge used twice";
    ASSERT_TRUE(edges.count({e.second, e.first})) << "open edge";
  }
  EXPECT_EQ(long(m.vertices.size()) - long(edges.size() / 2) + long(m.triangles.size()), 2);
}

// No input point above any facet; every vertex has facets in three planes or more (extreme).
void expect_convex_with_extreme_vertices(const TriangleMesh& m, const std::vector<Vec3>& points) {
  for (const Triangle& t : m.triangles)
    for (const Vec3& p : points)
      ASSERT_NE(kernel::orient3d(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], p), kernel::Sign::Positive);
  std::vector<std::vector<uint32_t>> around(m.vertices.size());
  for (uint32_t f = 0; f < m.triangles.size(); ++f)
    for (uint32_t v : m.triangles[f]) around[v].push_back(f);
  for (uint32_t v = 0; v < m.vertices.size(); ++v) {
    std::vector<uint32_t> planes;  // facets of distinct planes
    for (uint32_t f : around[v]) {
      const Triangle& t = m.triangles[f];
      bool same = false;
      for (uint32_t g : planes) {
        const Triangle& s = m.triangles[g];
        bool coplanar = true;
        for (uint32_t i : t)
          coplanar = coplanar && kernel::orient3d(m.vertices[s[0]], m.vertices[s[1]], m.vertices[s[2]], m.vertices[i]) ==
                                     kernel::Sign::Zero;
        same = same || coplanar;
      }
      if (!same) planes.push_back(f);
    }
    EXPECT_GE(planes.size(), 3u) << "vertex " << v << " is not extreme";
  }
}

void compare_with_cgal(const std::vector<Vec3>& points, bool brute_force_checks = true) {
  const Hull3 mine = exact_hull_3d(points);
  const TriangleMesh theirs = cgal_hull(points);
  ASSERT_EQ(sorted_vertices(mine.mesh), sorted_vertices(theirs));
  if (mine.dimension == 2) {  // CGAL's one-sided polygon, triangle for triangle
    ASSERT_EQ(mine.mesh.triangles.size(), theirs.triangles.size());
    for (size_t f = 0; f < theirs.triangles.size(); ++f)
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(mine.mesh.vertices[mine.mesh.triangles[f][k]], theirs.vertices[theirs.triangles[f][k]]) << f << " " << k;
    return;
  }
  if (mine.dimension < 2) {
    EXPECT_TRUE(mine.mesh.triangles.empty());
    EXPECT_TRUE(theirs.triangles.empty());
    return;
  }
  EXPECT_EQ(volume6(mine.mesh), volume6(theirs));
  EXPECT_GT(volume6(mine.mesh), 0);
  expect_closed_sphere(mine.mesh);
  if (brute_force_checks) {
    const std::set<Vec3> distinct(points.begin(), points.end());
    expect_convex_with_extreme_vertices(mine.mesh, {distinct.begin(), distinct.end()});
  }
}

std::vector<Vec3> sphere_points(double r, double fn, bool snapped, bool rotated) {
  PolySet ps = mesh_sphere(r, {fn, 12, 2});
  if (rotated)
    transform(ps, Matrix4{{{-0.67549, -0.730032, -0.103761, -0.103761},
                           {-0.737369, 0.668768, 0.0950534, 0.0950534},
                           {0, 0.140718, -0.99005, -0.99005},
                           {0, 0, 0, 1}}});
  if (snapped) quantize_vertices(ps);
  return ps.points;
}

TEST(ExactHull3d, RandomPoints) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n : {4, 5, 10, 100, 1000}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<Vec3> pts;
      while (int(pts.size()) < n) {
        const Vec3 p{u(rng), u(rng), u(rng)};
        if (trial % 2 || dot(p, p) <= 1) pts.push_back(trial % 4 == 3 ? (1 / norm(p)) * p : p);
      }
      SCOPED_TRACE(testing::Message() << "n " << n << " trial " << trial);
      compare_with_cgal(pts, n <= 100);
    }
  }
}

TEST(ExactHull3d, LatticeCubesAndTheirSurfaces) {
  std::mt19937_64 rng(2);
  for (int k = 2; k <= 6; ++k)
    for (bool surface_only : {false, true}) {
      std::vector<Vec3> pts;
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j)
          for (int l = 0; l < k; ++l)
            if (!surface_only || i == 0 || j == 0 || l == 0 || i == k - 1 || j == k - 1 || l == k - 1)
              pts.push_back({double(i), double(j), double(l)});
      for (int shuffle = 0; shuffle < 5; ++shuffle) {
        std::shuffle(pts.begin(), pts.end(), rng);
        SCOPED_TRACE(testing::Message() << "k " << k << " surface " << surface_only);
        compare_with_cgal(pts);
        EXPECT_EQ(exact_hull_3d(pts).mesh.vertices.size(), 8u);
      }
    }
}

// Random small-integer points biased to the surface of [0,4]^3, some corners left out: points on
// faces and edges, coplanar and collinear quadruples everywhere.
TEST(ExactHull3d, CubeCornersWithFaceAndEdgePoints) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<Vec3> pts;
    const int m = 1 + int(rng() % 12);
    for (int i = 0; i < m; ++i) {
      int c[3] = {int(rng() % 5), int(rng() % 5), int(rng() % 5)};
      for (int f = 0, fixes = 1 + int(rng() % 2); f < fixes; ++f) c[rng() % 3] = (rng() & 1) ? 0 : 4;
      pts.push_back({double(c[0]), double(c[1]), double(c[2])});
    }
    for (int i = 0; i < 8; ++i)
      if (rng() % 4) pts.push_back({(i & 1) * 4.0, (i >> 1 & 1) * 4.0, (i >> 2 & 1) * 4.0});
    std::shuffle(pts.begin(), pts.end(), rng);
    SCOPED_TRACE(trial);
    compare_with_cgal(pts);
  }
}

// Lattice points on the faces of a corner simplex, an octahedron and a prism: many points in the
// plane of each facet, so that flat parts are replaced piecewise (and their vertices removed).
TEST(ExactHull3d, LatticePointsOnPolytopeFaces) {
  std::mt19937_64 rng(6);
  auto lattice = [&](int kind) {
    const int x = int(rng() % 9) - 4, y = int(rng() % 9) - 4;
    if (kind == 0) {  // x, y, z >= 0, x + y + z <= 6
      const int a = std::abs(x) % 4, b = std::abs(y) % 3;
      switch (rng() % 4) {
        case 0: return Vec3{double(a), double(b), double(6 - a - b)};
        case 1: return Vec3{double(a), double(b), 0};
        case 2: return Vec3{0, double(b), double(rng() % (7 - b))};
        default: return Vec3{double(a), 0, double(rng() % (7 - a))};
      }
    }
    if (kind == 1) {  // |x| + |y| + |z| = 4
      const int rest = 4 - std::abs(x), yy = int(rng() % (2 * rest + 1)) - rest;
      return Vec3{double(x), double(yy), double((rest - std::abs(yy)) * ((rng() & 1) ? 1 : -1))};
    }
    return Vec3{double(x), double(y), double(rng() % 2)};  // a prism over a lattice polygon
  };
  for (int trial = 0; trial < 1500; ++trial) {
    std::vector<Vec3> pts;
    for (int i = 0, n = 5 + int(rng() % 50); i < n; ++i) pts.push_back(lattice(trial % 3));
    SCOPED_TRACE(trial);
    compare_with_cgal(pts);
  }
}

TEST(ExactHull3d, SnappedAndRawSpherePoints) {
  for (double fn : {5.0, 10.0, 30.0, 64.0})
    for (double r : {1.0, 0.2, 3e-5})
      for (bool snapped : {false, true})
        for (bool rotated : {false, true}) {
          SCOPED_TRACE(testing::Message() << "fn " << fn << " r " << r << " snapped " << snapped << " rotated " << rotated);
          compare_with_cgal(sphere_points(r, fn, snapped, rotated), fn <= 30);
        }
}

TEST(ExactHull3d, RepeatsAndPointsOneUlpOffAFace) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec3> pts;
    for (int i = 0; i < 8; ++i) pts.push_back({(i & 1) * 1.0, (i >> 1 & 1) * 1.0, (i >> 2 & 1) * 1.0});
    for (int i = 0; i < 10; ++i) {
      Vec3 p{(rng() % 9) / 8.0, (rng() % 9) / 8.0, (rng() % 9) / 8.0};
      p[rng() % 3] = double(rng() & 1);
      const int k = int(rng() % 3);
      if (trial % 3 == 1) p[k] = std::nextafter(p[k], (rng() & 1) ? 2.0 : -1.0);
      pts.push_back(p);
    }
    const size_t n = pts.size();
    for (size_t i = 0; i < n; ++i)
      if (rng() % 2) pts.push_back(pts[i]);
    std::shuffle(pts.begin(), pts.end(), rng);
    SCOPED_TRACE(trial);
    compare_with_cgal(pts);
  }
}

// Coordinates far outside the plane filter's range (tiny and huge): every test exact.
TEST(ExactHull3d, TinyAndHugeCoordinates) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int scale : {-600, -300, 0, 300, 600}) {
    std::vector<Vec3> pts;
    for (int i = 0; i < 8; ++i) pts.push_back({std::ldexp((i & 1) * 2.0 - 1, scale), std::ldexp((i >> 1 & 1) * 2.0 - 1, scale), std::ldexp((i >> 2 & 1) * 2.0 - 1, scale)});
    for (int i = 0; i < 40; ++i) pts.push_back({std::ldexp(u(rng), scale), std::ldexp(u(rng), scale), std::ldexp(u(rng), scale)});
    pts.push_back({0, 0, std::ldexp(1.0, scale)});  // on a face of the cube
    SCOPED_TRACE(scale);
    compare_with_cgal(pts);
    EXPECT_EQ(exact_hull_3d(pts).mesh.vertices.size(), 8u);
  }
}

TEST(ExactHull3d, CoplanarInEveryProjection) {
  std::mt19937_64 rng(5);
  // Planes: z = 3 (xy), x = 2 (yz), y = -1 (xz), a tilted one (xy), one containing the x axis
  // direction (yz) and one containing the y axis direction (xz).
  const Vec3 origins[] = {{0, 0, 3}, {2, 0, 0}, {0, -1, 0}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
  const Vec3 us[] = {{1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 0.5, 0.25}, {0, 1, 0.5}, {1, 0, -0.5}};
  const Vec3 vs[] = {{0, 1, 0}, {0, 0, 1}, {0, 0, 1}, {-0.5, 1, 2}, {0, -0.25, 1}, {0.75, 0, 1}};
  for (int plane = 0; plane < 6; ++plane)
    for (int trial = 0; trial < 100; ++trial) {
      std::vector<Vec3> pts;
      const int n = 3 + int(rng() % 15);
      for (int i = 0; i < n; ++i) {
        const double s = double(int(rng() % 7) - 3), t = double(int(rng() % 7) - 3);
        pts.push_back(origins[plane] + s * us[plane] + t * vs[plane]);
      }
      if (trial % 4 == 0) pts.push_back(pts[0]);
      SCOPED_TRACE(testing::Message() << "plane " << plane << " trial " << trial);
      compare_with_cgal(pts);
    }
}

TEST(ExactHull3d, CollinearAndRepeatedPointsHaveNoFacets) {
  const std::vector<std::vector<Vec3>> cases = {
      {},
      {{1, 2, 3}},
      {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}},
      {{0, 0, 0}, {1, 1, 1}, {3, 3, 3}, {2, 2, 2}},
      {{0, 0, 0}, {0.125, 0.25, 0.375}, {0.125, 0.25, 0.375}, {-0.25, -0.5, -0.75}, {0.375, 0.75, 1.125}},
  };
  for (const auto& pts : cases) {
    const Hull3 h = exact_hull_3d(pts);
    EXPECT_LT(h.dimension, 2);
    EXPECT_TRUE(h.mesh.triangles.empty());
    if (!pts.empty()) {
      EXPECT_TRUE(cgal_hull(pts).triangles.empty());
    }
  }
  EXPECT_TRUE(exact_hull_3d(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, INFINITY}}).mesh.empty());
  // Nearly collinear in doubles (0.1, 0.2, 0.3 are not multiples of one double): a thin hull.
  compare_with_cgal({{0, 0, 0}, {0.1, 0.2, 0.3}, {0.1, 0.2, 0.3}, {-0.2, -0.4, -0.6}, {0.3, 0.6, 0.9}});
}

// A convex operand of a boolean is CGAL's hull of its snapped points (createNefPolyhedronFromPolySet).
TEST(ExactHull3d, ConvexOperandIsTheHullOfTheSnappedPoints) {
  const Matrix4 rot{{{-0.67549, -0.730032, -0.103761, -0.103761},
                     {-0.737369, 0.668768, 0.0950534, 0.0950534},
                     {0, 0.140718, -0.99005, -0.99005},
                     {0, 0, 0, 1}}};
  const std::vector<PolySet> shapes = {mesh_sphere(1, {30, 12, 2}), mesh_sphere(0.2, {64, 12, 2}),
                                       mesh_sphere(3e-5, {40, 12, 2}), mesh_cylinder(2, 1, 0.5, true, {50, 12, 2}),
                                       mesh_cube(1, 2, 3, false)};
  for (size_t i = 0; i < 2 * shapes.size(); ++i) {
    SCOPED_TRACE(i);
    PolySet ps = shapes[i / 2];
    if (i % 2) transform(ps, rot);  // else axis-aligned: exactly flat caps
    const BooleanOperand op = to_boolean_operand(ps, true);
    ASSERT_TRUE(op.convex_hull);
    PolySet q = ps;
    quantize_vertices(q);
    const TriangleMesh theirs = cgal_hull(q.points);
    EXPECT_EQ(sorted_vertices(op.mesh), sorted_vertices(theirs));
    EXPECT_EQ(volume6(op.mesh), volume6(theirs));
  }
}

// hull_3d keeps applyHull's contract: no hull of 3 points or fewer (repeats counted), a flat
// hull written as CGAL's triangles, a solid hull flagged convex.
TEST(ExactHull3d, Hull3dAsApplyHull) {
  PolySet out;
  EXPECT_FALSE(hull_3d({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, out));
  EXPECT_TRUE(hull_3d({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}}, out));
  EXPECT_EQ(out.polygon_count(), 1u);
  PolySet cube;
  EXPECT_TRUE(hull_3d(mesh_cube(1, 2, 3, false).points, cube));
  EXPECT_EQ(cube.polygon_count(), 12u);
  EXPECT_EQ(cube.convex, Convexity::kConvex);
  EXPECT_EQ(volume6(exact_hull_3d(mesh_cube(1, 2, 3, false).points).mesh), 36);
  PolySet line;
  EXPECT_FALSE(hull_3d({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}, line));
}

}  // namespace
}  // namespace csgeval::geometry::test
