// Every predicate against a brute-force rational evaluation, on random, lattice-degenerate and
// near-degenerate (one ulp away) inputs: >= 10^6 cases per predicate.
#include "kernel/predicates.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "kernel/constructions.hpp"
#include "random_inputs.hpp"
#include "rational_reference.hpp"

namespace csgeval::kernel {
namespace {

using testing::Flavor;
constexpr int kCases = 1000000;

// A case generator: random points of a flavor, exactly degenerate lattice configurations, or
// degenerate configurations nudged by one ulp.
struct PointSource {
  std::mt19937_64 rng;
  explicit PointSource(uint64_t seed) : rng(seed) {}
  int kind(int i) const { return i % 6; }  // 0-3: flavors, 4: degenerate, 5: nudged
};

TEST(Orient2dDouble, MatchesRational) {
  for (int i = 0; i < kCases; ++i) {
    uint64_t seed = 1000000 + i;
    std::mt19937_64 rng(seed);
    int kind = i % 6;
    Vec3 a, b, c;
    int axis = int(rng() % 3);
    if (kind < 4) {
      a = testing::random_point(rng, testing::kFlavors[kind]);
      b = testing::random_point(rng, testing::kFlavors[kind]);
      c = testing::random_point(rng, testing::kFlavors[kind]);
    } else {
      double offset = std::ldexp(1.0, int(rng() % 30));
      a = testing::random_lattice_point(rng, offset);
      b = testing::random_lattice_point(rng, offset);
      int t = int(rng() % 7) - 3;  // c on the line ab
      c = a + double(t) * (b - a);
      if (kind == 5) c = testing::nudge(rng, c);
    }
    Sign expected = reference::orient2d(reference::q(a), reference::q(b), reference::q(c), axis);
    ASSERT_EQ(orient2d(a, b, c, axis), expected) << "seed " << seed;
    // Permutations agree with the determinant's antisymmetry.
    ASSERT_EQ(orient2d(b, a, c, axis), -expected) << "seed " << seed;
  }
}

// Four points on one circle in the projection: a rectangle's corners or points of a 3-4-5
// circle, scaled and offset so that they stay exact doubles.
std::array<Vec3, 4> cocircular(std::mt19937_64& rng, int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double offset = std::ldexp(1.0, int(rng() % 40)) * (rng() % 2 ? 1 : -1);
  const double scale = std::ldexp(1.0, -int(rng() % 12));
  std::uniform_int_distribution<int> small(-6, 6);
  std::array<Vec3, 4> p;
  for (Vec3& x : p) x = testing::random_lattice_point(rng, offset);  // the projected-away axis: anything
  double cu = offset + small(rng) * 0.25, cv = offset + small(rng) * 0.25;
  if (rng() % 2) {
    double w = (1 + rng() % 8) * scale, h = (1 + rng() % 8) * scale;
    const double corners[4][2] = {{cu, cv}, {cu + w, cv}, {cu + w, cv + h}, {cu, cv + h}};
    for (int i = 0; i < 4; ++i) p[i][u] = corners[i][0], p[i][v] = corners[i][1];
  } else {
    const int circle[8][2] = {{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, -3}, {0, -5}, {3, -4}};
    for (int i = 0; i < 4; ++i) {
      const int* c = circle[(i * 2 + rng() % 2) % 8];
      p[i][u] = cu + c[0] * scale, p[i][v] = cv + c[1] * scale;
    }
  }
  std::shuffle(p.begin(), p.end(), rng);
  return p;
}

// Kinds 0-3: random points of a flavor; 4: cocircular; 5: cocircular with one point nudged.
std::array<Vec3, 4> incircle_case(std::mt19937_64& rng, int kind, int axis) {
  std::array<Vec3, 4> p;
  if (kind < 4) {
    for (Vec3& x : p) x = testing::random_point(rng, testing::kFlavors[kind]);
    return p;
  }
  p = cocircular(rng, axis);
  if (kind == 5) p[3] = testing::nudge(rng, p[3]);
  return p;
}

TEST(IncircleDouble, MatchesRational) {
  for (int i = 0; i < kCases; ++i) {
    uint64_t seed = 7000000 + i;
    std::mt19937_64 rng(seed);
    int kind = i % 6, axis = int(rng() % 3);
    const std::array<Vec3, 4> p = incircle_case(rng, kind, axis);
    Sign expected = reference::incircle(reference::q(p[0]), reference::q(p[1]), reference::q(p[2]), reference::q(p[3]), axis);
    if (kind == 4) {ASSERT_EQ(expected, Sign::Zero) << "seed " << seed;}  // (the generator's own check)
    ASSERT_EQ(incircle_exact(p[0], p[1], p[2], p[3], axis), expected) << "seed " << seed;
    ASSERT_EQ(incircle_exact(p[1], p[0], p[2], p[3], axis), -expected) << "seed " << seed;
  }
}

// The approximate-point filter: whatever exact points lie within r of the doubles m, a decided
// sign is theirs. Points at random offsets (rational, up to r in each coordinate, corners of the
// box included) around random, cocircular and nudged configurations, with radii from 0 (exact
// doubles: then the filter must decide almost every random case) to far beyond the spacing.
TEST(IncircleNear, DecidedSignsHoldForEveryPointWithinTheRadius) {
  size_t decided_exact = 0, random_exact = 0;
  for (int i = 0; i < kCases / 4; ++i) {
    uint64_t seed = 7500000 + i;
    std::mt19937_64 rng(seed);
    int kind = i % 6, axis = int(rng() % 3);
    const std::array<Vec3, 4> m = incircle_case(rng, kind, axis);
    double scale = std::fabs(m[0][(axis + 1) % 3] - m[3][(axis + 1) % 3]) + 1e-300;
    double r[4];
    for (double& x : r) {
      int e = int(rng() % 80);
      x = e < 10 || i % 7 == 0 ? 0.0 : std::ldexp(scale, -e);  // every seventh case at exact doubles
    }
    Sign got = incircle_near(m[0], r[0], m[1], r[1], m[2], r[2], m[3], r[3], axis);
    if (r[0] == 0 && r[1] == 0 && r[2] == 0 && r[3] == 0 && kind < 3) {
      ++random_exact;
      decided_exact += got != Sign::Zero;
    }
    if (got == Sign::Zero) continue;
    for (int sample = 0; sample < 4; ++sample) {
      reference::Q3 p[4];
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 3; ++k) {
          // An offset in [-r, r]: an end (a corner of the box) or a random fraction of r.
          mpq_class t(sample == 0 ? (rng() % 2 ? 1000 : -1000) : int(rng() % 2001) - 1000);
          t /= 1000;
          p[j][k] = reference::q(m[j][k]) + t * reference::q(r[j]);
        }
      ASSERT_EQ(got, reference::incircle(p[0], p[1], p[2], p[3], axis)) << "seed " << seed << " sample " << sample;
    }
  }
  // With exact doubles the filter is Shewchuk's: it decides nearly every random case.
  EXPECT_GT(decided_exact, random_exact * 95 / 100);
}

TEST(Orient3dDouble, MatchesRational) {
  for (int i = 0; i < kCases; ++i) {
    uint64_t seed = 2000000 + i;
    std::mt19937_64 rng(seed);
    int kind = i % 6;
    Vec3 a, b, c, d;
    if (kind < 4) {
      a = testing::random_point(rng, testing::kFlavors[kind]);
      b = testing::random_point(rng, testing::kFlavors[kind]);
      c = testing::random_point(rng, testing::kFlavors[kind]);
      d = testing::random_point(rng, testing::kFlavors[kind]);
    } else {
      double offset = std::ldexp(1.0, int(rng() % 30));
      a = testing::random_lattice_point(rng, offset);
      b = testing::random_lattice_point(rng, offset);
      c = testing::random_lattice_point(rng, offset);
      int s = int(rng() % 5) - 2, t = int(rng() % 5) - 2;  // d in the plane abc
      d = a + double(s) * (b - a) + double(t) * (c - a);
      if (kind == 5) d = testing::nudge(rng, d);
    }
    Sign expected = reference::orient3d(reference::q(a), reference::q(b), reference::q(c), reference::q(d));
    ASSERT_EQ(orient3d(a, b, c, d), expected) << "seed " << seed;
    ASSERT_EQ(orient3d(a, c, b, d), -expected) << "seed " << seed;
  }
}

// Points sharing one coordinate (an axis plane, an axis-parallel line) or repeated, with
// coordinates of every flavor (not lattice points: the filters fail on them and only the
// zero-difference shortcut decides), and the same one ulp off: against the rational sign.
TEST(OrientDouble, AxisPlanesLinesAndRepeatedPoints) {
  for (int i = 0; i < 200000; ++i) {
    uint64_t seed = 3000000 + i;
    std::mt19937_64 rng(seed);
    const auto flavor = testing::kFlavors[i % 4];
    Vec3 p[4];
    for (Vec3& x : p) x = testing::random_point(rng, flavor);
    const int k = int(rng() % 3), kind = int(rng() % 4);
    if (kind < 2) {
      for (Vec3& x : p) x[k] = p[0][k];  // one axis plane (in 2-D: one axis-parallel line)
    } else {
      p[1 + rng() % 3] = p[0];  // a repeated point
    }
    if (kind % 2) p[3] = testing::nudge(rng, p[3]);
    const Sign e3 = reference::orient3d(reference::q(p[0]), reference::q(p[1]), reference::q(p[2]), reference::q(p[3]));
    ASSERT_EQ(orient3d(p[0], p[1], p[2], p[3]), e3) << "seed " << seed;
    for (int axis = 0; axis < 3; ++axis) {
      const Sign e2 = reference::orient2d(reference::q(p[0]), reference::q(p[1]), reference::q(p[3]), axis);
      ASSERT_EQ(orient2d(p[0], p[1], p[3], axis), e2) << "seed " << seed << " axis " << axis;
    }
  }
}

// --- predicates on constructed (homogeneous) points ---

// A constructed point with its exact, interval and rational forms.
struct Constructed {
  ExactPoint3 exact;
  IntervalPoint3 box;
  reference::Q3 rational;
};

// Builds the point `target` (a lattice point) by one of the three constructions, from random
// lattice inputs through it: exact degenerate configurations of constructed points.
ExactPoint3 construct_through(std::mt19937_64& rng, Vec3 target) {
  auto dir = [&] {
    std::uniform_int_distribution<int> d(-4, 4);
    Vec3 v;
    do v = {d(rng) * 0.25, d(rng) * 0.5, d(rng) * 0.125};
    while (v.x == 0 && v.y == 0 && v.z == 0);
    return v;
  };
  for (;;) {
    int kind = int(rng() % 3);
    if (kind == 0) {
      Vec3 d = dir(), u = dir(), v = dir();
      Vec3 p = target - d, q = target + 2.0 * d;
      Vec3 a = target + u, b = target + v, c = target - u - v;
      if (orient3d(a, b, c, p) == orient3d(a, b, c, q)) continue;  // parallel or degenerate
      return segment_plane_exact(p, q, a, b, c);
    }
    if (kind == 1) {
      Vec3 planes[3][3];
      for (auto& pl : planes) {
        Vec3 u = dir(), v = dir();
        pl[0] = target + u;
        pl[1] = target + v;
        pl[2] = target - u - v;
      }
      Vec3 n[3];
      bool flat = false;
      for (int k = 0; k < 3; ++k) {
        n[k] = cross(planes[k][1] - planes[k][0], planes[k][2] - planes[k][0]);
        flat |= n[k] == Vec3{};
      }
      if (flat || dot(n[0], cross(n[1], n[2])) == 0) continue;  // small lattice: exact in doubles
      return three_planes_exact(planes[0], planes[1], planes[2]);
    }
    Vec3 d1 = dir(), d2 = dir();
    Vec3 nrm = cross(d1, d2);
    if (nrm == Vec3{}) continue;
    int axis = std::fabs(nrm.x) >= std::fabs(nrm.y) && std::fabs(nrm.x) >= std::fabs(nrm.z) ? 0
               : std::fabs(nrm.y) >= std::fabs(nrm.z)                                   ? 1
                                                                                         : 2;
    return coplanar_lines_exact(target - d1, target + d1, target - d2, target + 2.0 * d2, axis);
  }
}

ExactPoint3 construct_random(std::mt19937_64& rng) {
  auto p = [&] { return testing::random_point(rng, Flavor::Uniform); };
  int kind = int(rng() % 3);
  if (kind == 0) return segment_plane_exact(p(), p(), p(), p(), p());
  if (kind == 1) {
    Vec3 a[3] = {p(), p(), p()}, b[3] = {p(), p(), p()}, c[3] = {p(), p(), p()};
    return three_planes_exact(a, b, c);
  }
  return coplanar_lines_exact(p(), p(), p(), p(), int(rng() % 3));
}

Constructed make_constructed(ExactPoint3 e) {
  Constructed c{e, interval_point(e), reference::q(e)};
  return c;
}

// A pool of points: random constructed ones, and lattice points each built several ways, so
// that random picks give exactly degenerate (collinear, coplanar, cocircular, equal) tuples.
std::vector<Constructed> make_pool(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Constructed> pool;
  for (int i = 0; i < 300; ++i) pool.push_back(make_constructed(construct_random(rng)));
  // A small 3D lattice (3x3x2): many degenerate tuples.
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      for (int z = 0; z < 2; ++z)
        for (int rep = 0; rep < 6; ++rep) {
          Vec3 t{1000.0 + x, 1000.0 + y * 0.5, 1000.0 + z * 2.0};
          pool.push_back(make_constructed(construct_through(rng, t)));
        }
  for (int i = 0; i < 100; ++i) pool.push_back(make_constructed(exact_point(testing::random_lattice_point(rng, 1000.0))));
  return pool;
}

// Filter first, exact when undecided: how the arrangement evaluates predicates.
template <class Filter, class Exact>
Sign filtered(Filter filter, Exact exact) {
  Sign s = filter();
  return s != Sign::Zero ? s : exact();
}

class ConstructedPredicates : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { pool_ = new std::vector<Constructed>(make_pool(7)); }
  static void TearDownTestSuite() { delete pool_; }
  static const Constructed& pick(std::mt19937_64& rng) { return (*pool_)[rng() % pool_->size()]; }
  // Mostly degenerate lattice points, some random ones.
  static const Constructed& pick_lattice(std::mt19937_64& rng) {
    return (*pool_)[300 + rng() % (pool_->size() - 300)];
  }
  static const Constructed& choose(std::mt19937_64& rng, int i) { return i % 4 == 0 ? pick(rng) : pick_lattice(rng); }
  static std::vector<Constructed>* pool_;
};
std::vector<Constructed>* ConstructedPredicates::pool_ = nullptr;

