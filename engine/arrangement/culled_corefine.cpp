#include "engine/arrangement/culled_corefine.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <unordered_map>

#include "engine/arrangement/corefine_parts.hpp"
#include "engine/arrangement/cull_clip.hpp"
#include "engine/arrangement/pair_filter.hpp"
#include "engine/arrangement/triangle_box.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {

Box3 meet(const Box3& a, const Box3& b) {
  Box3 r;
  for (int k = 0; k < 3; ++k) {
    r.lo[k] = std::max(a.lo[k], b.lo[k]);
    r.hi[k] = std::min(a.hi[k], b.hi[k]);
  }
  return r;
}

// Candidate pairs: within each leaf, its kept triangles whose boxes meet there; each pair with
// the leaves it was found in.
struct LeafPairs {
  PairList pairs;
  std::vector<uint32_t> start, leaves;  // leaves of pair i: [start[i], start[i + 1])
};

LeafPairs leaf_pairs(const Soup& soup, const CullTree& tree, const std::vector<Box3>& boxes,
                     const std::vector<bool>& clean) {
  using Record = std::array<uint32_t, 3>;  // t, u, leaf
  tbb::enumerable_thread_specific<std::vector<Record>> found;
  tbb::parallel_for(size_t(0), tree.leaves.size(), [&](size_t l) {
    const CullTree::Leaf& leaf = tree.leaves[l];
    const std::vector<uint32_t>& ts = leaf.triangles;
    std::vector<Record>& out = found.local();
    auto consider = [&](uint32_t t, uint32_t u) {
      const uint32_t a = soup.triangles[t].operand, b = soup.triangles[u].operand;
      if (a == b && a < clean.size() && clean[a]) return;
      if (!boxes_intersect(boxes[t], boxes[u]) || !boxes_intersect(meet(boxes[t], boxes[u]), leaf.box)) return;
      if (certainly_apart(soup, t, u)) return;
      out.push_back({std::min(t, u), std::max(t, u), uint32_t(l)});
    };
    if (ts.size() <= 64) {
      for (size_t i = 0; i < ts.size(); ++i)
        for (size_t j = i + 1; j < ts.size(); ++j) consider(ts[i], ts[j]);
      return;
    }
    std::vector<Box3> b;
    for (uint32_t t : ts) b.push_back(boxes[t]);
    PairList p;
    BoxTree(b, ts).self_pairs(p);
    for (auto [t, u] : p) consider(t, u);
  });
  std::vector<Record> all;
  for (auto& v : found) all.insert(all.end(), v.begin(), v.end());
  tbb::parallel_sort(all.begin(), all.end());
  LeafPairs out;
  for (size_t i = 0; i < all.size(); ++i) {
    if (i == 0 || all[i][0] != all[i - 1][0] || all[i][1] != all[i - 1][1]) {
      out.pairs.push_back({all[i][0], all[i][1]});
      out.start.push_back(uint32_t(out.leaves.size()));
    }
    out.leaves.push_back(all[i][2]);
  }
  out.start.push_back(uint32_t(out.leaves.size()));
  return out;
}

// Every split plane of the tree and the root's faces, as soup triangles.
WallPlanes make_walls(Soup& soup, const CullTree& tree) {
  WallPlanes walls;
  for (const CullTree::Node& n : tree.nodes) {
    if (n.axis >= 0) walls.get(soup, n.axis, n.split);
  }
  for (int k = 0; k < 3; ++k) {
    walls.get(soup, k, tree.nodes[0].box.lo[k]);
    walls.get(soup, k, tree.nodes[0].box.hi[k]);
  }
  return walls;
}

// Whether triangles `ts` are all kept in every leaf holding point p.
bool kept_all_around(const CullTree& tree, const LazyPoint& p, std::initializer_list<uint32_t> ts) {
  std::vector<uint32_t> around;
  tree.leaves_containing(p.box(), p.exact(), around);
  for (uint32_t l : around)
    for (uint32_t t : ts)
      if (!tree.keeps(l, t)) return false;
  return true;
}

// p lies strictly inside the face two leaves share: no other leaf holds it.
bool inside_shared_face(const LazyPoint& p, const Box3& x, const Box3& y) {
  int flat = 0;
  for (int k = 0; k < 3; ++k) {
    const double lo = std::max(x.lo[k], y.lo[k]), hi = std::min(x.hi[k], y.hi[k]);
    if (lo == hi) {
      ++flat;  // the face's axis
      continue;
    }
    if (!(p.box().c[k].lo > lo && p.box().c[k].hi < hi)) return false;
  }
  return flat == 1;
}

