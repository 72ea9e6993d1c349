#include "engine/mesh/shell_orientation.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <optional>

#include "engine/mesh/edge_buckets.hpp"
#include "kernel/big_float.hpp"
#include "kernel/predicates.hpp"

namespace csgeval {

namespace {

using K = CGAL::Epick;  // exact do_intersect: the broad phase misses no crossing
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
using kernel::Sign;

K::Point_3 point(const Vec3& v) { return {v.x, v.y, v.z}; }

struct Indexed {
  Triangles triangles;
  std::vector<uint32_t> source;  // mesh triangle of each
};

// The winding number at p of the shells other than `skip`, from the signed crossings of the
// segment p -> q (+1 where it leaves through a face's front); nullopt when the segment meets an
// edge or a vertex, or p or q lies in the plane of a triangle it meets.
std::optional<int> winding(const TriangleMesh& m, const Indexed& ix, const Tree& tree, const std::vector<size_t>& shell,
                           size_t skip, const Vec3& p, const Vec3& q) {
  std::vector<Primitive::Id> hits;
  tree.all_intersected_primitives(K::Segment_3(point(p), point(q)), std::back_inserter(hits));
  int w = 0;
  for (const Primitive::Id& id : hits) {
    const uint32_t source = ix.source[size_t(id - ix.triangles.begin())];
    if (shell[source] == skip) continue;
    const Triangle& t = m.triangles[source];
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const Sign sp = kernel::orient3d(a, b, c, p), sq = kernel::orient3d(a, b, c, q);
    if (sp == Sign::Zero || sq == Sign::Zero) return std::nullopt;
    if (sp == sq) continue;
    const Sign e[3] = {kernel::orient3d(p, q, a, b), kernel::orient3d(p, q, b, c), kernel::orient3d(p, q, c, a)};
    bool positive = false, negative = false, zero = false;
    for (Sign x : e) positive |= x == Sign::Positive, negative |= x == Sign::Negative, zero |= x == Sign::Zero;
    if (positive && negative) continue;  // the line misses the triangle
    if (zero) return std::nullopt;       // through one of its edges or vertices
    w += sp == Sign::Negative ? 1 : -1;
  }
  return w;
}

// The sign of the volume a shell bounds: in doubles when that is certain, else exactly.
Sign volume_sign(const TriangleMesh& m, const std::vector<uint32_t>& triangles) {
  const Vec3 o = m.vertices[m.triangles[triangles[0]][0]];
  double sum = 0, magnitude = 0;
  for (uint32_t t : triangles) {
    const Vec3 a = m.vertices[m.triangles[t][0]] - o, b = m.vertices[m.triangles[t][1]] - o,
               c = m.vertices[m.triangles[t][2]] - o;
    sum += dot(a, cross(b, c));
    magnitude += norm(a) * norm(b) * norm(c);
  }
  if (std::fabs(sum) > 1e-9 * magnitude) return sum > 0 ? Sign::Positive : Sign::Negative;
  using kernel::BigFloat;
  const BigFloat ox(o.x), oy(o.y), oz(o.z);
  BigFloat exact;
  for (uint32_t t : triangles) {
    BigFloat v[3][3];
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = m.vertices[m.triangles[t][k]];
      v[k][0] = BigFloat(p.x) - ox, v[k][1] = BigFloat(p.y) - oy, v[k][2] = BigFloat(p.z) - oz;
    }
    exact += v[0][0] * (v[1][1] * v[2][2] - v[1][2] * v[2][1]) - v[0][1] * (v[1][0] * v[2][2] - v[1][2] * v[2][0]) +
             v[0][2] * (v[1][0] * v[2][1] - v[1][1] * v[2][0]);
  }
  return exact.sign();
}

size_t find(std::vector<size_t>& parent, size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::vector<size_t> triangle_shells(const TriangleMesh& m) {
  std::vector<size_t> parent(m.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  // Triangles that share an edge join; each set's root is its smallest triangle.
  const auto join = [&](size_t a, size_t b) {
    a = find(parent, a), b = find(parent, b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  const EdgeBuckets buckets(m.triangles, uint32_t(m.vertices.size()));
  buckets.for_each_edge([&](uint32_t first, uint32_t last) {
    for (uint32_t i = first + 1; i < last; ++i) join(buckets.entries[first].triangle, buckets.entries[i].triangle);
  });
  // Roots read side by side once every join is made (no compression: nothing written but `shell`).
  std::vector<size_t> shell(parent.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, parent.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t t = r.begin(); t < r.end(); ++t) {
      size_t x = t;
      while (parent[x] != x) x = parent[x];
      shell[t] = x;
    }
  });
  return shell;
}

size_t misoriented_shells(const TriangleMesh& mesh) {
  if (mesh.empty()) return 0;
  const std::vector<size_t> shell = triangle_shells(mesh);
  const size_t shells = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, shell.size(), 4096), size_t(0),
      [&](const tbb::blocked_range<size_t>& r, size_t n) {
        for (size_t t = r.begin(); t < r.end(); ++t) n += shell[t] == t;
        return n;
      },
      std::plus<>());
  if (shells == 1) return 0;  // one closed shell without self-intersections bounds a solid
  // Each shell's largest triangle is where it is probed.
  std::map<size_t, std::pair<double, uint32_t>> largest;
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    const double area = norm(cross(mesh.vertices[tri[1]] - mesh.vertices[tri[0]], mesh.vertices[tri[2]] - mesh.vertices[tri[0]]));
    auto [it, inserted] = largest.emplace(shell[t], std::pair{area, t});
    if (!inserted && area > it->second.first) it->second = {area, t};
  }
  if (largest.size() == 1) return 0;  // one closed shell without self-intersections bounds a solid
  Indexed ix;
  Vec3 lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const Vec3& v : mesh.vertices)
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], v[i]), hi[i] = std::max(hi[i], v[i]);
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    K::Triangle_3 k(point(mesh.vertices[tri[0]]), point(mesh.vertices[tri[1]]), point(mesh.vertices[tri[2]]));
    if (k.is_degenerate()) continue;
    ix.triangles.push_back(k);
    ix.source.push_back(t);
  }
  Tree tree(ix.triangles.begin(), ix.triangles.end());
  const double far = 4 * (norm(hi - lo) + 1);
  std::map<size_t, std::vector<uint32_t>> members;
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) members[shell[t]].push_back(t);
  size_t bad = 0;
  for (const auto& [s, best] : largest) {
    const Triangle& tri = mesh.triangles[best.second];
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    // A point of the shell; the other shells' winding number there must be 0 around a solid
    // and 1 around a cavity.
    const Vec3 p = (1.0 / 3) * (a + b + c);
    static constexpr double kDirections[4][3] = {
        {0.5773502691896258, 0.3779644730092272, 0.7237468644557459},
        {-0.31234752377721214, 0.8427009716003845, 0.4387058289417541},
        {0.7071067811865476, -0.5477225575051661, -0.4472135954999579},
        {-0.2672612419124244, -0.5345224838248488, 0.8017837257372732}};
    std::optional<int> w;
    for (const auto& d : kDirections) {
      w = winding(mesh, ix, tree, shell, s, p, p + far * Vec3{d[0], d[1], d[2]});
      if (w) break;
    }
    if (!w) continue;  // undecided (the point lies on another shell): not counted
    const Sign orientation = volume_sign(mesh, members[s]);
    const int expected = orientation == Sign::Positive ? 0 : 1;
    if (orientation == Sign::Zero || *w != expected) ++bad;
  }
  return bad;
}

}  // namespace csgeval