TEST_F(ConstructedPredicates, Orient2d) {
  for (int i = 0; i < kCases; ++i) {
    uint64_t seed = 3000000 + i;
    std::mt19937_64 rng(seed);
    const Constructed &a = choose(rng, i), &b = choose(rng, i), &c = choose(rng, i);
    int axis = int(rng() % 3);
    Sign expected = reference::orient2d(a.rational, b.rational, c.rational, axis);
    Sign got = filtered([&] { return orient2d(a.box, b.box, c.box, axis); },
                        [&] { return orient2d(a.exact, b.exact, c.exact, axis); });
    ASSERT_EQ(got, expected) << "seed " << seed;
    if (i % 16 == 0) {ASSERT_EQ(orient2d(a.exact, b.exact, c.exact, axis), expected) << "seed " << seed;}
  }
}

TEST_F(ConstructedPredicates, Orient3d) {
  for (int i = 0; i < kCases; ++i) {
    uint64_t seed = 4000000 + i;
    std::mt19937_64 rng(seed);
    const Constructed &a = choose(rng, i), &b = choose(rng, i), &c = choose(rng, i), &d = choose(rng, i);
    Sign expected = reference::orient3d(a.rational, b.rational, c.rational, d.rational);
    Sign got = filtered([&] { return orient3d(a.box, b.box, c.box, d.box); },
                        [&] { return orient3d(a.exact, b.exact, c.exact, d.exact); });
    ASSERT_EQ(got, expected) << "seed " << seed;
    if (i % 16 == 0) {ASSERT_EQ(orient3d(a.exact, b.exact, c.exact, d.exact), expected) << "seed " << seed;}
  }
}

