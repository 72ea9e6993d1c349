// The path of a PolySet into a CGAL boolean in OpenSCAD 2021.01
// (cgalutils.cc createNefPolyhedronFromPolySet, cgalutils-polyhedron.cc CGAL_Build_PolySet).
#include <algorithm>
#include <cstring>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "engine/geometry/exact_hull_3d.hpp"
#include "engine/geometry/grid.hpp"
#include "engine/geometry/operations.hpp"
#include "engine/geometry/planarity.hpp"
#include "engine/mesh/vertex_bucket_sort.hpp"

namespace csgeval::geometry {
namespace {

struct Vec3Hash {
  size_t operator()(const Vec3& v) const {
    auto bits = [](double d) {
      uint64_t u;
      std::memcpy(&u, &d, 8);
      return d == 0 ? 0 : u;  // +0 and -0 are the same point
    };
    uint64_t h = bits(v.x) * 0x9E3779B97F4A7C15ull;
    h ^= bits(v.y) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= bits(v.z) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return size_t(h);
  }
};

uint64_t edge_key(uint32_t a, uint32_t b) { return (uint64_t(a) << 32) | b; }

// Indexed triangles with one vertex per distinct position.
class MeshBuilder {
 public:
  uint32_t vertex(const Vec3& p) {
    auto [it, inserted] = index_.emplace(p, uint32_t(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back(p);
    return it->second;
  }
  // CGAL's Polyhedron_incremental_builder_3::test_facet: a face that would reuse a directed edge
  // is left out (silently, in OpenSCAD); the others are accepted and their edges taken.
  bool accept_face(std::span<const Vec3> face) {
    std::vector<uint32_t> idx;
    for (const Vec3& p : face) {
      const uint32_t i = vertex(p);
      if (idx.empty() || idx.back() != i) idx.push_back(i);
    }
    if (idx.size() > 1 && idx.front() == idx.back()) idx.pop_back();
    if (idx.size() < 3) return false;
    for (size_t k = 0; k < idx.size(); ++k)
      if (edges_.count(edge_key(idx[k], idx[(k + 1) % idx.size()]))) return false;
    for (size_t k = 0; k < idx.size(); ++k) edges_.insert(edge_key(idx[k], idx[(k + 1) % idx.size()]));
    return true;
  }
  void triangle(uint32_t a, uint32_t b, uint32_t c) {
    if (a != b && b != c && a != c) mesh_.triangles.push_back({a, b, c});
  }
  TriangleMesh take() { return std::move(mesh_); }

 private:
  TriangleMesh mesh_;
  std::unordered_map<Vec3, uint32_t, Vec3Hash> index_;
  std::unordered_set<uint64_t> edges_;
};

// Why CGAL's Polyhedron builder + is_closed() would refuse the mesh: an edge used twice in one
// direction, an edge without its opposite, or a vertex whose faces form more than one fan.
std::string closedness_problem(const TriangleMesh& m) {
  // Each corner v of triangle (v, x, y) as (x, y) in v's bucket: v's directed edge to x, and v's
  // link going x -> y. Buckets sorted by x (vertex_bucket_sort.hpp).
  struct Corner {
    uint32_t x, y;
  };
  const uint32_t n = uint32_t(m.vertices.size());
  const auto by_x = [](const Corner& a, const Corner& b) { return a.x < b.x; };
  const VertexBuckets<Corner> buckets = bucket_by_vertex<Corner>(
      n,
      [&](auto emit) {
        for (const Triangle& t : m.triangles)
          for (int k = 0; k < 3; ++k) emit(t[k], Corner{t[(k + 1) % 3], t[(k + 2) % 3]});
      },
      by_x);
  const std::vector<uint32_t>& start = buckets.start;
  const std::vector<Corner>& corners = buckets.items;
  // The corner of v whose edge goes to x, or nullptr.
  const auto find = [&](uint32_t v, uint32_t x) -> const Corner* {
    const auto first = corners.begin() + start[v], last = corners.begin() + start[v + 1];
    const auto it = std::lower_bound(first, last, Corner{x, 0}, by_x);
    return it != last && it->x == x ? &*it : nullptr;
  };
  for (uint32_t v = 0; v < n; ++v)
    for (uint32_t i = start[v] + 1; i < start[v + 1]; ++i)
      if (corners[i].x == corners[i - 1].x) return "an edge is used twice in the same direction";
  for (uint32_t v = 0; v < n; ++v)
    for (uint32_t i = start[v]; i < start[v + 1]; ++i)
      if (!find(corners[i].x, v)) return "The given mesh is not closed!";
  // Every edge once each way: each link is a permutation of the neighbours; one fan is one cycle.
  for (uint32_t v = 0; v < n; ++v) {
    const size_t size = start[v + 1] - start[v];
    if (size == 0) continue;
    const uint32_t first = corners[start[v]].x;
    uint32_t cur = first;
    size_t steps = 0;
    do {
      const Corner* c = find(v, cur);
      if (!c) return "a vertex is not manifold (its faces form several fans)";
      cur = c->y;
      ++steps;
    } while (cur != first && steps <= size);
    if (steps != size) return "a vertex is not manifold (its faces form several fans)";
  }
  return {};
}

}  // namespace

BooleanOperand to_boolean_operand(const PolySet& ps, bool snap_to_grid) {
  BooleanOperand out;
  if (ps.empty()) return out;
  PolySet psq = ps;
  if (snap_to_grid) quantize_vertices(psq);
  // The convexity test runs on a tessellated copy (non-planar faces fool it otherwise); a PolySet
  // flagged convex skips the test, and needs the copy only if it were not.
  PolySet ps_tri;
  const bool flagged = psq.convex == Convexity::kConvex || psq.empty();
  if (!flagged) ps_tri = tessellate_faces(psq);
  if (flagged || is_convex(ps_tri)) {
    out.convex_hull = true;
    // createNefPolyhedronFromPolySet: CGAL's hull of the snapped points, nothing for 3 distinct
    // points or fewer (OpenSCAD counts repeats: a flat Nef of one triangle, no volume either).
    Hull3 hull = exact_hull_3d(psq.points);
    if (hull.distinct_points > 3) out.mesh = std::move(hull.mesh);
    return out;
  }
  // CGAL's Nef construction asserts on a face of > 3 vertices that is not exactly planar; OpenSCAD
  // then retries with the tessellated copy (float vertices, snapped again by the builder).
  bool planar = true;
  for (size_t i = 0; i < psq.polygon_count() && planar; ++i) planar = is_exactly_planar(psq.polygon(i));
  MeshBuilder b;
  size_t skipped = 0;
  if (planar) {
    std::vector<std::array<uint32_t, 3>> tris;
    for (size_t i = 0; i < psq.polygon_count(); ++i) {
      auto f = psq.polygon(i);
      if (!b.accept_face(f)) {
        ++skipped;
        continue;
      }
      tris.clear();
      triangulate_polygon(f, tris);
      for (const auto& t : tris) b.triangle(b.vertex(f[t[0]]), b.vertex(f[t[1]]), b.vertex(f[t[2]]));
    }
  } else {
    out.nonplanar_fallback = true;
    Grid3 grid;
    for (size_t i = 0; i < ps_tri.polygon_count(); ++i) {
      auto f = ps_tri.polygon(i);
      Vec3 v[3] = {f[0], f[1], f[2]};
      // The builder visits each polygon's vertices in reverse order.
      if (snap_to_grid)
        for (int k = 2; k >= 0; --k) grid.align(v[k]);
      if (!b.accept_face(std::span<const Vec3>(v, 3))) {
        ++skipped;
        continue;
      }
      b.triangle(b.vertex(v[0]), b.vertex(v[1]), b.vertex(v[2]));
    }
  }
  out.mesh = b.take();
  out.note = closedness_problem(out.mesh);
  out.openscad_drops = !out.note.empty();
  if (skipped) out.note += (out.note.empty() ? "" : "; ") + std::to_string(skipped) + " face(s) left out as CGAL's builder does (an edge used twice)";
  return out;
}

}  // namespace csgeval::geometry
