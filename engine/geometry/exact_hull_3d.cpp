// exact_hull_3d: repeats dropped, the degenerate cases as CGAL's convex_hull_3 treats them
// (nothing for collinear points, coplanar_hull for coplanar ones), a first tetrahedron, then
// quickhull_3d.
#include "engine/geometry/exact_hull_3d.hpp"

#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

#include "engine/geometry/flat_index.hpp"
#include "engine/geometry/quickhull_3d.hpp"
#include "kernel/plane_side.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::geometry {
namespace {

using kernel::Sign;

// Four points spanning a tetrahedron, chosen wide (extreme in x, far apart, far from the line,
// far from the plane, by double estimates) and checked exactly; `dimension` < 3 when the points
// span no more (then a..c are the first points found spanning it).
struct Seeds {
  int dimension = 0;
  uint32_t a = 0, b = 0, c = 0, d = 0;
};

template <class Score>
uint32_t best_by(std::span<const Vec3> pts, Score score) {
  uint32_t best = 0;
  double best_score = -1;
  for (uint32_t i = 0; i < pts.size(); ++i)
    if (const double s = score(pts[i]); s > best_score) best = i, best_score = s;
  return best;
}

template <class Test>
std::optional<uint32_t> first_where(std::span<const Vec3> pts, Test test) {
  for (uint32_t i = 0; i < pts.size(); ++i)
    if (test(pts[i])) return i;
  return std::nullopt;
}

// The points without repeats, in order of first appearance (+0 and -0 are one coordinate): a
// hull() node lists each vertex once per polygon, and repeats would be carried through the
// outside sets one by one.
std::vector<Vec3> distinct_points(std::span<const Vec3> points) {
  struct Bits {
    size_t operator()(const Vec3& p) const {
      auto bits = [](double d) {
        uint64_t u;
        std::memcpy(&u, &d, 8);
        return d == 0 ? 0 : u;
      };
      return size_t(mix3(bits(p.x), bits(p.y), bits(p.z)));
    }
  };
  FlatIndex<Vec3, Bits> index;
  for (const Vec3& p : points) index.insert(p);
  return std::move(index.keys());
}

Seeds find_seeds(std::span<const Vec3> pts) {
  Seeds s;
  s.a = best_by(pts, [](Vec3 p) { return -p.x; });
  const Vec3 a = pts[s.a];
  s.b = best_by(pts, [&](Vec3 p) { return dot(p - a, p - a); });
  if (pts[s.b] == a) {
    const auto other = first_where(pts, [&](Vec3 p) { return p != a; });
    if (!other) return s;
    s.b = *other;
  }
  s.dimension = 1;
  const Vec3 b = pts[s.b];
  s.c = best_by(pts, [&](Vec3 p) { const Vec3 n = cross(b - a, p - a); return dot(n, n); });
  if (kernel::collinear(a, b, pts[s.c])) {
    const auto other = first_where(pts, [&](Vec3 p) { return !kernel::collinear(a, b, p); });
    if (!other) return s;
    s.c = *other;
  }
  s.dimension = 2;
  const Vec3 c = pts[s.c];
  const kernel::PlaneSide plane(a, b, c);
  s.d = best_by(pts, [&](Vec3 p) {
    double h;
    plane.filtered(p, h);
    return std::fabs(h);
  });
  if (kernel::orient3d(a, b, c, pts[s.d]) == Sign::Zero) {
    const auto other = first_where(pts, [&](Vec3 p) { return kernel::orient3d(a, b, c, p) != Sign::Zero; });
    if (!other) return s;
    s.d = *other;
  }
  s.dimension = 3;
  return s;
}

}  // namespace

Hull3 exact_hull_3d(std::span<const Vec3> input) {
  for (const Vec3& p : input)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return {};
  const std::vector<Vec3> points = distinct_points(input);
  Hull3 hull;
  hull.distinct_points = points.size();
  if (points.empty()) return hull;
  Seeds s = find_seeds(points);
  hull.dimension = s.dimension;
  if (s.dimension == 2) hull.mesh = coplanar_hull(points, points[s.a], points[s.b], points[s.c]);
  if (s.dimension < 3) return hull;
  if (kernel::orient3d(points[s.a], points[s.b], points[s.c], points[s.d]) == Sign::Positive) std::swap(s.b, s.c);
  hull.mesh = quickhull_3d(points, s.a, s.b, s.c, s.d);
  return hull;
}

}  // namespace csgeval::geometry
