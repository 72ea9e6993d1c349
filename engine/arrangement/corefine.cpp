#include "engine/arrangement/corefine.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <unordered_map>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/triangle_intersection.hpp"
#include "engine/arrangement/triangle_remesh.hpp"
#include "engine/arrangement/union_find.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {

std::vector<Box3> triangle_boxes(const Soup& soup) {
  std::vector<Box3> boxes(soup.triangles.size());
  for (size_t t = 0; t < boxes.size(); ++t) {
    Box3& b = boxes[t];
    for (int k = 0; k < 3; ++k) {
      double x = soup.corner(uint32_t(t), 0)[k], y = soup.corner(uint32_t(t), 1)[k], z = soup.corner(uint32_t(t), 2)[k];
      b.lo[k] = std::min({x, y, z});
      b.hi[k] = std::max({x, y, z});
    }
  }
  return boxes;
}

std::array<uint32_t, 2> edge_vertices(const SoupTriangle& t, uint8_t e) {
  return {t.v[edge_start(e)], t.v[edge_end(e)]};
}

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

// Adds what the intersection of `self` with `other` puts into `self`'s re-triangulation.
// `mine(ip)` is the point's simplex in self, `theirs(ip)` in other.
template <class Mine, class Theirs>
void add_to(const Soup& soup, uint32_t other, const TriangleIntersection& r, const std::vector<PointKey>& keys,
            Mine mine, Theirs theirs, RemeshInput& in) {
  for (size_t i = 0; i < keys.size(); ++i)
    if (!is_vertex(mine(r.points[i]))) in.points.push_back(keys[i]);
  for (auto [i, j] : r.segments) {
    const IntersectionPoint &p = r.points[i], &q = r.points[j];
    if (on_same_edge(mine(p), mine(q))) continue;  // along self's boundary: its points suffice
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

// A non-coplanar partner `other` meets group member `self` along one of its own edges that
// lies in the group's plane and is an edge of the group: the group's triangulation has that
// whole edge as a constraint already, with every crossing on it.
bool along_group_edge(const Soup& soup, uint32_t self, uint32_t other, const TriangleIntersection& r,
                      const std::vector<std::set<std::pair<uint32_t, uint32_t>>>& group_edges, const std::vector<int>& slot) {
  // Groups were numbered first: a larger slot is a single triangle.
  if (r.coplanar || slot[self] < 0 || size_t(slot[self]) >= group_edges.size()) return false;
  const SoupTriangle& o = soup.triangles[other];
  for (uint8_t e = kE0; e <= kE2; ++e) {
    if (!edge_in_plane(soup, o, e, self)) continue;
    auto [a, b] = edge_vertices(o, e);
    return group_edges[slot[self]].count({std::min(a, b), std::max(a, b)}) > 0;
  }
  return false;
}

// Candidate pairs: one box tree per operand; operands whose bounds meet are traversed against
// each other, and each operand against itself unless it is known clean.
PairList candidate_pairs(const Soup& soup, const std::vector<bool>& clean_operands) {
  std::vector<Box3> boxes = triangle_boxes(soup);
  auto clean = [&](uint32_t op) { return op < clean_operands.size() && clean_operands[op]; };
  // Each operand's bounds; a clean operand's tree needs only its boxes that meet another's.
  std::vector<Box3> operand_bounds(soup.operand_count, Box3{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}});
  for (uint32_t t = 0; t < soup.triangles.size(); ++t) {
    Box3& b = operand_bounds[soup.triangles[t].operand];
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], boxes[t].lo[k]);
      b.hi[k] = std::max(b.hi[k], boxes[t].hi[k]);
    }
  }
  const PairList operand_pairs = intersecting_pairs(operand_bounds);  // operands whose bounds meet
  std::vector<std::vector<uint32_t>> neighbours(soup.operand_count);
  for (auto [i, j] : operand_pairs) {
    neighbours[i].push_back(j);
    neighbours[j].push_back(i);
  }
  auto needed = [&](uint32_t t) {
    uint32_t op = soup.triangles[t].operand;
    if (!clean(op) || neighbours[op].size() > 8) return true;  // (many neighbours: not worth testing)
    for (uint32_t j : neighbours[op])
      if (boxes_intersect(boxes[t], operand_bounds[j])) return true;
    return false;
  };
  std::vector<std::vector<uint32_t>> members(soup.operand_count);
  for (uint32_t t = 0; t < soup.triangles.size(); ++t)
    if (needed(t)) members[soup.triangles[t].operand].push_back(t);
  std::vector<BoxTree> trees;
  std::vector<uint32_t> tree_of(soup.operand_count, ~0u);
  std::vector<std::pair<uint32_t, uint32_t>> tasks;  // (i, i): self; (i, j): i against j
  for (uint32_t op = 0; op < members.size(); ++op) {
    if (members[op].empty()) continue;
    std::vector<Box3> b;
    b.reserve(members[op].size());
    for (uint32_t t : members[op]) b.push_back(boxes[t]);
    tree_of[op] = uint32_t(trees.size());
    if (!clean(op)) tasks.push_back({tree_of[op], tree_of[op]});
    trees.emplace_back(b, members[op]);
  }
  // Trees of operands whose bounds meet (a traversal stops at once when the trees' do not).
  for (auto [i, j] : operand_pairs)
    if (tree_of[i] != ~0u && tree_of[j] != ~0u) tasks.push_back({tree_of[i], tree_of[j]});
  tbb::enumerable_thread_specific<PairList> lists;
  tbb::parallel_for(size_t(0), tasks.size(), [&](size_t k) {
    auto [i, j] = tasks[k];
    if (i == j)
      trees[i].self_pairs(lists.local());
    else
      trees[i].pairs_with(trees[j], lists.local());
  });
  PairList all;
  for (PairList& l : lists) all.insert(all.end(), l.begin(), l.end());
  tbb::parallel_sort(all.begin(), all.end());
  return all;
}

}  // namespace

