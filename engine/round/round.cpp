#include "engine/round/round.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

#include "engine/extract/extract.hpp"
#include "engine/mesh/block_scan.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "engine/round/self_intersections.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::round {

using kernel::Sign;
using PairList = std::vector<std::pair<uint32_t, uint32_t>>;

namespace {

// For collinear distinct a, b, c: is c strictly between a and b?
bool between(Vec3 a, Vec3 b, Vec3 c) {
  for (int k = 0; k < 3; ++k)
    if (a[k] != b[k]) return (a[k] < c[k] && c[k] < b[k]) || (b[k] < c[k] && c[k] < a[k]);
  return false;
}

// Merges equal coordinates and drops triangles with a repeated vertex. A vertex that absorbed
// a moved one counts as moved (its triangles changed). Unmoved vertices are distinct (they
// were distinct before), so only coordinates of moved vertices can repeat.
void merge_equal_vertices(TriangleMesh& m, std::vector<char>& moved, RoundStats& stats) {
  for (Vec3& p : m.vertices) p = {p.x + 0.0, p.y + 0.0, p.z + 0.0};  // -0 is 0
  std::vector<uint32_t> order;
  for (uint32_t v = 0; v < m.vertices.size(); ++v)
    if (moved[v]) order.push_back(v);
  auto less = [&](uint32_t a, uint32_t b) {
    return m.vertices[a] < m.vertices[b] || (m.vertices[a] == m.vertices[b] && a < b);
  };
  tbb::parallel_sort(order.begin(), order.end(), less);  // (a total order: the same result)
  // The unmoved vertices at a moved one's coordinates join its run.
  if (!order.empty()) {
    // (Searched side by side: millions of unmoved vertices, each a binary search.)
    const size_t moved_count = order.size();
    std::vector<char> joins(m.vertices.size(), 0);
    tbb::parallel_for(tbb::blocked_range<uint32_t>(0, uint32_t(m.vertices.size()), 4096), [&](const tbb::blocked_range<uint32_t>& r) {
      for (uint32_t v = r.begin(); v < r.end(); ++v) {
        if (moved[v]) continue;
        auto it = std::lower_bound(order.begin(), order.begin() + moved_count, v, [&](uint32_t a, uint32_t b) {
          return m.vertices[a] < m.vertices[b];
        });
        joins[v] = it != order.begin() + moved_count && m.vertices[*it] == m.vertices[v];
      }
    });
    const std::vector<uint32_t> joined = pack_flagged(joins, [](size_t v) { return uint32_t(v); });
    order.insert(order.end(), joined.begin(), joined.end());
    tbb::parallel_sort(order.begin(), order.end(), less);  // (a total order: the same result)
  }
  // Each run of equal coordinates becomes its first vertex (in index order: stable output).
  std::vector<uint32_t> keep_as(m.vertices.size());
  for (uint32_t v = 0; v < keep_as.size(); ++v) keep_as[v] = v;
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && m.vertices[order[j]] == m.vertices[order[i]]) ++j;
    char any_moved = 0;
    for (size_t k = i; k < j; ++k) {
      keep_as[order[k]] = order[i];
      any_moved |= moved[order[k]];
    }
    if (j - i > 1) moved[order[i]] = any_moved;
    i = j;
  }
  std::vector<uint32_t> remap(m.vertices.size(), ~0u);
  std::vector<Vec3> vertices;
  std::vector<char> moved_out;
  vertices.reserve(m.vertices.size());
  moved_out.reserve(m.vertices.size());
  for (uint32_t v = 0; v < m.vertices.size(); ++v) {
    if (keep_as[v] != v) continue;
    remap[v] = uint32_t(vertices.size());
    vertices.push_back(m.vertices[v]);
    moved_out.push_back(moved[v]);
  }
  for (uint32_t v = 0; v < m.vertices.size(); ++v) remap[v] = remap[keep_as[v]];
  stats.merged_vertices += m.vertices.size() - vertices.size();
  moved = std::move(moved_out);
  std::vector<Triangle> tris;
  tris.reserve(m.triangles.size());
  for (Triangle t : m.triangles) {
    for (uint32_t& v : t) v = remap[v];
    if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) tris.push_back(t);
  }
  m.vertices = std::move(vertices);
  m.triangles = std::move(tris);
}

