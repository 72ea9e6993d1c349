#include "engine/arrangement/corefine_parts.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <atomic>
#include <numeric>

#include "engine/mesh/block_scan.hpp"
#include "engine/mesh/fresh_pages.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement::detail {

using kernel::Sign;

std::array<uint32_t, 2> edge_vertices(const SoupTriangle& t, uint8_t e) {
  return {t.v[edge_start(e)], t.v[edge_end(e)]};
}

namespace {

// The edge simplex of a triangle holding both simplices (precondition: on_same_edge).
uint8_t common_edge(uint8_t s1, uint8_t s2) {
  if (is_edge(s1)) return s1;
  if (is_edge(s2)) return s2;
  return uint8_t(kE0 + (3 - s1 - s2));  // two vertices: the edge opposite the third
}

bool edge_in_plane(const Soup& soup, const SoupTriangle& t, uint8_t e, uint32_t plane) {
  auto [a, b] = edge_vertices(t, e);
  Vec3 p0 = soup.corner(plane, 0), p1 = soup.corner(plane, 1), p2 = soup.corner(plane, 2);
  return kernel::orient3d(p0, p1, p2, soup.point(a)) == Sign::Zero &&
         kernel::orient3d(p0, p1, p2, soup.point(b)) == Sign::Zero;
}

// Adds what the intersection of `self` with `other` puts into `self`'s re-triangulation.
// `mine(ip)` is the point's simplex in self, `theirs(ip)` in other.
// `open(e)`: self's edge simplex e is an open edge.
template <class Mine, class Theirs, class Open>
void add_to(const Soup& soup, uint32_t self, uint32_t other, const TriangleIntersection& r,
            const std::vector<PointKey>& keys, Mine mine, Theirs theirs, Open open, RemeshInput& in) {
  for (size_t i = 0; i < keys.size(); ++i)
    if (!is_vertex(mine(r.points[i]))) in.points.push_back(keys[i]);
  for (auto [i, j] : r.segments) {
    const IntersectionPoint &p = r.points[i], &q = r.points[j];
    if (on_same_edge(mine(p), mine(q))) {
      // Along self's boundary: its points suffice, unless that edge is open (no constraint):
      // then the segment is one, on the edge's line.
      const uint8_t e = common_edge(mine(p), mine(q));
      if (open(e)) {
        auto [a, b] = edge_vertices(soup.triangles[self], e);
        in.segments.push_back({keys[i], keys[j], {Support::Kind::Line, a, b}});
      }
      continue;
    }
    Support s;
    if (r.coplanar) {
      uint8_t e = common_edge(theirs(p), theirs(q));
      auto [a, b] = edge_vertices(soup.triangles[other], e);
      s = {Support::Kind::Line, a, b};
    } else {
      s = {Support::Kind::Plane, other, 0};
    }
    in.segments.push_back({keys[i], keys[j], s});
  }
}

}  // namespace

// The construction of an intersection point of triangles t and u.
PointKey key_of(const Soup& soup, uint32_t t, uint32_t u, const IntersectionPoint& ip, bool coplanar) {
  const SoupTriangle &T = soup.triangles[t], &U = soup.triangles[u];
  if (is_vertex(ip.in_first)) return vertex_key(T.v[ip.in_first]);
  if (is_vertex(ip.in_second)) return vertex_key(U.v[ip.in_second]);
  if (ip.in_second == kT) {
    auto [a, b] = edge_vertices(T, ip.in_first);
    return edge_plane_key(a, b, u);
  }
  if (ip.in_first == kT) {
    auto [a, b] = edge_vertices(U, ip.in_second);
    return edge_plane_key(a, b, t);
  }
  // Edge against edge.
  auto [a0, a1] = edge_vertices(T, ip.in_first);
  auto [b0, b1] = edge_vertices(U, ip.in_second);
  if (coplanar) {
    Vec3 p = soup.corner(t, 0), q = soup.corner(t, 1), r = soup.corner(t, 2);
    return coplanar_edges_key(a0, a1, b0, b1, dominant_axis(p, q, r));
  }
  if (!edge_in_plane(soup, T, ip.in_first, u)) return edge_plane_key(a0, a1, u);
  return edge_plane_key(b0, b1, t);
}

std::vector<TriangleIntersection> intersect_pairs(const Soup& soup, const PairList& pairs) {
  std::vector<TriangleIntersection> hits(pairs.size());
  tbb::parallel_for(size_t(0), pairs.size(), [&](size_t i) {
    hits[i] = intersect_triangles(soup, pairs[i].first, pairs[i].second);
  });
  return hits;
}

