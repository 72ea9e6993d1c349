#include "engine/extract/coplanar_merge.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/arrangement/cdt.hpp"
#include "engine/arrangement/planar_oracle.hpp"
#include "engine/arrangement/recipe_collinear.hpp"
#include "engine/arrangement/triangle_intersection.hpp"
#include "engine/mesh/edge_buckets.hpp"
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

// The directed boundary edges of a region (those whose reverse is not in it), sorted by key;
// `directed` is scratch.
void boundary_edges(const std::vector<Tri>& region, std::vector<uint64_t>& directed, std::vector<uint64_t>& boundary) {
  directed.clear();
  for (const Tri& t : region)
    for (int k = 0; k < 3; ++k) directed.push_back(edge_key(t[k], t[(k + 1) % 3]));
  std::sort(directed.begin(), directed.end());
  boundary.clear();
  for (uint64_t e : directed) {
    const uint64_t reverse = (e << 32) | (e >> 32);
    if (!std::binary_search(directed.begin(), directed.end(), reverse)) boundary.push_back(e);
  }
}

// Region r's triangles (members[starts[r] .. starts[r + 1]) of `triangles`) into `region`.
void region_triangles(const std::vector<Tri>& triangles, const std::vector<uint32_t>& members,
                      const std::vector<uint32_t>& starts, size_t r, std::vector<Tri>& region) {
  region.clear();
  for (uint32_t i = starts[r]; i < starts[r + 1]; ++i) region.push_back(triangles[members[i]]);
}

uint32_t from(uint64_t e) { return uint32_t(e >> 32); }
uint32_t to(uint64_t e) { return uint32_t(e); }