// Pieces of a segment over some leaves, joined where `joinable` at the joint.
struct Piece {
  PointKey from, to;
  kernel::Interval t;  // the start's parameter
  uint32_t leaf;
};

// Pieces in order along the segment, those abutting joined where `joinable` at the joint (or
// the joint lies inside the face their boxes share).
template <class Joinable>
std::vector<Piece> joined_pieces(const Soup& soup, const CullTree& tree, std::vector<Piece> found, bool forward,
                                 Joinable joinable) {
  // In order along the segment (pieces of distinct closed boxes overlap in at most a point).
  std::sort(found.begin(), found.end(), [&](const Piece& x, const Piece& y) {
    if (x.t.hi < y.t.lo) return true;
    if (y.t.hi < x.t.lo) return false;
    const Sign c = lexicographic_compare(LazyPoint(x.from, soup), LazyPoint(y.from, soup));
    return forward ? c == Sign::Negative : c == Sign::Positive;
  });
  std::vector<Piece> joined;
  for (const Piece& p : found) {
    if (!joined.empty()) {
      const Piece& last = joined.back();
      bool abut = last.to == p.from;
      std::optional<LazyPoint> joint;
      if (!abut) {
        joint.emplace(last.to, soup);
        abut = lexicographic_compare(*joint, LazyPoint(p.from, soup)) == Sign::Zero;
      }
      if (abut) {
        if (!joint) joint.emplace(p.from, soup);
        const bool simple = inside_shared_face(*joint, tree.leaves[last.leaf].box, tree.leaves[p.leaf].box);
        if (simple || joinable(*joint)) {
          joined.back().to = p.to;
          joined.back().leaf = p.leaf;
          continue;
        }
      }
    }
    joined.push_back(p);
  }
  return joined;
}

// Whether x, a point of the segment, lies on piece p of it (`forward`: lexicographic order runs
// along the segment).
bool on_piece(const Soup& soup, const LazyPoint& x, const Piece& p, bool forward) {
  const Sign before = forward ? Sign::Negative : Sign::Positive;
  return lexicographic_compare(x, LazyPoint(p.from, soup)) != before &&
         lexicographic_compare(LazyPoint(p.to, soup), x) != before;
}

// The pieces of the segment over `leaves`, and in `points` where it only touches a leaf's box
// and no piece covers it (an isolated contact, where the faces meeting there need a vertex). A
// touch inside a piece -- the segment passing through a box's edge or corner on its way from
// one leaf into another -- must not become a vertex: it would split a triangle's edge there
// and not the neighbour's across it (which the full co-refinement, and culling elsewhere along
// the edge, leave whole), a T-junction.
template <class Joinable>
std::vector<Piece> pieces_over(const Soup& soup, const WallPlanes& walls, const CullTree& tree, const ClipSegment& s,
                               std::span<const uint32_t> leaves, bool face_is_degenerate, Joinable joinable,
                               std::vector<PointKey>& points) {
  const LazyPoint a(s.from, soup), b(s.to, soup);
  std::vector<Piece> found;
  std::vector<PointKey> touches;
  for (uint32_t l : leaves) {
    const Clipped c = clip_to_box(soup, walls, s, a, b, tree.leaves[l].box);
    if (c.kind == Clipped::Kind::Empty) continue;
    if (c.in_face && face_is_degenerate) throw CullingFailed("an intersection segment in a wall plane");
    if (c.kind == Clipped::Kind::Point) touches.push_back(c.from);
    else found.push_back({c.from, c.to, c.t_from, l});
  }
  if (found.empty() || (found.size() == 1 && touches.empty())) {
    points.insert(points.end(), touches.begin(), touches.end());
    return found;
  }
  const bool forward = lexicographic_compare(a, b) == Sign::Negative;
  const std::vector<Piece> joined = joined_pieces(soup, tree, std::move(found), forward, joinable);
  for (const PointKey& k : touches) {
    const LazyPoint x(k, soup);
    if (std::none_of(joined.begin(), joined.end(), [&](const Piece& p) { return on_piece(soup, x, p, forward); }))
      points.push_back(k);
  }
  return joined;
}

// The simplex of a segment's inner points in one triangle, given its ends' simplices.
uint8_t inner_simplex(uint8_t s1, uint8_t s2) {
  if (!on_same_edge(s1, s2)) return kT;
  if (is_edge(s1)) return s1;
  if (is_edge(s2)) return s2;
  return uint8_t(kE0 + (3 - s1 - s2));
}

// The intersection of pair (t, u) restricted to the leaves keeping both, with its point keys.
struct ClippedPair {
  TriangleIntersection r;
  std::vector<PointKey> keys;
};

