#include "engine/round/self_intersections.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/pair_filter.hpp"
#include "engine/arrangement/soup.hpp"
#include "engine/arrangement/triangle_intersection.hpp"
#include "engine/mesh/block_scan.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::round {

using namespace arrangement;

namespace {

Box3 triangle_box(const TriangleMesh& mesh, const Triangle& t) {
  Box3 b;
  for (int k = 0; k < 3; ++k) {
    double x = mesh.vertices[t[0]][k], y = mesh.vertices[t[1]][k], z = mesh.vertices[t[2]][k];
    b.lo[k] = std::min({x, y, z});
    b.hi[k] = std::max({x, y, z});
  }
  return b;
}

// Whether two triangles have the same three corners (in any order).
template <typename Corners>
bool same_corners(const Corners& a, const Corners& b) {
  return std::is_permutation(std::begin(a), std::end(a), std::begin(b));
}

// True when the triangles meet at most in vertices they share (by index) or in an edge they
// share, decided in a projection: a line through an edge of one has the other's corners on
// its other side or on it, and those on it are that edge's own ends. The closed projected
// triangles then meet only in those ends (or that edge), and, as the projection is one to
// one on each non-degenerate projected triangle, so do the triangles. Exact 2D predicates on
// well-separated points: this settles most pairs of neighbours without a 3D test.
bool separated_in_projection(const TriangleMesh& mesh, const Triangle& t, const Triangle& u) {
  if (same_corners(t, u)) return false;  // one on the other: not separated by any edge
  Vec3 tp[3] = {mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]};
  Vec3 up[3] = {mesh.vertices[u[0]], mesh.vertices[u[1]], mesh.vertices[u[2]]};
  // Any projection in which both triangles are non-degenerate will do: roughly t's dominant.
  Vec3 n = cross(tp[1] - tp[0], tp[2] - tp[0]);
  int axis = std::fabs(n.x) >= std::fabs(n.y) ? (std::fabs(n.x) >= std::fabs(n.z) ? 0 : 2)
                                              : (std::fabs(n.y) >= std::fabs(n.z) ? 1 : 2);
  // Each triangle's orientation in the projection is the side of its third corner from every
  // edge (cyclic order); degenerate projections are left to the 3D test.
  kernel::Sign t_side = kernel::orient2d(tp[0], tp[1], tp[2], axis), u_side = kernel::orient2d(up[0], up[1], up[2], axis);
  if (t_side == kernel::Sign::Zero || u_side == kernel::Sign::Zero) return false;
  auto separates = [&](const Triangle& a, const Vec3* ap, kernel::Sign own, const Triangle& b, const Vec3* bp) {
    for (int e = 0; e < 3; ++e) {
      int i = e, j = (e + 1) % 3;
      bool ok = true;
      for (int c = 0; c < 3 && ok; ++c) {
        if (b[c] == a[i] || b[c] == a[j]) continue;  // the edge's own end
        kernel::Sign s = kernel::orient2d(ap[i], ap[j], bp[c], axis);
        ok = s != kernel::Sign::Zero && s != own;
      }
      if (ok) return true;
    }
    return false;
  };
  return separates(t, tp, t_side, u, up) || separates(u, up, u_side, t, tp);
}