// Flat triangles (a, b, c) with c inside edge a b: split the neighbour across b a at c, which
// is the flip of a b. Keeps the mesh closed.
void flip_flat_triangles(TriangleMesh& m, std::vector<char>& moved, RoundStats& stats) {
  // Only triangles with a moved vertex can have become flat.
  auto flat = [&](const Triangle& t) {
    if (!moved[t[0]] && !moved[t[1]] && !moved[t[2]]) return false;
    return kernel::collinear(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
  };
  if (std::none_of(m.triangles.begin(), m.triangles.end(), flat)) return;
  for (int round = 0; round < 64; ++round) {
    std::multimap<std::pair<uint32_t, uint32_t>, uint32_t> by_edge;
    for (uint32_t t = 0; t < m.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) by_edge.insert({{m.triangles[t][k], m.triangles[t][(k + 1) % 3]}, t});
    std::vector<char> dead(m.triangles.size(), 0);
    std::vector<Triangle> added;
    bool changed = false;
    for (uint32_t t = 0; t < m.triangles.size(); ++t) {
      if (dead[t]) continue;
      Triangle tri = m.triangles[t];
      Vec3 p[3] = {m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]};
      if (!kernel::collinear(p[0], p[1], p[2])) continue;
      // Rotate so that the middle vertex is last: tri = (a, b, c), c between a and b.
      int mid = between(p[1], p[2], p[0]) ? 0 : between(p[2], p[0], p[1]) ? 1 : 2;
      uint32_t a = tri[(mid + 1) % 3], b = tri[(mid + 2) % 3], c = tri[mid];
      auto range = by_edge.equal_range({b, a});
      uint32_t twin = ~0u;
      for (auto it = range.first; it != range.second; ++it)
        if (!dead[it->second] && it->second != t) twin = it->second;
      if (twin == ~0u) continue;  // neighbour changed this round: next round
      Triangle tw = m.triangles[twin];
      int k = tw[0] == b ? 0 : tw[1] == b ? 1 : 2;  // tw = (b, a, d) after rotation
      uint32_t d = tw[(k + 2) % 3];
      dead[t] = dead[twin] = 1;
      changed = true;
      ++stats.flips;
      if (d == c) continue;  // two flat triangles back to back: both go
      added.push_back({b, c, d});
      added.push_back({c, a, d});
      for (uint32_t v : {a, b, c, d}) moved[v] = 1;  // new triangles: check them
    }
    if (!changed) return;
    std::vector<Triangle> next;
    for (uint32_t t = 0; t < m.triangles.size(); ++t)
      if (!dead[t]) next.push_back(m.triangles[t]);
    next.insert(next.end(), added.begin(), added.end());
    m.triangles = std::move(next);
  }
}

void clean(TriangleMesh& m, std::vector<char>& moved, RoundStats& stats) {
  merge_equal_vertices(m, moved, stats);
  flip_flat_triangles(m, moved, stats);
}