// Whether the points' boxes lie apart from every box where t or u was dropped: the whole
// intersection is then kept.
bool clear_of_drops(const CullTree& tree, uint32_t t, uint32_t u, const std::vector<PointKey>& keys, const Soup& soup) {
  if (tree.dropped_boxes(t).empty() && tree.dropped_boxes(u).empty()) return true;
  Box3 span{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
  for (const PointKey& k : keys) {
    const kernel::IntervalPoint3 b = interval_of(k, soup);
    for (int i = 0; i < 3; ++i) {
      span.lo[i] = std::min(span.lo[i], b.c[i].lo);
      span.hi[i] = std::max(span.hi[i], b.c[i].hi);
    }
  }
  for (uint32_t x : {t, u})
    for (const Box3& d : tree.dropped_boxes(x))
      if (boxes_intersect(d, span)) return false;
  return true;
}

ClippedPair clip_pair(const Soup& soup, const WallPlanes& walls, const CullTree& tree, uint32_t t, uint32_t u,
                      const TriangleIntersection& r, std::span<const uint32_t> leaves) {
  ClippedPair out;
  std::vector<PointKey> keys;
  for (const IntersectionPoint& ip : r.points) keys.push_back(detail::key_of(soup, t, u, ip, false));
  if (clear_of_drops(tree, t, u, keys, soup)) {
    out.r = r;
    out.keys = std::move(keys);
    return out;
  }
  auto add_point = [&](const PointKey& k, IntersectionPoint ip) {
    for (size_t i = 0; i < out.keys.size(); ++i)
      if (out.keys[i] == k) return int(i);
    out.keys.push_back(k);
    out.r.points.push_back(ip);
    return int(out.keys.size() - 1);
  };
  // Points of the intersection inside a leaf keeping both.
  for (size_t i = 0; i < keys.size(); ++i) {
    const LazyPoint p(keys[i], soup);
    for (uint32_t l : leaves)
      if (in_box(p, tree.leaves[l].box)) {
        add_point(keys[i], r.points[i]);
        break;
      }
  }
  for (auto [i, j] : r.segments) {
    const IntersectionPoint &p = r.points[size_t(i)], &q = r.points[size_t(j)];
    const uint8_t in_t = inner_simplex(p.in_first, q.in_first), in_u = inner_simplex(p.in_second, q.in_second);
    ClipSegment s{keys[size_t(i)], keys[size_t(j)], {}};
    if (is_edge(in_t)) {
      auto [a, b] = detail::edge_vertices(soup.triangles[t], in_t);
      s.at_wall = [a, b](uint32_t w) { return edge_plane_key(a, b, w); };
    } else if (is_edge(in_u)) {
      auto [a, b] = detail::edge_vertices(soup.triangles[u], in_u);
      s.at_wall = [a, b](uint32_t w) { return edge_plane_key(a, b, w); };
    } else {
      s.at_wall = [t, u](uint32_t w) { return three_planes_key(t, u, w); };
    }
    std::vector<PointKey> touches;
    const std::vector<Piece> pieces = pieces_over(
        soup, walls, tree, s, leaves, true, [&](const LazyPoint& x) { return kept_all_around(tree, x, {t, u}); },
        touches);
    const IntersectionPoint inner{in_t, in_u};
    auto simplex_of = [&](const PointKey& k) {
      if (k == keys[size_t(i)]) return p;
      if (k == keys[size_t(j)]) return q;
      return inner;
    };
    for (const PointKey& k : touches) add_point(k, simplex_of(k));
    for (const Piece& piece : pieces) {
      const int a = add_point(piece.from, simplex_of(piece.from)), b = add_point(piece.to, simplex_of(piece.to));
      out.r.segments.push_back({a, b});
    }
  }
  return out;
}

// Face-adjacent boxes a (kept) and b (dropped): the shared face as a flat box, and its axis.
std::optional<std::pair<int, Box3>> shared_face(const Box3& a, const Box3& b) {
  for (int k = 0; k < 3; ++k) {
    double c;
    if (a.hi[k] == b.lo[k]) c = a.hi[k];
    else if (a.lo[k] == b.hi[k]) c = a.lo[k];
    else continue;
    Box3 f = meet(a, b);
    f.lo[k] = f.hi[k] = c;
    bool area = true;
    for (int j = 0; j < 3; ++j)
      if (j != k) area &= f.lo[j] < f.hi[j];
    if (area) return std::pair{k, f};
    return std::nullopt;
  }
  return std::nullopt;
}

// Where triangle t's kept region ends inside it: its cuts by the faces between the leaves that
// keep it and the boxes where it was dropped.
struct Cuts {
  std::vector<ConstraintSegment> segments;
  std::vector<PointKey> points;
};

Cuts cuts_of(const Soup& soup, const WallPlanes& walls, const CullTree& tree, uint32_t t, const Box3& tb) {
  Cuts out;
  const std::span<const Box3> dropped = tree.dropped_boxes(t);
  if (dropped.empty()) return out;
  // t's cut by each wall plane, made once: several (kept leaf, dropped box) faces lie in one.
  struct Cut {
    uint32_t wall;
    bool crosses;  // two of t's edges cross the plane (no vertex lies on it)
    PointKey from, to;
    std::optional<LazyPoint> a, b;
  };
  std::vector<Cut> by_wall;
  const auto cut_by = [&](int k, double c) -> Cut& {
    const uint32_t w = walls.at(k, c);
    for (Cut& x : by_wall)
      if (x.wall == w) return x;
    Cut& x = by_wall.emplace_back();
    x.wall = w;
    PointKey ends[3];
    int n = 0;
    const SoupTriangle& st = soup.triangles[t];
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = st.v[e], b = st.v[(e + 1) % 3];
      if ((soup.point(a)[k] < c) != (soup.point(b)[k] < c)) ends[n++] = edge_plane_key(a, b, w);
    }
    x.crosses = n == 2;
    if (x.crosses) {
      x.from = ends[0], x.to = ends[1];
      x.a.emplace(x.from, soup);
      x.b.emplace(x.to, soup);
    }
    return x;
  };
  for (uint32_t l : tree.kept_leaves(t))
    for (const Box3& d : dropped) {
      const std::optional<std::pair<int, Box3>> face = shared_face(tree.leaves[l].box, d);
      if (!face) continue;
      const auto& [k, f] = *face;
      const double c = f.lo[k];
      if (!(tb.lo[k] < c && c < tb.hi[k])) continue;  // t does not cross the plane
      const Cut& x = cut_by(k, c);
      if (!x.crosses) continue;
      const uint32_t w = x.wall;
      const ClipSegment s{x.from, x.to, [t, w](uint32_t w2) { return three_planes_key(t, w, w2); }};
      const Clipped cut = clip_to_box(soup, walls, s, *x.a, *x.b, f);
      if (cut.kind == Clipped::Kind::Empty) continue;
      out.points.push_back(cut.from);
      if (cut.kind == Clipped::Kind::Segment) {
        out.points.push_back(cut.to);
        out.segments.push_back({cut.from, cut.to, {Support::Kind::Plane, w, 0}});
      }
    }
  return out;
}

