#include "engine/mesh/mesh_checks.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <functional>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

#include "engine/mesh/edge_buckets.hpp"
#include "kernel/predicates.hpp"

namespace csgeval {

namespace {

// Vertex index -> index of the first vertex with the same coordinates.
std::vector<uint32_t> merged_vertices(const TriangleMesh& m) {
  std::vector<uint32_t> order(m.vertices.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return m.vertices[a] < m.vertices[b] || (m.vertices[a] == m.vertices[b] && a < b);
  });
  std::vector<uint32_t> rep(m.vertices.size());
  for (size_t i = 0; i < order.size(); ++i)
    rep[order[i]] = (i > 0 && m.vertices[order[i]] == m.vertices[order[i - 1]]) ? rep[order[i - 1]] : order[i];
  return rep;
}

}  // namespace

bool is_closed(const TriangleMesh& mesh) { return edges_cancel(mesh.triangles); }

bool edges_cancel(std::span<const Triangle> triangles) {
  const uint32_t vertices = vertex_bound(triangles);
  if (EdgeBuckets::dense(vertices, triangles.size())) {
    const EdgeBuckets buckets(triangles, vertices);
    return tbb::parallel_reduce(
        tbb::blocked_range<size_t>(0, vertices, 4096), true,
        [&](const tbb::blocked_range<size_t>& r, bool cancel) {
          buckets.edges_at(r.begin(), r.end(), [&](uint32_t first, uint32_t last) {
            long sum = 0;
            for (uint32_t i = first; i < last; ++i) sum += buckets.entries[i].forward ? 1 : -1;
            cancel &= sum == 0;
          });
          return cancel;
        },
        [](bool a, bool b) { return a && b; });
  }
  // (smaller index, larger index) with +1 / -1 by direction, sorted: each edge must sum to zero.
  std::vector<std::pair<uint64_t, int>> edges;
  edges.reserve(3 * triangles.size());
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      edges.push_back({uint64_t(std::min(a, b)) << 32 | std::max(a, b), a < b ? 1 : -1});
    }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    long sum = 0;
    size_t j = i;
    for (; j < edges.size() && edges[j].first == edges[i].first; ++j) sum += edges[j].second;
    if (sum != 0) return false;
    i = j;
  }
  return true;
}

size_t count_degenerate_triangles(const TriangleMesh& mesh) {
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, mesh.triangles.size(), 8192), size_t(0),
      [&](const tbb::blocked_range<size_t>& r, size_t n) {
        for (size_t i = r.begin(); i < r.end(); ++i) {
          const Triangle& t = mesh.triangles[i];
          if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
            ++n;
            continue;
          }
          n += kernel::collinear(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
        }
        return n;
      },
      std::plus<>());
}

size_t count_components(const TriangleMesh& mesh) {
  std::vector<uint32_t> rep = merged_vertices(mesh);
  std::vector<uint32_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const Triangle& t : mesh.triangles)
    for (int k = 1; k < 3; ++k) {
      uint32_t a = find(rep[t[0]]), b = find(rep[t[k]]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::set<uint32_t> roots;
  for (const Triangle& t : mesh.triangles) roots.insert(find(rep[t[0]]));
  return roots.size();
}

long euler_characteristic(const TriangleMesh& mesh) {
  std::vector<uint32_t> rep = merged_vertices(mesh);
  std::set<uint32_t> vertices;
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = rep[t[k]], b = rep[t[(k + 1) % 3]];
      vertices.insert(a);
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  return long(vertices.size()) - long(edges.size()) + long(mesh.triangles.size());
}

double signed_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (const Triangle& t : mesh.triangles)
    v += dot(mesh.vertices[t[0]], cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
  return v / 6;
}

double surface_area(const TriangleMesh& mesh) {
  double a = 0;
  for (const Triangle& t : mesh.triangles)
    a += norm(cross(mesh.vertices[t[1]] - mesh.vertices[t[0]], mesh.vertices[t[2]] - mesh.vertices[t[0]]));
  return a / 2;
}

TriangleMesh without_collapsed_triangles(const TriangleMesh& input) {
  TriangleMesh mesh;
  mesh.vertices = input.vertices;
  for (const Triangle& t : input.triangles)
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) mesh.triangles.push_back(t);
  return mesh;
}

}  // namespace csgeval
