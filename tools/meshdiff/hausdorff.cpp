// Sampled Hausdorff distance (the Metro approach: sample one surface, find the nearest point of
// the other with an AABB tree), symmetric.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <optional>
#include <cmath>
#include <random>

#include "tools/meshdiff/metrics.hpp"

namespace csgeval::tools {

namespace {

using K = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
using Segments = std::vector<K::Segment_3>;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, Segments::const_iterator>>>;

constexpr size_t kRandomSamples = 20000;  // extra points on meshes below kDenseLimit triangles
constexpr size_t kDenseLimit = 200000;

K::Point_3 point(const Vec3& v) { return {v.x, v.y, v.z}; }

// The surface as triangles, and its exactly collinear triangles as their longest edge: a float32
// reference collapses thin slivers to segments, which are still where the surface is.
struct Surface {
  Triangles triangles;
  Segments segments;
};

Surface surface_of(const TriangleMesh& m) {
  Surface out;
  for (const Triangle& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    using E = CGAL::Epick;
    if (!CGAL::collinear(E::Point_3(a.x, a.y, a.z), E::Point_3(b.x, b.y, b.z), E::Point_3(c.x, c.y, c.z))) {
      out.triangles.emplace_back(point(a), point(b), point(c));
      continue;
    }
    const Vec3* ends[3][2] = {{&a, &b}, {&b, &c}, {&c, &a}};
    int longest = 0;
    for (int k = 1; k < 3; ++k)
      if (norm(*ends[k][0] - *ends[k][1]) > norm(*ends[longest][0] - *ends[longest][1])) longest = k;
    if (*ends[longest][0] != *ends[longest][1]) out.segments.emplace_back(point(*ends[longest][0]), point(*ends[longest][1]));
  }
  return out;
}

// The points of `a` at which the distance to the other surface is measured.
std::vector<K::Point_3> samples_of(const TriangleMesh& a) {
  std::vector<K::Point_3> s;
  for (const Vec3& v : a.vertices) s.push_back(point(v));
  std::vector<double> cumulative;
  double area = 0;
  for (const Triangle& t : a.triangles) {
    const Vec3 &p = a.vertices[t[0]], &q = a.vertices[t[1]], &r = a.vertices[t[2]];
    s.push_back(point((1.0 / 3) * (p + q + r)));
    for (const auto& [x, y] : {std::pair{p, q}, std::pair{q, r}, std::pair{r, p}}) s.push_back(point(0.5 * (x + y)));
    area += 0.5 * norm(cross(q - p, r - p));
    cumulative.push_back(area);
  }
  if (a.triangles.size() < kDenseLimit && area > 0) {
    std::mt19937_64 rng(12345);  // deterministic
    std::uniform_real_distribution<double> u(0, 1);
    for (size_t i = 0; i < kRandomSamples; ++i) {
      const size_t k = size_t(std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * area) - cumulative.begin());
      const Triangle& t = a.triangles[std::min(k, a.triangles.size() - 1)];
      double b1 = u(rng), b2 = u(rng);
      if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
      const Vec3 &p = a.vertices[t[0]], &q = a.vertices[t[1]], &r = a.vertices[t[2]];
      s.push_back(point(p + b1 * (q - p) + b2 * (r - p)));
    }
  }
  return s;
}

// The distance from a point to a surface (AABB trees over its triangles and segments, which
// point into the surface: it must outlive this).
class Nearest {
 public:
  explicit Nearest(Surface&&) = delete;
  explicit Nearest(const Surface& b) {
    if (!b.triangles.empty()) {
      triangles_.emplace(b.triangles.begin(), b.triangles.end());
      triangles_->accelerate_distance_queries();
    }
    if (!b.segments.empty()) {
      segments_.emplace(b.segments.begin(), b.segments.end());
      segments_->accelerate_distance_queries();
    }
  }
  bool empty() const { return !triangles_ && !segments_; }
  double squared_distance(const K::Point_3& p) const {
    double d = triangles_ ? triangles_->squared_distance(p) : INFINITY;
    if (segments_) d = std::min(d, segments_->squared_distance(p));
    return d;
  }

 private:
  std::optional<Tree> triangles_;
  std::optional<SegmentTree> segments_;
};

double one_sided(const TriangleMesh& a, const Surface& b, size_t& count) {
  const Nearest nearest(b);
  if (nearest.empty()) return a.empty() ? 0 : INFINITY;
  double worst = 0;
  const std::vector<K::Point_3> s = samples_of(a);
  count += s.size();
  for (const K::Point_3& p : s) worst = std::max(worst, nearest.squared_distance(p));
  return std::sqrt(worst);
}

}  // namespace

double hausdorff_distance(const TriangleMesh& a, const TriangleMesh& b, size_t* samples) {
  size_t count = 0;
  const double ab = one_sided(a, surface_of(b), count);
  const double ba = one_sided(b, surface_of(a), count);
  if (samples) *samples = count;
  return std::max(ab, ba);
}

}  // namespace csgeval::tools

namespace csgeval::tools {

std::vector<double> face_distances(const TriangleMesh& a, const TriangleMesh& b) {
  const Surface surface = surface_of(b);
  const Nearest nearest(surface);
  std::vector<double> out;
  out.reserve(a.triangles.size());
  for (const Triangle& t : a.triangles) {
    if (nearest.empty()) {
      out.push_back(INFINITY);
      continue;
    }
    const Vec3 &p = a.vertices[t[0]], &q = a.vertices[t[1]], &r = a.vertices[t[2]];
    double worst = 0;
    for (const Vec3& x : {p, q, r, 0.5 * (p + q), 0.5 * (q + r), 0.5 * (r + p), (1.0 / 3) * (p + q + r)})
      worst = std::max(worst, nearest.squared_distance(point(x)));
    out.push_back(std::sqrt(worst));
  }
  return out;
}

}  // namespace csgeval::tools