// Nearest doubles; `moved` flags the vertices whose exact position is not doubles (not input
// vertices nor constructed at doubles: those stay exactly where the arrangement put them).
TriangleMesh rounded(const arrangement::Arrangement& arr, const std::vector<std::array<uint32_t, 3>>& triangles,
                     std::vector<char>& moved, RoundStats& stats) {
  TriangleMesh m;
  moved.clear();
  // The vertices used, numbered in the arrangement's order: one pass through its vertex
  // table in memory order instead of a jump per first use.
  constexpr uint32_t kUnused = ~0u, kUsed = ~1u;
  std::vector<uint32_t> index(arr.vertices.size(), kUnused);
  for (const auto& t : triangles)
    for (uint32_t v : t) index[v] = kUsed;
  std::vector<uint32_t> used;
  for (uint32_t v = 0; v < index.size(); ++v) {
    if (index[v] != kUsed) continue;
    index[v] = uint32_t(used.size());
    used.push_back(v);
  }
  // Each used point rounded on its own (constructed ones through their exact coordinates).
  m.vertices.resize(used.size());
  moved.resize(used.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, used.size(), 1024), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) {
      const arrangement::LazyPoint& p = arr.vertices[used[i]];
      m.vertices[i] = arrangement::nearest_doubles(p);
      moved[i] = !p.has_doubles();  // at its exact position otherwise
    }
  });
  m.triangles.resize(triangles.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, triangles.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) {
      const auto& t = triangles[i];
      m.triangles[i] = {index[t[0]], index[t[1]], index[t[2]]};
    }
  });
  clean(m, moved, stats);
  return m;
}

// The exact self-union of a closed double mesh, rounded again. The mesh is the engine's own
// result: when it is not closed, that is a bug upstream, never the user's operand -- reported as
// such (a NotClosedError escaping would read as "operand 0 not closed" and drop a user's leaf).
// `crossing`, when known: every pair of triangles that meets beyond corners or an edge it shares
// (find_self_intersections over a mesh whose other pairs are known not to); only those are
// intersected. The result's triangles at exact doubles are pieces of the exact union's boundary,
// which does not cross itself: `moved` flags, as for the first rounding, the other vertices.
TriangleMesh self_union(const TriangleMesh& m, const PairList* crossing, std::vector<char>& moved, RoundStats& stats) {
  arrangement::Arrangement arr;
  arrangement::ArrangementOptions options;
  options.only_pairs = crossing;
  try {
    arr = arrangement::build_arrangement(std::span<const TriangleMesh>(&m, 1), options);
  } catch (const arrangement::NotClosedError& e) {
    throw RoundingError(std::string("the exact result is not closed (") + e.what() + ")");
  }
  auto tris = extract::extract_boundary(arr, [](const arrangement::WindingVector& w) { return w[0] > 0; });
  return rounded(arr, tris, moved, stats);
}

}  // namespace

TriangleMesh round_vertices(const arrangement::Arrangement& arr, const std::vector<std::array<uint32_t, 3>>& triangles,
                            RoundStats* stats_out) {
  RoundStats local;
  std::vector<char> moved;
  return rounded(arr, triangles, moved, stats_out ? *stats_out : local);
}

TriangleMesh round_solid(const arrangement::Arrangement& arr, const std::vector<std::array<uint32_t, 3>>& triangles,
                         RoundStats* stats_out) {
  RoundStats local;
  RoundStats& stats = stats_out ? *stats_out : local;
  std::vector<char> moved;
  TriangleMesh m = rounded(arr, triangles, moved, stats);
  for (int pass = 0; pass < 8; ++pass) {
    PairList crossing = find_self_intersections(m, &moved);
    size_t degenerate = count_degenerate_triangles(m);
    if (crossing.empty() && degenerate == 0) return m;
    ++stats.repair_passes;
    if (pass > 0) {
      // Coarser coordinates for the vertices of crossing triangles (Zhou 6.1).
      std::set<uint32_t> coarse;
      for (auto [a, b] : crossing)
        for (uint32_t t : {a, b})
          for (uint32_t v : m.triangles[t]) coarse.insert(v);
      for (uint32_t v : coarse) {
        for (int k = 0; k < 3; ++k) m.vertices[v][k] = double(float(m.vertices[v][k]));
        moved[v] = 1;
      }
      clean(m, moved, stats);
      // (Moved vertices, renumbered triangles: the pairs that now cross.)
      crossing = find_self_intersections(m, &moved);
      degenerate = count_degenerate_triangles(m);
    }
    // Degenerate triangles are left out of the crossing pairs: then every pair is intersected.
    m = self_union(m, degenerate == 0 ? &crossing : nullptr, moved, stats);
  }
  throw RoundingError("could not round the exact result to a valid double-precision mesh");
}

}  // namespace csgeval::round