// A group member's edges over the leaves that keep it (the group's triangulation takes them
// from here, not whole: beyond its kept region an edge of an irrelevant member must not cut).
Cuts member_edges(const Soup& soup, const WallPlanes& walls, const CullTree& tree, uint32_t t) {
  Cuts out;
  const SoupTriangle& st = soup.triangles[t];
  for (int e = 0; e < 3; ++e) {
    const uint32_t a = st.v[e], b = st.v[(e + 1) % 3];
    const ClipSegment s{vertex_key(a), vertex_key(b), [a, b](uint32_t w) { return edge_plane_key(a, b, w); }};
    const std::vector<Piece> pieces = pieces_over(
        soup, walls, tree, s, tree.kept_leaves(t), false,
        [&](const LazyPoint& x) { return kept_all_around(tree, x, {t}); }, out.points);
    for (const Piece& p : pieces) {
      out.points.push_back(p.from);
      out.points.push_back(p.to);
      out.segments.push_back({p.from, p.to, {Support::Kind::Line, a, b}});
    }
  }
  return out;
}

void append(RemeshInput& in, const Cuts& c) {
  in.points.insert(in.points.end(), c.points.begin(), c.points.end());
  in.segments.insert(in.segments.end(), c.segments.begin(), c.segments.end());
}

// Whether triangle t, cut by nothing, is kept: when some leaf keeps it and it was dropped
// nowhere, or the leaf holding its centroid keeps it.
bool kept_whole(const Soup& soup, const CullTree& tree, uint32_t t) {
  if (tree.kept_leaves(t).empty()) return false;
  if (tree.dropped_boxes(t).empty()) return true;
  const kernel::ExactPoint3 c = kernel::centroid(kernel::exact_point(soup.corner(t, 0)),
                                                 kernel::exact_point(soup.corner(t, 1)),
                                                 kernel::exact_point(soup.corner(t, 2)));
  return tree.keeps(tree.locate(kernel::interval_point(c), &c), t);
}

}  // namespace

