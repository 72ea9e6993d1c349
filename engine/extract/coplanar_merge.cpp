#include "engine/extract/coplanar_merge.hpp"

#include <algorithm>
#include <cmath>

#include "engine/arrangement/cdt.hpp"
#include "engine/arrangement/planar_oracle.hpp"
#include "engine/arrangement/triangle_intersection.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::extract {

using arrangement::LazyPoint;
using arrangement::PlanarOracle;
using kernel::Sign;

namespace {

using Tri = std::array<uint32_t, 3>;

uint64_t edge_key(uint32_t a, uint32_t b) { return (uint64_t(a) << 32) | b; }

// The CDT oracle for a region: boundary vertices and a bounding triangle; constraints never cross.
struct RegionOracle : PlanarOracle {
  using PlanarOracle::PlanarOracle;
  int crossing(int, int) { throw arrangement::CdtError("region boundary edges cross"); }
};

bool same_plane(const arrangement::Soup& soup, uint32_t p, uint32_t q) {
  if (p == q) return true;
  const auto &P = soup.triangles[p].v, &Q = soup.triangles[q].v;
  for (int k = 0; k < 3; ++k) {
    if (Q[k] == P[0] || Q[k] == P[1] || Q[k] == P[2]) continue;  // a shared corner is in the plane
    if (kernel::orient3d(soup.corner(p, 0), soup.corner(p, 1), soup.corner(p, 2), soup.corner(q, k)) != Sign::Zero)
      return false;
  }
  return true;
}

// Re-triangulates one region; returns false when it cannot (then it is kept as it is).
// `uses[v]` counts the output triangles using vertex v: a vertex also used outside the region
// (a solid touching the face at that point) must stay.
bool retriangulate(const arrangement::Arrangement& arr, const std::vector<Tri>& region, uint32_t parent,
                   const std::vector<uint32_t>& uses, std::vector<Tri>& out) {
  // Only a vertex whose every triangle is in the region can go: most regions (a face cut once)
  // have none, and end here.
  std::vector<uint32_t> corners;  // every corner of the region, with repeats, sorted
  for (const Tri& t : region) corners.insert(corners.end(), t.begin(), t.end());
  std::sort(corners.begin(), corners.end());
  bool candidate = false;
  for (size_t i = 0; i < corners.size() && !candidate;) {
    size_t j = i;
    while (j < corners.size() && corners[j] == corners[i]) ++j;
    candidate = j - i == uses[corners[i]];
    i = j;
  }
  if (!candidate) return false;
  // Regions are small: sorted vectors instead of maps. Directed edges of the region; the
  // boundary ones are those whose reverse is not in it.
  std::vector<uint64_t> directed;
  for (const Tri& t : region)
    for (int k = 0; k < 3; ++k) directed.push_back(edge_key(t[k], t[(k + 1) % 3]));
  std::sort(directed.begin(), directed.end());
  auto has_edge = [&](uint32_t x, uint32_t y) { return std::binary_search(directed.begin(), directed.end(), edge_key(x, y)); };
  std::vector<std::pair<uint32_t, uint32_t>> boundary;
  std::vector<uint32_t> on_boundary;  // sorted, unique once complete
  for (const Tri& t : region)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = t[k], b = t[(k + 1) % 3];
      if (has_edge(b, a)) continue;
      boundary.push_back({a, b});
      on_boundary.push_back(a);
      on_boundary.push_back(b);
    }
  std::sort(on_boundary.begin(), on_boundary.end());
  on_boundary.erase(std::unique(on_boundary.begin(), on_boundary.end()), on_boundary.end());
  bool interior = false;
  std::vector<uint32_t> kept;  // interior vertices also used outside the region: they stay
  for (size_t i = 0; i < corners.size();) {
    size_t j = i;
    while (j < corners.size() && corners[j] == corners[i]) ++j;
    uint32_t v = corners[i];
    if (!std::binary_search(on_boundary.begin(), on_boundary.end(), v)) {
      if (j - i != uses[v])
        kept.push_back(v);  // (a solid touching the face at that point)
      else
        interior = true;
    }
    i = j;
  }
  if (!interior) return false;
  on_boundary.insert(on_boundary.end(), kept.begin(), kept.end());
  std::sort(on_boundary.begin(), on_boundary.end());

  const arrangement::Soup& soup = *arr.soup;
  Vec3 a = soup.corner(parent, 0), b = soup.corner(parent, 1), c = soup.corner(parent, 2);
  int axis = arrangement::dominant_axis(a, b, c);
  // Region triangles follow the output orientation; mirror so they are counter-clockwise.
  const Tri& t0 = region.front();
  Sign s = arrangement::orient2d(arr.vertices[t0[0]], arr.vertices[t0[1]], arr.vertices[t0[2]], axis);
  RegionOracle oracle(axis, s);
  // A bounding triangle around the region's projection.
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (uint32_t vertex : on_boundary) {
    const auto& box = arr.vertices[vertex].box();
    lo[0] = std::min(lo[0], box.c[u].lo);
    hi[0] = std::max(hi[0], box.c[u].hi);
    lo[1] = std::min(lo[1], box.c[v].lo);
    hi[1] = std::max(hi[1], box.c[v].hi);
  }
  auto [s0, s1, s2] = oracle.add_bounding_triangle(lo, hi);
  using Cdt = arrangement::ConstrainedDelaunay<RegionOracle>;
  Cdt cdt(oracle, s0, s1, s2, Cdt::kNone, Cdt::kNone, Cdt::kNone);
  std::vector<uint32_t> global(3, ~0u);  // CDT vertex -> arrangement vertex
  for (uint32_t vertex : on_boundary) {
    int p = oracle.add(&arr.vertices[vertex]);
    global.push_back(vertex);
    int got = cdt.insert_point(p);
    if (got != p) return false;  // two boundary vertices coincide: impossible, keep the region
  }
  // CDT vertex 3 + i is on_boundary[i].
  auto local = [&](uint32_t v) {
    return 3 + int(std::lower_bound(on_boundary.begin(), on_boundary.end(), v) - on_boundary.begin());
  };
  for (auto [x, y] : boundary) cdt.insert_constraint(local(x), local(y), 0);

