#include "engine/compile/provenance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace csgeval::compile {

namespace {

using K = CGAL::Epick;  // exact degeneracy test: long thin slivers stay
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 point(const Vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

std::vector<uint32_t> face_leaves(const TriangleMesh& result, const Compiled& compiled,
                                  std::vector<uint32_t>* leaf_triangle) {
  std::vector<uint32_t> out(result.triangles.size(), kNoLeaf);
  if (leaf_triangle) leaf_triangle->assign(result.triangles.size(), kNoLeaf);
  Triangles triangles;
  std::vector<uint32_t> leaf_of, triangle_of;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (uint32_t l = 0; l < compiled.meshes.size(); ++l)
    for (uint32_t ti = 0; ti < compiled.meshes[l].triangles.size(); ++ti) {
      const Triangle& t = compiled.meshes[l].triangles[ti];
      K::Triangle_3 k(point(compiled.meshes[l].vertices[t[0]]), point(compiled.meshes[l].vertices[t[1]]),
                      point(compiled.meshes[l].vertices[t[2]]));
      if (k.is_degenerate()) continue;
      triangles.push_back(k);
      leaf_of.push_back(l);
      triangle_of.push_back(ti);
      for (uint32_t v : t)
        for (int i = 0; i < 3; ++i)
          lo[i] = std::min(lo[i], compiled.meshes[l].vertices[v][i]), hi[i] = std::max(hi[i], compiled.meshes[l].vertices[v][i]);
    }
  if (triangles.empty()) return out;
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();
  const double tolerance = 1e-9 * norm(hi - lo);
  for (size_t t = 0; t < result.triangles.size(); ++t) {
    const Triangle& tri = result.triangles[t];
    const Vec3 c = (1.0 / 3) * (result.vertices[tri[0]] + result.vertices[tri[1]] + result.vertices[tri[2]]);
    const auto [nearest, id] = tree.closest_point_and_primitive(point(c));
    if (std::sqrt(CGAL::squared_distance(nearest, point(c))) <= tolerance) {
      out[t] = leaf_of[size_t(id - triangles.begin())];
      if (leaf_triangle) (*leaf_triangle)[t] = triangle_of[size_t(id - triangles.begin())];
    }
  }
  return out;
}

std::vector<const Provenance*> face_provenance(const TriangleMesh& result, const Compiled& compiled) {
  std::vector<uint32_t> leaf_triangle;
  const std::vector<uint32_t> leaves = face_leaves(result, compiled, &leaf_triangle);
  std::vector<const Provenance*> out(leaves.size(), nullptr);
  for (size_t t = 0; t < leaves.size(); ++t) {
    const uint32_t l = leaves[t];
    if (l == kNoLeaf) continue;
    out[t] = &compiled.provenance[l];
    if (l < compiled.triangle_provenance.size() && leaf_triangle[t] < compiled.triangle_provenance[l].size())
      out[t] = &compiled.triangle_provenance[l][leaf_triangle[t]];
  }
  return out;
}

std::vector<std::optional<Rgba>> face_colors(const TriangleMesh& result, const Compiled& compiled) {
  std::vector<std::optional<Rgba>> out;
  for (const Provenance* p : face_provenance(result, compiled)) out.push_back(p ? p->color : std::nullopt);
  return out;
}

}  // namespace csgeval::compile