// Candidate pairs of mesh triangles (i < j) whose boxes meet and that a projection does not
// separate: all of them, or those where a triangle has a moved vertex (a tree of the few
// moved ones traversed against a tree of the triangles whose boxes meet theirs).
PairList candidate_pairs(const TriangleMesh& mesh, const std::vector<char>* moved) {
  const uint32_t n = uint32_t(mesh.triangles.size());
  const auto for_triangles = [&](auto f) {
    tbb::parallel_for(tbb::blocked_range<uint32_t>(0, n, 4096), [&](const tbb::blocked_range<uint32_t>& r) {
      for (uint32_t t = r.begin(); t < r.end(); ++t) f(t);
    });
  };
  std::vector<Box3> boxes(n);
  for_triangles([&](uint32_t t) { boxes[t] = triangle_box(mesh, mesh.triangles[t]); });
  PairList pairs;
  const auto candidate = [&](uint32_t t, uint32_t u) {
    const Triangle &a = mesh.triangles[t], &b = mesh.triangles[u];
    // The plane sieve first (cheaper; the mesh's vertices are distinct, so ids tell shared
    // corners), then the projection, which also settles neighbours in one plane.
    const uint32_t ia[3] = {a[0], a[1], a[2]}, ib[3] = {b[0], b[1], b[2]};
    const Vec3 pa[3] = {mesh.vertices[a[0]], mesh.vertices[a[1]], mesh.vertices[a[2]]};
    const Vec3 pb[3] = {mesh.vertices[b[0]], mesh.vertices[b[1]], mesh.vertices[b[2]]};
    // (certainly_apart: never for the same three corners, none is left)
    return !certainly_apart(pa, ia, pb, ib) && !separated_in_projection(mesh, a, b);
  };
  const auto keep = [&](uint32_t t, uint32_t u, PairList& into) {
    if (candidate(t, u)) into.push_back({std::min(t, u), std::max(t, u)});
  };
  if (!moved) {  // every pair whose boxes meet, sieved side by side in their sorted order
    const PairList all = intersecting_pairs(boxes);
    std::vector<char> kept(all.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, all.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t i = r.begin(); i < r.end(); ++i) kept[i] = candidate(all[i].first, all[i].second);
    });
    return pack_flagged(kept, [&](size_t i) { return all[i]; });
  }
  // The flagged triangles, packed in index order with their boxes (the flags ranked once).
  const auto pack = [&](const std::vector<char>& flags, std::vector<uint32_t>& ids, std::vector<Box3>& packed) {
    const FlagRanks ranks(flags);
    ids.resize(ranks.total());
    packed.resize(ranks.total());
    ranks.visit([&](size_t begin, size_t end, size_t rank) {
      for (size_t t = begin; t < end; ++t)
        if (flags[t]) {
          ids[rank] = uint32_t(t);
          packed[rank++] = boxes[t];
        }
    });
  };
  std::vector<char> touched(n);
  for_triangles([&](uint32_t t) {
    const Triangle& tri = mesh.triangles[t];
    touched[t] = (*moved)[tri[0]] || (*moved)[tri[1]] || (*moved)[tri[2]];
  });
  std::vector<uint32_t> ids;
  std::vector<Box3> touched_boxes;
  pack(touched, ids, touched_boxes);
  if (ids.empty()) return pairs;
  const BoxTree moved_tree(touched_boxes, ids);
  // The triangles whose boxes meet a moved one's (moved ones spread over a whole model: a test
  // against their bounds alone kept nearly every triangle).
  std::vector<char> near(n);
  for_triangles([&](uint32_t t) { near[t] = touched[t] || moved_tree.meets_any(boxes[t]); });
  std::vector<uint32_t> near_ids;
  std::vector<Box3> near_boxes;
  pack(near, near_ids, near_boxes);
  const BoxTree near_tree(near_boxes, near_ids);
  const PairList hits = moved_tree.parallel_pairs_with(near_tree, /*ordered=*/true);
  // (moved t, u): once for each pair, u either unmoved or after t; sieved side by side.
  tbb::enumerable_thread_specific<PairList> kept;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, hits.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    PairList& mine = kept.local();
    for (size_t i = r.begin(); i < r.end(); ++i) {
      const auto [t, u] = hits[i];
      if (u != t && (!touched[u] || t < u)) keep(t, u, mine);
    }
  });
  for (const PairList& k : kept) pairs.insert(pairs.end(), k.begin(), k.end());
  tbb::parallel_sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace

std::vector<std::pair<uint32_t, uint32_t>> find_self_intersections(const TriangleMesh& mesh,
                                                                   const std::vector<char>* moved) {
  PairList pairs = candidate_pairs(mesh, moved);
  // A soup of just the triangles in some pair (its predicates know shared vertices by id).
  std::vector<uint32_t> sub_of(mesh.triangles.size(), ~0u), vertex_of(mesh.vertices.size(), ~0u);
  TriangleMesh sub;
  for (auto [a, b] : pairs)
    for (uint32_t t : {a, b})
      if (sub_of[t] == ~0u) {
        sub_of[t] = uint32_t(sub.triangles.size());
        Triangle tri = mesh.triangles[t];
        for (uint32_t& v : tri) {
          if (vertex_of[v] == ~0u) {
            vertex_of[v] = uint32_t(sub.vertices.size());
            sub.vertices.push_back(mesh.vertices[v]);
          }
          v = vertex_of[v];
        }
        sub.triangles.push_back(tri);
      }
  Soup soup = make_soup(std::span<const TriangleMesh>(&sub, 1));
  // Degenerate triangles are not in the soup (they are reported elsewhere).
  std::vector<uint32_t> soup_of(sub.triangles.size(), ~0u);
  for (uint32_t s = 0; s < soup.triangles.size(); ++s) soup_of[soup.triangles[s].source] = s;
  std::vector<char> bad(pairs.size(), 0);
  tbb::parallel_for(size_t(0), pairs.size(), [&](size_t i) {
    uint32_t t = soup_of[sub_of[pairs[i].first]], u = soup_of[sub_of[pairs[i].second]];
    if (t == ~0u || u == ~0u) return;
    // The same three corners (either orientation): they meet in all of their area, more than a
    // shared edge, though every point the triangle test reports is a shared corner.
    if (same_corners(soup.triangles[t].v, soup.triangles[u].v)) {
      bad[i] = 1;
      return;
    }
    TriangleIntersection r = intersect_triangles(soup, t, u);
    for (const IntersectionPoint& p : r.points) {
      bool shared = is_vertex(p.in_first) && is_vertex(p.in_second) &&
                    soup.triangles[t].v[p.in_first] == soup.triangles[u].v[p.in_second];
      if (!shared) {
        bad[i] = 1;
        break;
      }
    }
  });
  std::vector<std::pair<uint32_t, uint32_t>> out;
  for (size_t i = 0; i < pairs.size(); ++i)
    if (bad[i]) out.push_back(pairs[i]);
  return out;
}

}  // namespace csgeval::round
