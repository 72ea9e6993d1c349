// Sampled Hausdorff distance (the Metro approach: sample one surface, find the nearest point of
// the other with an AABB tree), symmetric.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tools/meshdiff/metrics.hpp"

namespace csgeval::tools {

namespace {

using K = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

constexpr size_t kRandomSamples = 20000;  // extra points on meshes below kDenseLimit triangles
constexpr size_t kDenseLimit = 200000;

K::Point_3 point(const Vec3& v) { return {v.x, v.y, v.z}; }

Triangles non_degenerate(const TriangleMesh& m) {
  Triangles out;
  for (const Triangle& t : m.triangles) {
    K::Triangle_3 tri(point(m.vertices[t[0]]), point(m.vertices[t[1]]), point(m.vertices[t[2]]));
    if (!tri.is_degenerate()) out.push_back(tri);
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

double one_sided(const TriangleMesh& a, const Triangles& b_triangles, size_t& count) {
  if (b_triangles.empty()) return a.empty() ? 0 : INFINITY;
  Tree tree(b_triangles.begin(), b_triangles.end());
  tree.accelerate_distance_queries();
  double worst = 0;
  const std::vector<K::Point_3> s = samples_of(a);
  count += s.size();
  for (const K::Point_3& p : s) worst = std::max(worst, tree.squared_distance(p));
  return std::sqrt(worst);
}

}  // namespace

double hausdorff_distance(const TriangleMesh& a, const TriangleMesh& b, size_t* samples) {
  size_t count = 0;
  const double ab = one_sided(a, non_degenerate(b), count);
  const double ba = one_sided(b, non_degenerate(a), count);
  if (samples) *samples = count;
  return std::max(ab, ba);
}

}  // namespace csgeval::tools