Corefinement corefine(const Soup& soup, const std::vector<bool>& clean_operands) {
  Corefinement result;
  std::vector<std::pair<uint32_t, uint32_t>> pairs = candidate_pairs(soup, clean_operands);
  result.stats.candidate_pairs = pairs.size();

  std::vector<TriangleIntersection> hits(pairs.size());
  tbb::parallel_for(size_t(0), pairs.size(), [&](size_t i) {
    hits[i] = intersect_triangles(soup, pairs[i].first, pairs[i].second);
  });

  // Coplanar triangles that overlap (more than shared corners) are remeshed as one group.
  UnionFind groups(soup.triangles.size());
  for (size_t i = 0; i < pairs.size(); ++i) {
    const TriangleIntersection& r = hits[i];
    if (!r.coplanar) continue;
    auto [t, u] = pairs[i];
    for (const IntersectionPoint& ip : r.points) {
      bool shared = is_vertex(ip.in_first) && is_vertex(ip.in_second) &&
                    soup.triangles[t].v[ip.in_first] == soup.triangles[u].v[ip.in_second];
      if (!shared) {
        groups.unite(t, u);
        break;
      }
    }
  }
  // What each triangle (or group) must contain.
  std::vector<int> slot(soup.triangles.size(), -1);       // the input that remeshes a triangle
  std::vector<int> group_slot(soup.triangles.size(), -1);  // by group root
  std::vector<RemeshInput> inputs;
  auto input_for = [&](uint32_t t) -> RemeshInput& {
    if (slot[t] < 0) {
      uint32_t root = groups.find(t);
      if (group_slot[root] < 0) {
        group_slot[root] = int(inputs.size());
        inputs.push_back(RemeshInput{});
      }
      slot[t] = group_slot[root];
      inputs[slot[t]].triangles.push_back(t);
    }
    return inputs[slot[t]];
  };
  for (uint32_t t = 0; t < soup.triangles.size(); ++t)
    if (groups.find(t) != t) {
      input_for(groups.find(t));  // the root first: it is the group's plane
      input_for(t);
    }
  // The edges of each group's triangles (vertex pairs, by slot).
  std::vector<std::set<std::pair<uint32_t, uint32_t>>> group_edges(inputs.size());
  for (size_t g = 0; g < inputs.size(); ++g)
    for (uint32_t t : inputs[g].triangles)
      for (int k = 0; k < 3; ++k) {
        uint32_t a = soup.triangles[t].v[k], b = soup.triangles[t].v[(k + 1) % 3];
        group_edges[g].insert({std::min(a, b), std::max(a, b)});
      }
  std::vector<PointKey> keys;  // scratch, reused across pairs (no allocation per pair)
  RemeshInput scratch_t, scratch_u;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const TriangleIntersection& r = hits[i];
    if (r.points.empty()) continue;
    auto [t, u] = pairs[i];
    // Within a group, every triangle's edges are constraints and their crossings are created
    // by the triangulation: the pair's own points and segments would repeat them.
    if (r.coplanar && slot[t] >= 0 && slot[t] == slot[u]) {
      result.stats.intersecting_pairs += 1;
      continue;
    }
    keys.clear();
    for (const IntersectionPoint& ip : r.points) keys.push_back(key_of(soup, t, u, ip, r.coplanar));
    auto first = [](const IntersectionPoint& ip) { return ip.in_first; };
    auto second = [](const IntersectionPoint& ip) { return ip.in_second; };
    for (RemeshInput* s : {&scratch_t, &scratch_u}) {
      s->points.clear();
      s->segments.clear();
    }
    if (!along_group_edge(soup, t, u, r, group_edges, slot)) add_to(soup, u, r, keys, first, second, scratch_t);
    if (!along_group_edge(soup, u, t, r, group_edges, slot)) add_to(soup, t, r, keys, second, first, scratch_u);
    bool any = false;
    for (auto [s, self] : {std::pair{&scratch_t, t}, std::pair{&scratch_u, u}}) {
      if (s->points.empty() && s->segments.empty()) continue;
      any = true;
      RemeshInput& in = input_for(self);
      in.points.insert(in.points.end(), s->points.begin(), s->points.end());
      in.segments.insert(in.segments.end(), s->segments.begin(), s->segments.end());
    }
    result.stats.intersecting_pairs += any;
  }
  for (const RemeshInput& in : inputs) {
    result.stats.remeshed_triangles += in.triangles.size();
    result.stats.coplanar_groups += in.triangles.size() > 1;
  }

  std::vector<RemeshOutput> outputs(inputs.size());
  tbb::parallel_for(size_t(0), inputs.size(), [&](size_t i) { outputs[i] = remesh(soup, inputs[i]); });

  // One global table of distinct points, lexicographically ordered: the input vertices used
  // (already sorted in the soup), merged with the constructed points (unique by recipe, then
  // sorted and merged by exact coordinates; one may equal an input vertex).
  std::vector<char> used(soup.vertices.size(), 0);
  std::vector<PointKey> constructed;
  for (uint32_t t = 0; t < soup.triangles.size(); ++t)
    if (slot[t] < 0)
      for (uint32_t v : soup.triangles[t].v) used[v] = 1;
  for (const RemeshOutput& o : outputs)
    for (const PointKey& k : o.vertices) {
      if (k.kind == PointKind::Vertex)
        used[k.id[0]] = 1;
      else
        constructed.push_back(k);
    }
  std::sort(constructed.begin(), constructed.end());
  constructed.erase(std::unique(constructed.begin(), constructed.end()), constructed.end());
  std::vector<LazyPoint> points;
  points.reserve(constructed.size());
  for (const PointKey& k : constructed) points.emplace_back(k, soup);
  std::vector<uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    Sign s = lexicographic_compare(points[a], points[b]);
    return s == Sign::Negative || (s == Sign::Zero && a < b);
  });
  std::vector<uint32_t> global_of_vertex(soup.vertices.size(), ~0u), global_of_constructed(points.size(), ~0u);
  result.vertices.reserve(points.size() + soup.vertices.size());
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

  size_t face_count = soup.triangles.size();
  for (const RemeshOutput& o : outputs) face_count += o.triangles.size();
  result.faces.reserve(face_count);
  for (uint32_t t = 0; t < soup.triangles.size(); ++t) {
    if (slot[t] >= 0) continue;
    const SoupTriangle& st = soup.triangles[t];
    result.faces.push_back({{global_of_vertex[st.v[0]], global_of_vertex[st.v[1]], global_of_vertex[st.v[2]]},
                            t,
                            WindingVector::unit(st.operand, 1),
                            false});
  }
  for (size_t i = 0; i < inputs.size(); ++i) {
    const RemeshOutput& o = outputs[i];
    for (size_t k = 0; k < o.triangles.size(); ++k) {
      const auto& tri = o.triangles[k];
      result.faces.push_back(
          {{global_of(o.vertices[tri[0]]), global_of(o.vertices[tri[1]]), global_of(o.vertices[tri[2]])}, o.parent, o.jumps[k],
           true});
    }
  }
  return result;
}

}  // namespace csgeval::arrangement