  // Inside: left of a directed boundary edge; spread across unconstrained edges.
  const auto& tris = cdt.triangles();
  std::vector<int> inside(tris.size(), -1);
  std::vector<int> stack;
  for (size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      if (tris[i].c[k] == Cdt::kNone) continue;
      uint32_t x = global[tris[i].v[(k + 1) % 3]], y = global[tris[i].v[(k + 2) % 3]];
      int verdict = has_edge(x, y) && !has_edge(y, x) ? 1 : 0;
      if (inside[i] == -1) {
        inside[i] = verdict;
        stack.push_back(int(i));
      } else if (inside[i] != verdict && verdict == 1) {
        inside[i] = 1;
      }
    }
  while (!stack.empty()) {
    int i = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k) {
      int n = tris[i].n[k];
      if (n == Cdt::kNone || tris[i].c[k] != Cdt::kNone || inside[n] != -1) continue;
      inside[n] = inside[i];
      stack.push_back(n);
    }
  }
  std::vector<Tri> result;
  for (size_t i = 0; i < tris.size(); ++i) {
    if (inside[i] != 1) continue;
    Tri t;
    for (int k = 0; k < 3; ++k) {
      if (tris[i].v[k] < 3) return false;  // touches the bounding triangle: not a closed region
      t[k] = global[tris[i].v[k]];
    }
    result.push_back(t);
  }
  if (result.empty()) return false;
  out.insert(out.end(), result.begin(), result.end());
  return true;
}

}  // namespace

std::vector<std::array<uint32_t, 3>> merge_coplanar(const arrangement::Arrangement& arr, const std::vector<Tri>& triangles,
                                                    const std::vector<uint32_t>& faces) {
  auto parent = [&](uint32_t t) { return arr.faces[faces[t]].parent; };
  // Only re-triangulated faces carry scars; input triangles kept whole stay as they are.
  auto remeshed = [&](uint32_t t) { return arr.faces[faces[t]].remeshed; };
  // Directed edges of the output triangles, sorted, to find the neighbour across each edge of
  // a re-triangulated face: only edges between vertices of such faces are ever looked up.
  std::vector<char> near_remeshed(arr.vertices.size(), 0);
  for (uint32_t t = 0; t < triangles.size(); ++t)
    if (remeshed(t))
      for (uint32_t v : triangles[t]) near_remeshed[v] = 1;
  struct HalfEdge {
    uint64_t key;
    uint32_t triangle;
    bool operator<(const HalfEdge& o) const { return key < o.key || (key == o.key && triangle < o.triangle); }
  };
  std::vector<HalfEdge> half;
  for (uint32_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      if (near_remeshed[a] && near_remeshed[b]) half.push_back({edge_key(a, b), t});
    }
  std::sort(half.begin(), half.end());
  auto range = [&](uint64_t key) {
    auto lo = std::lower_bound(half.begin(), half.end(), HalfEdge{key, 0});
    auto hi = lo;
    while (hi != half.end() && hi->key == key) ++hi;
    return std::pair{lo, hi};
  };
  std::vector<uint32_t> uses(arr.vertices.size(), 0);
  for (const Tri& t : triangles)
    for (uint32_t v : t) ++uses[v];
  std::vector<char> seen(triangles.size(), 0);
  std::vector<Tri> out;
  out.reserve(triangles.size());
  std::vector<uint32_t> region, stack;  // reused from region to region
  std::vector<Tri> tris;
  for (uint32_t seed = 0; seed < triangles.size(); ++seed) {
    if (seen[seed]) continue;
    seen[seed] = 1;
    if (!remeshed(seed)) {
      out.push_back(triangles[seed]);
      continue;
    }
    region.assign(1, seed);
    stack.assign(1, seed);
    while (!stack.empty()) {
      uint32_t t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        uint32_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
        // Only across manifold edges of the output.
        auto [blo, bhi] = range(edge_key(b, a));
        auto [alo, ahi] = range(edge_key(a, b));
        if (bhi - blo != 1 || ahi - alo != 1) continue;
        uint32_t n = blo->triangle;
        if (seen[n] || !remeshed(n) || !same_plane(*arr.soup, parent(seed), parent(n))) continue;
        seen[n] = 1;
        region.push_back(n);
        stack.push_back(n);
      }
    }
    tris.clear();
    for (uint32_t t : region) tris.push_back(triangles[t]);
    bool merged = tris.size() > 1 && retriangulate(arr, tris, parent(seed), uses, out);
    if (!merged) out.insert(out.end(), tris.begin(), tris.end());
  }
  return out;
}

}  // namespace csgeval::extract