RemeshPlan::RemeshPlan(const Soup& soup, uint32_t triangle_count, const PairList& pairs,
                       const std::vector<TriangleIntersection>& hits, bool identical, bool open_edges)
    : soup_(soup), groups_(triangle_count), slot_(triangle_count, -1), group_slot_(triangle_count, -1) {
  // Coplanar triangles that overlap (more than shared corners) are remeshed as one group.
  for (size_t i = 0; i < pairs.size(); ++i) {
    const TriangleIntersection& r = hits[i];
    if (!r.coplanar) continue;
    auto [t, u] = pairs[i];
    if (identical && r.points.size() == 3 && r.segments.size() == 3) {
      std::array<uint32_t, 3> a = soup.triangles[t].v, b = soup.triangles[u].v;
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      if (a == b) {
        groups_.unite(t, u);
        continue;
      }
    }
    for (const IntersectionPoint& ip : r.points) {
      bool shared = is_vertex(ip.in_first) && is_vertex(ip.in_second) &&
                    soup.triangles[t].v[ip.in_first] == soup.triangles[u].v[ip.in_second];
      if (!shared) {
        groups_.unite(t, u);
        break;
      }
    }
  }
  for (uint32_t t = 0; t < triangle_count; ++t)
    if (groups_.find(t) != t) {
      input_for(groups_.find(t));  // the root first: it is the group's plane
      input_for(t);
    }
  group_count_ = inputs_.size();
  // The edges of each group's triangles (vertex pairs, by slot).
  group_edges_.resize(group_count_);
  for (size_t g = 0; g < group_count_; ++g)
    for (uint32_t t : inputs_[g].triangles)
      for (int k = 0; k < 3; ++k) {
        uint32_t a = soup.triangles[t].v[k], b = soup.triangles[t].v[(k + 1) % 3];
        group_edges_[g].insert({std::min(a, b), std::max(a, b)});
      }
  if (open_edges) find_open_edges();
}

void RemeshPlan::find_open_edges() {
  // Candidates: member edges that two members of one operand share in opposite directions
  // (coplanar, as the group is, so on opposite sides of the edge with the same orientation).
  struct Use {
    uint64_t edge;
    uint32_t operand;
    bool forward;  // runs from the smaller vertex
  };
  std::vector<std::pair<uint64_t, size_t>> candidates;  // (edge, group)
  std::vector<Use> uses;
  for (size_t g = 0; g < group_count_; ++g) {
    uses.clear();
    for (uint32_t t : inputs_[g].triangles)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = soup_.triangles[t].v[k], b = soup_.triangles[t].v[(k + 1) % 3];
        uses.push_back({uint64_t(std::min(a, b)) << 32 | std::max(a, b), soup_.triangles[t].operand, a < b});
      }
    std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) { return x.edge < y.edge; });
    for (size_t i = 0; i < uses.size();) {
      size_t j = i;
      while (j < uses.size() && uses[j].edge == uses[i].edge) ++j;
      if (j - i == 2 && uses[i].operand == uses[i + 1].operand && uses[i].forward != uses[i + 1].forward)
        candidates.push_back({uses[i].edge, g});
      i = j;
    }
  }
  if (candidates.empty()) return;
  // ... that no other triangle of the soup uses (an edge another face meets the plane along
  // must stay an edge of the triangulation).
  std::sort(candidates.begin(), candidates.end());
  std::vector<std::atomic<uint32_t>> count(candidates.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, soup_.triangles.size()), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t t = r.begin(); t < r.end(); ++t)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = soup_.triangles[t].v[k], b = soup_.triangles[t].v[(k + 1) % 3];
        const uint64_t e = uint64_t(std::min(a, b)) << 32 | std::max(a, b);
        auto it = std::lower_bound(candidates.begin(), candidates.end(), std::pair<uint64_t, size_t>{e, 0});
        if (it != candidates.end() && it->first == e) count[size_t(it - candidates.begin())].fetch_add(1);
      }
  });
  for (size_t i = 0; i < candidates.size(); ++i)
    if (count[i].load() == 2)
      inputs_[candidates[i].second].open_edges.push_back(
          {uint32_t(candidates[i].first >> 32), uint32_t(candidates[i].first & 0xffffffffu)});
  for (size_t g = 0; g < group_count_; ++g) std::sort(inputs_[g].open_edges.begin(), inputs_[g].open_edges.end());
}

RemeshInput& RemeshPlan::input_for(uint32_t t) {
  if (slot_[t] < 0) {
    uint32_t root = groups_.find(t);
    if (group_slot_[root] < 0) {
      group_slot_[root] = int(inputs_.size());
      inputs_.push_back(RemeshInput{});
    }
    slot_[t] = group_slot_[root];
    inputs_[slot_[t]].triangles.push_back(t);
  }
  return inputs_[slot_[t]];
}