std::optional<Corefinement> corefine_culled(Soup& soup, const CullTree& tree, const std::vector<bool>& clean_operands,
                                            const std::function<bool(size_t)>& worth_it, CulledCorefineStats* stats) {
  const uint32_t n = uint32_t(soup.triangles.size());
  const std::vector<Box3> boxes = triangle_boxes(soup);
  const LeafPairs lp = leaf_pairs(soup, tree, boxes, clean_operands);
  if (!worth_it(lp.pairs.size())) return std::nullopt;
  const WallPlanes walls = make_walls(soup, tree);
  const std::vector<TriangleIntersection> hits = detail::intersect_pairs(soup, lp.pairs);
  detail::RemeshPlan plan(soup, n, lp.pairs, hits, /*identical=*/true, /*open_edges=*/false);

  // Each pair's intersection where both are kept (in parallel), then added in pair order.
  std::vector<ClippedPair> clipped(lp.pairs.size());
  tbb::parallel_for(size_t(0), lp.pairs.size(), [&](size_t i) {
    const TriangleIntersection& r = hits[i];
    if (r.points.empty() || r.coplanar) return;
    const std::span<const uint32_t> leaves(lp.leaves.data() + lp.start[i], lp.start[i + 1] - lp.start[i]);
    clipped[i] = clip_pair(soup, walls, tree, lp.pairs[i].first, lp.pairs[i].second, r, leaves);
  });
  size_t intersecting = 0;
  for (size_t i = 0; i < lp.pairs.size(); ++i) {
    const TriangleIntersection& r = hits[i];
    if (r.points.empty()) continue;
    auto [t, u] = lp.pairs[i];
    if (r.coplanar) {
      // Same group (its triangulation makes the crossings), or touching at shared corners.
      intersecting += plan.same_group(t, u);
      continue;
    }
    if (clipped[i].r.points.empty()) continue;
    intersecting += plan.add_pair(t, u, clipped[i].r, clipped[i].keys);
  }

  // Cuts where kept regions end, and the groups' member edges over their kept regions.
  std::vector<Cuts> cuts(n), edges(n);
  tbb::parallel_for(uint32_t(0), n, [&](uint32_t t) {
    if (tree.kept_leaves(t).empty()) return;
    cuts[t] = cuts_of(soup, walls, tree, t, boxes[t]);
    const int s = plan.slot(t);
    if (s >= 0 && plan.inputs()[size_t(s)].triangles.size() > 1) edges[t] = member_edges(soup, walls, tree, t);
  });
  // A cut's end on an edge goes to every triangle on that edge (its neighbours across it).
  std::unordered_map<uint64_t, std::vector<uint32_t>> on_edge;
  auto edge_id = [](uint32_t a, uint32_t b) { return uint64_t(std::min(a, b)) << 32 | std::max(a, b); };
  for (uint32_t t = 0; t < n; ++t)
    if (!tree.kept_leaves(t).empty())
      for (int e = 0; e < 3; ++e)
        on_edge[edge_id(soup.triangles[t].v[e], soup.triangles[t].v[(e + 1) % 3])].push_back(t);
  size_t wall_segments = 0;
  for (uint32_t t = 0; t < n; ++t) {
    if (cuts[t].points.empty() && edges[t].points.empty()) continue;
    RemeshInput& in = plan.input_for(t);
    append(in, cuts[t]);
    append(in, edges[t]);
    wall_segments += cuts[t].segments.size();
    for (const PointKey& k : cuts[t].points) {
      if (k.kind != PointKind::EdgePlane) continue;
      auto it = on_edge.find(edge_id(k.id[0], k.id[1]));
      if (it == on_edge.end()) continue;
      for (uint32_t other : it->second)
        if (other != t) plan.input_for(other).points.push_back(k);
    }
  }
  for (RemeshInput& in : plan.inputs()) {
    in.culling = &tree;
    in.group_edges_given = in.triangles.size() > 1;
  }
  const std::vector<RemeshOutput> outputs = remesh_all(soup, plan.inputs());
  Corefinement result = detail::assemble(soup, n, plan, outputs, [&](uint32_t t) { return kept_whole(soup, tree, t); });
  result.stats.candidate_pairs = lp.pairs.size();
  result.stats.intersecting_pairs = intersecting;
  for (const RemeshInput& in : plan.inputs()) {
    result.stats.remeshed_triangles += in.triangles.size();
    result.stats.coplanar_groups += in.triangles.size() > 1;
  }
  if (stats) {
    stats->leaf_pairs = lp.leaves.size();
    stats->wall_segments = wall_segments;
  }
  return result;
}

}  // namespace csgeval::arrangement