// Re-triangulates one region; returns false when it cannot (then it is kept as it is).
// `uses[v]` counts the output triangles using vertex v: a vertex also used outside the region
// (a solid touching the face at that point) must stay. Vertices flagged in `straight` leave
// the boundary: its two edges there become one (every region at such a vertex does the same).
// The region lies in the plane of soup triangle `parent`, projected along `axis`.
bool retriangulate(const arrangement::Arrangement& arr, const std::vector<Tri>& region, uint32_t parent, int axis,
                   const std::vector<uint32_t>& uses, const std::vector<char>& straight, std::vector<Tri>& out) {
  // Only a vertex whose every triangle is in the region can go: most regions (a face cut once)
  // have none, and end here.
  std::vector<uint32_t> corners;  // every corner of the region, with repeats, sorted
  for (const Tri& t : region) corners.insert(corners.end(), t.begin(), t.end());
  std::sort(corners.begin(), corners.end());
  bool candidate = false;
  for (size_t i = 0; i < corners.size() && !candidate;) {
    size_t j = i;
    while (j < corners.size() && corners[j] == corners[i]) ++j;
    candidate = j - i == uses[corners[i]] || straight[corners[i]];
    i = j;
  }
  if (!candidate) return false;
  // Regions are small: sorted vectors instead of maps. Boundary edges, with straight vertices
  // skipped (each has one edge out in this region).
  std::vector<uint64_t> directed, edges;
  boundary_edges(region, directed, edges);
  auto next_of = [&](uint32_t v) {
    return to(*std::lower_bound(edges.begin(), edges.end(), edge_key(v, 0)));
  };
  std::vector<std::pair<uint32_t, uint32_t>> boundary;
  std::vector<uint64_t> directed_boundary;  // the same, as sorted keys
  std::vector<uint32_t> on_boundary;  // sorted, unique once complete
  bool removed = false;
  for (uint64_t e : edges) {
    uint32_t a = from(e), b = to(e);
    if (straight[a]) {
      removed = true;
      continue;
    }
    while (straight[b]) b = next_of(b);
    boundary.push_back({a, b});
    directed_boundary.push_back(edge_key(a, b));
    on_boundary.push_back(a);
    on_boundary.push_back(b);
  }
  std::sort(directed_boundary.begin(), directed_boundary.end());
  auto is_boundary = [&](uint32_t x, uint32_t y) {
    return std::binary_search(directed_boundary.begin(), directed_boundary.end(), edge_key(x, y));
  };
  std::sort(on_boundary.begin(), on_boundary.end());
  on_boundary.erase(std::unique(on_boundary.begin(), on_boundary.end()), on_boundary.end());
  bool interior = removed;
  std::vector<uint32_t> kept;  // interior vertices also used outside the region: they stay
  for (size_t i = 0; i < corners.size();) {
    size_t j = i;
    while (j < corners.size() && corners[j] == corners[i]) ++j;
    uint32_t v = corners[i];
    if (!straight[v] && !std::binary_search(on_boundary.begin(), on_boundary.end(), v)) {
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
  // Region triangles follow the output orientation; mirror so they are counter-clockwise.
  const Tri& t0 = region.front();
  Sign s = arrangement::orient2d(arr.vertices[t0[0]], arr.vertices[t0[1]], arr.vertices[t0[2]], axis);
  RegionOracle oracle(axis, s, soup, parent);  // (every region vertex lies in parent's plane)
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
      int verdict = is_boundary(x, y) ? 1 : 0;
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

// The vertices that the merged regions (of two or more triangles each) can drop from their
// boundaries: every triangle at the vertex is in such a region, and in each such region the boundary passes the vertex
// once, straight (its neighbours there on one line through it, on either side), between the
// same two neighbours. Such a vertex is a point on an edge of the result where co-refinement
// cut a face's diagonal; the exact surface is the same without it (OpenSCAD's Nef result has no
// such vertex), and each region at it then joins the two edges into one. Region r lies in the
// plane of soup triangle `parents[r]`, projected along `axes[r]`.
std::vector<char> straight_vertices(const arrangement::Arrangement& arr, const std::vector<Tri>& triangles,
                                    const std::vector<uint32_t>& members, const std::vector<uint32_t>& starts,
                                    const std::vector<uint32_t>& parents, const std::vector<int>& axes,
                                    const std::vector<uint32_t>& uses) {
  const size_t n = arr.vertices.size(), region_count = starts.size() - 1;
  // Each region's straight boundary vertices with their neighbours, found side by side (blocks
  // of regions, each block's list in order).
  struct Straight {
    uint32_t v;
    uint64_t neighbours;  // (min, max)
  };
  constexpr size_t kBlock = 512;
  std::vector<std::vector<Straight>> found((region_count + kBlock - 1) / kBlock);
  tbb::parallel_for(size_t(0), found.size(), [&](size_t block) {
    std::vector<Tri> region;
    std::vector<uint64_t> directed, edges, reversed;
    for (size_t r = block * kBlock; r < std::min(region_count, (block + 1) * kBlock); ++r) {
      region_triangles(triangles, members, starts, r, region);
      // Boundary vertices with one edge out (edges sorted by their start) and one edge in.
      boundary_edges(region, directed, edges);
      reversed.clear();
      for (uint64_t e : edges) reversed.push_back(edge_key(to(e), from(e)));
      std::sort(reversed.begin(), reversed.end());
      for (size_t i = 0; i < edges.size(); ++i) {
        const uint32_t v = from(edges[i]);
        if ((i > 0 && from(edges[i - 1]) == v) || (i + 1 < edges.size() && from(edges[i + 1]) == v)) continue;
        auto in = std::lower_bound(reversed.begin(), reversed.end(), edge_key(v, 0));
        if (in == reversed.end() || from(*in) != v || (in + 1 != reversed.end() && from(*(in + 1)) == v)) continue;
        const uint32_t a = to(*in), b = to(edges[i]);  // a -> v -> b
        const LazyPoint &pa = arr.vertices[a], &pv = arr.vertices[v], &pb = arr.vertices[b];
        // In the region's plane, collinear in its projection is collinear (the exact zero most
        // often proven by the points' recipes: v where a's and b's line crosses a diagonal);
        // v between a and b.
        if (std::optional<Sign> o = arrangement::orient2d_filtered(pa, pv, pb, axes[r])) {
          if (*o != Sign::Zero) continue;
        } else if (!arrangement::recipes_prove_collinear(*arr.soup, parents[r], pa.key(), pv.key(), pb.key()) &&
                   arrangement::orient2d(pa, pv, pb, axes[r]) != Sign::Zero) {
          continue;
        }
        if (arrangement::lexicographic_compare(pa, pv) != arrangement::lexicographic_compare(pv, pb)) continue;
        found[block].push_back({v, edge_key(std::min(a, b), std::max(a, b))});
      }
    }
  });
  // Per vertex: its triangles in regions of two or more, those regions, and how many of them
  // found it straight between the same neighbours.
  std::vector<uint32_t> in_regions(n, 0), regions_at(n, 0), last_region(n, ~0u), straight_in(n, 0);
  for (size_t r = 0; r < region_count; ++r) {
    for (uint32_t i = starts[r]; i < starts[r + 1]; ++i)
      for (uint32_t v : triangles[members[i]]) {
        ++in_regions[v];
        if (last_region[v] != r) {
          last_region[v] = uint32_t(r);
          ++regions_at[v];
        }
      }
  }
  std::vector<uint64_t> neighbours(n, 0);  // the first region's pair at v
  std::vector<char> conflict(n, 0);
  for (const std::vector<Straight>& block : found)
    for (const Straight& f : block) {
      if (straight_in[f.v]++ == 0)
        neighbours[f.v] = f.neighbours;
      else if (neighbours[f.v] != f.neighbours)
        conflict[f.v] = 1;
    }
  std::vector<char> straight(n, 0);
  for (size_t v = 0; v < n; ++v)
    straight[v] = straight_in[v] > 0 && !conflict[v] && straight_in[v] == regions_at[v] && in_regions[v] == uses[v];
  return straight;
}

constexpr uint32_t kNoManifoldNeighbour = ~0u;

// For each edge slot of the triangles (3 * triangle + edge) where exactly two triangles share the
// edge, in opposite directions (a manifold edge), the other triangle's slot of it;
// kNoManifoldNeighbour elsewhere. Vertex indices below `vertex_count`.
std::vector<uint32_t> manifold_neighbours(const std::vector<Tri>& triangles, uint32_t vertex_count) {
  std::vector<uint32_t> neighbour(3 * triangles.size(), kNoManifoldNeighbour);
  const auto slot = [&](uint32_t t, uint32_t a, uint32_t b) {
    const Tri& tri = triangles[t];
    int k = 0;
    while (!((tri[k] == a && tri[(k + 1) % 3] == b) || (tri[k] == b && tri[(k + 1) % 3] == a))) ++k;
    return 3 * t + uint32_t(k);
  };
  if (EdgeBuckets::dense(vertex_count, triangles.size())) {
    // Each manifold edge's two slots written by the block of its smaller vertex.
    const EdgeBuckets buckets(triangles, vertex_count);
    tbb::parallel_for(tbb::blocked_range<uint32_t>(0, vertex_count, 4096), [&](const tbb::blocked_range<uint32_t>& range) {
      for (uint32_t v = range.begin(); v < range.end(); ++v)
        buckets.edges_at(v, v + 1, [&](uint32_t i, uint32_t j) {
          if (j - i != 2) return;
          const EdgeBuckets::Entry &e = buckets.entries[i], &f = buckets.entries[i + 1];
          if (e.forward == f.forward) return;
          const uint32_t a = slot(e.triangle, v, e.other), b = slot(f.triangle, v, e.other);
          neighbour[a] = b;
          neighbour[b] = a;
        });
    });
    return neighbour;
  }
  // Sparse indices: half-edges sorted by their undirected edge.
  struct HalfEdge {
    uint64_t edge;  // (min, max) of its ends
    uint32_t slot;  // 3 * triangle + edge
    bool operator<(const HalfEdge& o) const { return edge < o.edge || (edge == o.edge && slot < o.slot); }
  };
  std::vector<HalfEdge> half;
  half.reserve(3 * triangles.size());
  for (uint32_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      half.push_back({edge_key(std::min(a, b), std::max(a, b)), 3 * t + k});
    }
  tbb::parallel_sort(half.begin(), half.end());
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    while (j < half.size() && half[j].edge == half[i].edge) ++j;
    if (j - i == 2) {
      const uint32_t s = half[i].slot, r = half[i + 1].slot;
      if (triangles[s / 3][s % 3] != triangles[r / 3][r % 3]) {  // opposite directions
        neighbour[s] = r;
        neighbour[r] = s;
      }
    }
    i = j;
  }
  return neighbour;
}

}  // namespace

std::vector<std::array<uint32_t, 3>> merge_coplanar(const arrangement::Arrangement& arr, const std::vector<Tri>& triangles,
                                                    const std::vector<uint32_t>& faces) {
  auto parent = [&](uint32_t t) { return arr.faces[faces[t]].parent; };
  const std::vector<uint32_t> neighbour = manifold_neighbours(triangles, uint32_t(arr.vertices.size()));
  // Whether each manifold edge joins two triangles in one plane, found side by side, once per
  // edge (by its smaller slot); the flood fill below only reads the flags. (Serial, its plane
  // tests were most of the merge on outputs of millions of triangles.)
  std::vector<char> joins(neighbour.size(), 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, neighbour.size(), 3 * 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t a = r.begin(); a < r.end(); ++a) {
      const uint32_t b = neighbour[a];
      if (b == kNoManifoldNeighbour || b < a) continue;
      // The other triangle's corner off the shared edge in this one's plane: in double
      // arithmetic where all four are input vertices (most output triangles are input
      // triangles kept whole), else through the parents' input corners.
      const Tri &x = triangles[a / 3], &y = triangles[b / 3];
      const LazyPoint &p0 = arr.vertices[x[0]], &p1 = arr.vertices[x[1]], &p2 = arr.vertices[x[2]],
                      &q = arr.vertices[y[(b % 3 + 2) % 3]];
      if (p0.has_doubles() && p1.has_doubles() && p2.has_doubles() && q.has_doubles())
        joins[a] = joins[b] = kernel::orient3d(p0.doubles(), p1.doubles(), p2.doubles(), q.doubles()) == Sign::Zero;
      else
        joins[a] = joins[b] = same_plane(*arr.soup, parent(uint32_t(a / 3)), parent(b / 3));
    }
  });
  std::vector<uint32_t> uses(arr.vertices.size(), 0);
  for (const Tri& t : triangles)
    for (uint32_t v : t) ++uses[v];
  // The regions of two or more triangles, and the output order: each region at its first
  // triangle, every other triangle (alone in its plane) where it is. Input triangles kept whole
  // take part like re-triangulated ones: which triangles were cut depends on the partners the
  // co-refinement saw, which culling reduces, and the result must not (a rule that left whole
  // triangles out kept 2326 straight vertices in YAF_body4grommet's culled result that the
  // unculled one dropped); OpenSCAD's Nef result has no straight vertex on an input edge either.
  constexpr uint32_t kAlone = 1u << 31;  // (in `order`: a triangle index, not a region)
  std::vector<uint32_t> members, starts, order;  // region r: members[starts[r] .. starts[r + 1])
  std::vector<char> seen(triangles.size(), 0);
  std::vector<uint32_t> stack;
  for (uint32_t seed = 0; seed < triangles.size(); ++seed) {
    if (seen[seed]) continue;
    seen[seed] = 1;
    const size_t first = members.size();
    members.push_back(seed);
    stack.assign(1, seed);
    while (!stack.empty()) {
      uint32_t t = stack.back();
      stack.pop_back();
      for (uint32_t a = 3 * t; a < 3 * t + 3; ++a) {
        if (!joins[a]) continue;  // (only across manifold edges of the output)
        const uint32_t n = neighbour[a] / 3;
        if (seen[n]) continue;
        seen[n] = 1;
        members.push_back(n);
        stack.push_back(n);
      }
    }
    if (members.size() - first == 1) {
      members.pop_back();
      order.push_back(seed | kAlone);
      continue;
    }
    order.push_back(uint32_t(starts.size()));
    starts.push_back(uint32_t(first));
  }
  starts.push_back(uint32_t(members.size()));
  const size_t region_count = starts.size() - 1;

  std::vector<uint32_t> parents(region_count);
  std::vector<int> axes(region_count);
  for (size_t r = 0; r < region_count; ++r) {
    const uint32_t p = parents[r] = parent(members[starts[r]]);
    axes[r] = arrangement::dominant_axis(arr.soup->corner(p, 0), arr.soup->corner(p, 1), arr.soup->corner(p, 2));
  }
  std::vector<char> straight = straight_vertices(arr, triangles, members, starts, parents, axes, uses);
  // Each region re-triangulated; one that cannot be keeps its triangles, and then its straight
  // vertices too (in every region: both sides of an edge must keep the same vertices), so the
  // regions at them are done again. (Side by side: each region's result in its own slot, the
  // flags only read. A kept region's triangles are read from `triangles` at the end:
  // retriangulate adds nothing to its result when it fails.)
  std::vector<std::vector<Tri>> result(region_count);
  std::vector<char> pending(region_count, 1), kept(region_count, 0);
  for (;;) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, region_count, 64), [&](const tbb::blocked_range<size_t>& range) {
      std::vector<Tri> tris;
      for (size_t r = range.begin(); r < range.end(); ++r) {
        if (!pending[r]) continue;
        region_triangles(triangles, members, starts, r, tris);
        result[r].clear();
        kept[r] = !retriangulate(arr, tris, parents[r], axes[r], uses, straight, result[r]);
      }
    });
    std::vector<uint32_t> restored;
    for (size_t r = 0; r < region_count; ++r) {
      if (!pending[r]) continue;
      pending[r] = 0;
      if (!kept[r]) continue;
      for (uint32_t i = starts[r]; i < starts[r + 1]; ++i)
        for (uint32_t v : triangles[members[i]])
          if (straight[v]) {
            straight[v] = 0;
            restored.push_back(v);
          }
    }
    if (restored.empty()) break;
    std::sort(restored.begin(), restored.end());
    for (size_t r = 0; r < region_count; ++r)
      for (uint32_t i = starts[r]; i < starts[r + 1] && !pending[r]; ++i)
        for (uint32_t v : triangles[members[i]])
          if (std::binary_search(restored.begin(), restored.end(), v)) pending[r] = 1;
  }
  std::vector<Tri> out;
  out.reserve(triangles.size());
  for (uint32_t o : order) {
    if (o & kAlone) {
      out.push_back(triangles[o & ~kAlone]);
      continue;
    }
    if (!kept[o]) {
      out.insert(out.end(), result[o].begin(), result[o].end());
      continue;
    }
    for (uint32_t i = starts[o]; i < starts[o + 1]; ++i) out.push_back(triangles[members[i]]);
  }
  return out;
}

}  // namespace csgeval::extract