bool RemeshPlan::along_group_edge(uint32_t self, uint32_t other, const TriangleIntersection& r) const {
  // Groups were numbered first: a larger slot is a single triangle.
  if (r.coplanar || slot_[self] < 0 || size_t(slot_[self]) >= group_count_) return false;
  const SoupTriangle& o = soup_.triangles[other];
  for (uint8_t e = kE0; e <= kE2; ++e) {
    if (!edge_in_plane(soup_, o, e, self)) continue;
    auto [a, b] = edge_vertices(o, e);
    return group_edges_[slot_[self]].count({std::min(a, b), std::max(a, b)}) > 0;
  }
  return false;
}

template <class Mine>
void RemeshPlan::add_open_edge_points(uint32_t self, const TriangleIntersection& r, const std::vector<PointKey>& keys,
                                      Mine mine, RemeshInput& in) const {
  for (size_t i = 0; i < keys.size(); ++i)
    if (on_open_edge(self, mine(r.points[i]))) in.points.push_back(keys[i]);
}

bool RemeshPlan::on_open_edge(uint32_t self, uint8_t simplex) const {
  if (!is_edge(simplex) || slot_[self] < 0) return false;
  const auto& open = inputs_[slot_[self]].open_edges;
  auto [a, b] = edge_vertices(soup_.triangles[self], simplex);
  return !open.empty() && std::binary_search(open.begin(), open.end(), std::pair{std::min(a, b), std::max(a, b)});
}

void RemeshPlan::contribution(uint32_t t, uint32_t u, const TriangleIntersection& r, const std::vector<PointKey>& keys,
                              Contribution& out) const {
  auto first = [](const IntersectionPoint& ip) { return ip.in_first; };
  auto second = [](const IntersectionPoint& ip) { return ip.in_second; };
  for (RemeshInput* s : {&out.t, &out.u}) {
    s->points.clear();
    s->segments.clear();
  }
  // Along a group edge of t, u's points where that edge crosses t's open edges are made by u's
  // re-triangulation; t's group, whose triangulation makes the crossings of its constraints
  // only (an open edge is none), takes them from here.
  const bool t_along = along_group_edge(t, u, r), u_along = along_group_edge(u, t, r);
  const auto open_t = [&](uint8_t e) { return on_open_edge(t, e); };
  const auto open_u = [&](uint8_t e) { return on_open_edge(u, e); };
  if (!t_along) add_to(soup_, t, u, r, keys, first, second, open_t, out.t);
  else add_open_edge_points(t, r, keys, first, out.t);
  if (!u_along) add_to(soup_, u, t, r, keys, second, first, open_u, out.u);
  else add_open_edge_points(u, r, keys, second, out.u);
}

bool RemeshPlan::add(uint32_t t, uint32_t u, const Contribution& c) {
  bool any = false;
  for (auto [s, self] : {std::pair{&c.t, t}, std::pair{&c.u, u}}) {
    if (s->points.empty() && s->segments.empty()) continue;
    any = true;
    RemeshInput& in = input_for(self);
    in.points.insert(in.points.end(), s->points.begin(), s->points.end());
    in.segments.insert(in.segments.end(), s->segments.begin(), s->segments.end());
  }
  return any;
}

bool RemeshPlan::add_pair(uint32_t t, uint32_t u, const TriangleIntersection& r, const std::vector<PointKey>& keys) {
  contribution(t, u, r, keys, scratch_);
  return add(t, u, scratch_);
}