TEST_F(ConstructedPredicates, Incircle) {
  for (int i = 0; i < kCases; ++i) {
    uint64_t seed = 5000000 + i;
    std::mt19937_64 rng(seed);
    const Constructed &a = choose(rng, i), &b = choose(rng, i), &c = choose(rng, i), &d = choose(rng, i);
    int axis = int(rng() % 3);
    Sign expected = reference::incircle(a.rational, b.rational, c.rational, d.rational, axis);
    Sign got = filtered([&] { return incircle(a.box, b.box, c.box, d.box, axis); },
                        [&] { return incircle(a.exact, b.exact, c.exact, d.exact, axis); });
    ASSERT_EQ(got, expected) << "seed " << seed;
  }
}

TEST_F(ConstructedPredicates, CompareCoordinate) {
  for (int i = 0; i < kCases; ++i) {
    uint64_t seed = 6000000 + i;
    std::mt19937_64 rng(seed);
    const Constructed &a = choose(rng, i), &b = choose(rng, i);
    int k = int(rng() % 3);
    Sign expected = reference::sign_q(a.rational[k] - b.rational[k]);
    std::optional<Sign> f = compare_coordinate(a.box, b.box, k);
    if (f) {ASSERT_EQ(*f, expected) << "seed " << seed;}
    ASSERT_EQ(compare_coordinate(a.exact, b.exact, k), expected) << "seed " << seed;
  }
}

// Intervals of exact points are certain.
TEST_F(ConstructedPredicates, EnclosuresHoldTheRationalPoint) {
  for (const Constructed& c : *pool_)
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(reference::encloses(c.box.c[k], c.rational[k]));
    }
}

}  // namespace
}  // namespace csgeval::kernel
