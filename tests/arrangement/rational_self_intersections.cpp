#include "tests/arrangement/rational_self_intersections.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>

namespace csgeval::round::test {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;

// The shared corners of two triangles, as points.
std::vector<K::Point_3> shared_corners(const K::Triangle_3& a, const K::Triangle_3& b) {
  std::vector<K::Point_3> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a.vertex(i) == b.vertex(j)) out.push_back(a.vertex(i));
  return out;
}

bool is_shared(const K::Point_3& p, const std::vector<K::Point_3>& shared) {
  return std::find(shared.begin(), shared.end(), p) != shared.end();
}

// Whether the exact intersection of `a` and `b` is no more than their shared corners: nothing, a
// shared corner, or the segment between two shared corners (their common edge).
bool meet_only_in_shared_corners(const K::Triangle_3& a, const K::Triangle_3& b) {
  const auto x = CGAL::intersection(a, b);
  if (!x) return true;
  const std::vector<K::Point_3> shared = shared_corners(a, b);
  if (const K::Point_3* p = boost::get<K::Point_3>(&*x)) return is_shared(*p, shared);
  if (const K::Segment_3* s = boost::get<K::Segment_3>(&*x))
    return is_shared(s->source(), shared) && is_shared(s->target(), shared);
  return false;  // a triangle or a polygon: they overlap in their plane
}

}  // namespace

std::vector<std::pair<uint32_t, uint32_t>> rational_self_intersections(const TriangleMesh& mesh) {
  std::vector<K::Triangle_3> triangles;
  std::vector<uint32_t> index;
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const auto point = [&](int k) {
      const Vec3& v = mesh.vertices[tri[k]];
      return K::Point_3(v.x, v.y, v.z);
    };
    K::Triangle_3 exact(point(0), point(1), point(2));
    if (exact.is_degenerate()) continue;
    triangles.push_back(exact);
    index.push_back(t);
  }
  std::vector<std::pair<uint32_t, uint32_t>> out;
  for (size_t i = 0; i < triangles.size(); ++i)
    for (size_t j = i + 1; j < triangles.size(); ++j)
      if (!meet_only_in_shared_corners(triangles[i], triangles[j])) out.push_back({index[i], index[j]});
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace csgeval::round::test