Corefinement assemble(const Soup& soup, uint32_t triangle_count, const RemeshPlan& plan,
                      const std::vector<RemeshOutput>& outputs, const std::function<bool(uint32_t)>& whole) {
  Corefinement result;
  const std::vector<int>& slot = plan.slots();
  // One global table of distinct points, lexicographically ordered: the input vertices used
  // (already sorted in the soup), merged with the constructed points (unique by recipe, then
  // sorted and merged by exact coordinates; one may equal an input vertex).
  std::vector<char> used(soup.vertices.size(), 0);
  std::vector<PointKey> constructed;
  std::vector<char> kept_whole(triangle_count, 0);
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, triangle_count, 4096), [&](const tbb::blocked_range<uint32_t>& r) {
    for (uint32_t t = r.begin(); t < r.end(); ++t) kept_whole[t] = slot[t] < 0 && whole(t);
  });
  for (uint32_t t = 0; t < triangle_count; ++t)
    if (kept_whole[t])
      for (uint32_t v : soup.triangles[t].v) used[v] = 1;
  for (const RemeshOutput& o : outputs)
    for (const PointKey& k : o.vertices) {
      if (k.kind == PointKind::Vertex)
        used[k.id[0]] = 1;
      else
        constructed.push_back(k);
    }
  tbb::parallel_sort(constructed.begin(), constructed.end());
  constructed.erase(std::unique(constructed.begin(), constructed.end()), constructed.end());
  // Their enclosures side by side (each from its recipe, some from exact coordinates).
  std::vector<LazyPoint> points(constructed.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, constructed.size()), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) points[i] = LazyPoint(constructed[i], soup);
  });
  std::vector<uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  // A strict total order (ties by index): the same permutation whatever sorts it. Equal points
  // from different recipes need their exact coordinates, which makes this the costly part.
  tbb::parallel_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    Sign s = lexicographic_compare(points[a], points[b]);
    return s == Sign::Negative || (s == Sign::Zero && a < b);
  });
  std::vector<uint32_t> global_of_vertex(soup.vertices.size(), ~0u), global_of_constructed(points.size(), ~0u);
  result.vertices.reserve(points.size() + soup.vertices.size());
  fault_in_pages(result.vertices.data(), result.vertices.capacity() * sizeof(LazyPoint));
  size_t j = 0;  // next constructed point, in `order`
  auto emit_constructed_before = [&](const LazyPoint* bound) {
    // Emits constructed points smaller than `bound` (all when null); returns with j at the
    // first one not smaller.
    while (j < order.size()) {
      LazyPoint& p = points[order[j]];
      if (bound && lexicographic_compare(p, *bound) != Sign::Negative) return;
      uint32_t id = uint32_t(result.vertices.size());
      global_of_constructed[order[j]] = id;
      // Equal constructed points share the id.
      size_t k = j + 1;
      while (k < order.size() && lexicographic_compare(points[order[k]], p) == Sign::Zero) global_of_constructed[order[k++]] = id;
      result.vertices.push_back(std::move(p));
      j = k;
    }
  };
  for (uint32_t v = 0; v < soup.vertices.size(); ++v) {
    if (!used[v]) continue;
    LazyPoint input(vertex_key(v), soup);
    emit_constructed_before(&input);
    uint32_t id = uint32_t(result.vertices.size());
    global_of_vertex[v] = id;
    while (j < order.size() && lexicographic_compare(points[order[j]], input) == Sign::Zero)
      global_of_constructed[order[j++]] = id;  // a constructed point on an input vertex
    result.vertices.push_back(std::move(input));
  }
  emit_constructed_before(nullptr);
  auto global_of = [&](const PointKey& k) {
    if (k.kind == PointKind::Vertex) return global_of_vertex[k.id[0]];
    return global_of_constructed[size_t(std::lower_bound(constructed.begin(), constructed.end(), k) - constructed.begin())];
  };

  // The faces: the triangles kept whole, then each re-triangulation's, filled side by side.
  std::vector<size_t> start(outputs.size() + 1);
  const FlagRanks whole_ranks(kept_whole);
  start[0] = whole_ranks.total();
  for (size_t i = 0; i < outputs.size(); ++i) start[i + 1] = start[i] + outputs[i].triangles.size();
  resize_with_fresh_pages(result.faces, start.back());
  whole_ranks.visit([&](size_t begin, size_t end, size_t f) {
    for (size_t t = begin; t < end; ++t) {
      if (!kept_whole[t]) continue;
      const SoupTriangle& st = soup.triangles[t];
      result.faces[f++] = {{global_of_vertex[st.v[0]], global_of_vertex[st.v[1]], global_of_vertex[st.v[2]]},
                           uint32_t(t),
                           WindingVector::unit(st.operand, 1)};
    }
  });
  // Each re-triangulation's vertices looked up once (a vertex is a corner of several of its
  // triangles).
  tbb::enumerable_thread_specific<std::vector<uint32_t>> scratch;
  tbb::parallel_for(size_t(0), outputs.size(), [&](size_t i) {
    const RemeshOutput& o = outputs[i];
    std::vector<uint32_t>& global = scratch.local();
    global.resize(o.vertices.size());
    for (size_t v = 0; v < o.vertices.size(); ++v) global[v] = global_of(o.vertices[v]);
    for (size_t k = 0; k < o.triangles.size(); ++k) {
      const auto& tri = o.triangles[k];
      result.faces[start[i] + k] = {{global[tri[0]], global[tri[1]], global[tri[2]]}, o.parent, o.jumps[k]};
    }
  });
  return result;
}

}  // namespace csgeval::arrangement::detail
