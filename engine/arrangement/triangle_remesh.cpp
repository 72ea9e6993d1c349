#include "engine/arrangement/triangle_remesh.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <unordered_map>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/cdt.hpp"
#include "engine/arrangement/morton.hpp"
#include "engine/arrangement/planar_oracle.hpp"
#include "engine/arrangement/point_box.hpp"
#include "engine/arrangement/triangle_intersection.hpp"
#include "engine/mesh/union_find.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {

// The CDT's oracle for one input triangle: its plane's predicates, and the construction of
// the point where two constraints cross.
class TriangleGeometry : public PlanarOracle {
 public:
  TriangleGeometry(const Soup& soup, uint32_t triangle, const PlaneClasses& classes)
      : PlanarOracle(axis_of(soup, triangle), mirror_of(soup, triangle), soup, triangle),
        soup_(soup),
        classes_(classes),
        triangle_(triangle) {}

  int add_point(const PointKey& key) { return add(LazyPoint(key, soup_)); }
  int add_constraint(Support s) {
    supports_.push_back(s);
    return int(supports_.size()) - 1;
  }
  const PointKey& key(int p) const { return point(p).key(); }

  // Where constraints c1 and c2 cross: the intersection of their supports with this
  // triangle's plane, constructed from input data only.
  int crossing(int c1, int c2) {
    const Support &s = supports_[c1], &t = supports_[c2];
    using K = Support::Kind;
    PointKey key;
    if (s.kind == K::Plane && t.kind == K::Plane)
      key = three_planes_key(triangle_, s.a, t.a);
    else if (s.kind == K::Line && t.kind == K::Plane)
      key = edge_plane_key(s.a, s.b, t.a);
    else if (s.kind == K::Plane && t.kind == K::Line)
      key = edge_plane_key(t.a, t.b, s.a);
    else
      key = coplanar_edges_key(s.a, s.b, t.a, t.b, axis());
    return add_point(classes_.canonical(key));
  }

 private:
  static int axis_of(const Soup& soup, uint32_t t) {
    return dominant_axis(soup.corner(t, 0), soup.corner(t, 1), soup.corner(t, 2));
  }
  static Sign mirror_of(const Soup& soup, uint32_t t) {
    return projected_orientation(soup.corner(t, 0), soup.corner(t, 1), soup.corner(t, 2), axis_of(soup, t)) > 0
               ? Sign::Positive
               : Sign::Negative;
  }
  const Soup& soup_;
  const PlaneClasses& classes_;
  uint32_t triangle_;
  std::vector<Support> supports_;
};

}  // namespace

namespace {

using Cdt = ConstrainedDelaunay<TriangleGeometry>;

// Compacts the CDT's vertices that the kept triangles use.
void collect(const TriangleGeometry& geometry, const std::vector<Cdt::Tri>& tris, const std::vector<char>& keep,
             std::vector<WindingVector> jumps, RemeshOutput& out) {
  std::vector<uint32_t> compact(geometry.size(), ~0u);
  for (size_t i = 0; i < tris.size(); ++i) {
    if (!keep[i]) continue;
    std::array<uint32_t, 3> tri_out;
    for (int k = 0; k < 3; ++k) {
      uint32_t& c = compact[size_t(tris[i].v[k])];
      if (c == ~0u) {
        c = uint32_t(out.vertices.size());
        out.vertices.push_back(geometry.key(tris[i].v[k]));
      }
      tri_out[k] = c;
    }
    out.triangles.push_back(tri_out);
    out.jumps.push_back(std::move(jumps[i]));
  }
}

// Key -> CDT vertex. Most re-triangulations hold a handful of points: a linear scan of a
// small array beats hashing; large groups switch to a hash map.
class VertexIndex {
 public:
  int* find(const PointKey& k) {
    if (!map_.empty()) {
      auto it = map_.find(k);
      return it == map_.end() ? nullptr : &it->second;
    }
    for (auto& [key, v] : small_)
      if (key == k) return &v;
    return nullptr;
  }
  void insert(const PointKey& k, int v) {
    if (map_.empty() && small_.size() < 32) {
      small_.push_back({k, v});
      return;
    }
    if (map_.empty())
      for (const auto& [key, w] : small_) map_.emplace(key, w);
    map_.emplace(k, v);
  }

 private:
  std::vector<std::pair<PointKey, int>> small_;
  std::unordered_map<PointKey, int, PointKeyHash> map_;
};

// Which input triangles of a group cover a CDT triangle: its centroid lies strictly inside
// them (the group's edges are constraints, so a CDT triangle is inside or outside each). An
// open edge (RemeshInput::open_edges) is no constraint: a CDT triangle may straddle it, inside
// the two members' union; a centroid on it counts for the first of the two only.
class Coverage {
 public:
  Coverage(const Soup& soup, const std::vector<uint32_t>& group, int axis,
           const std::vector<std::pair<uint32_t, uint32_t>>& open_edges)
      : soup_(soup), group_(group), axis_(axis) {
    // For each member, which of its edges are open and it covers (the first of the two).
    std::vector<char> claimed(open_edges.size(), 0);
    for (uint32_t g : group) {
      uint8_t mask = 0;
      for (int e = 0; e < 3 && !open_edges.empty(); ++e) {
        uint32_t a = soup.triangles[g].v[(e + 1) % 3], b = soup.triangles[g].v[(e + 2) % 3];
        const std::pair<uint32_t, uint32_t> edge{std::min(a, b), std::max(a, b)};
        auto it = std::lower_bound(open_edges.begin(), open_edges.end(), edge);
        if (it == open_edges.end() || *it != edge || claimed[size_t(it - open_edges.begin())]) continue;
        claimed[size_t(it - open_edges.begin())] = 1;
        mask |= uint8_t(1 << e);
      }
      closed_on_.push_back(mask);
    }
    for (uint32_t g : group) {
      Vec3 a = soup.corner(g, 0), b = soup.corner(g, 1), c = soup.corner(g, 2);
      orientation_.push_back(projected_orientation(a, b, c, axis) > 0 ? Sign::Positive : Sign::Negative);
      Box3 box;
      for (int k = 0; k < 3; ++k) {
        box.lo[k] = std::min({a[k], b[k], c[k]});
        box.hi[k] = std::max({a[k], b[k], c[k]});
      }
      boxes_.push_back(box);
      everyone_.push_back(uint32_t(everyone_.size()));
    }
  }

  // The centroid of (p, q, r), as an interval point.
  static kernel::IntervalPoint3 centroid(const LazyPoint& p, const LazyPoint& q, const LazyPoint& r) {
    kernel::IntervalPoint3 c;
    for (int k = 0; k < 3; ++k)
      c.c[k] = (p.box().c[k] + q.box().c[k] + r.box().c[k]) / kernel::Interval(3.0);
    return c;
  }

  // Every triangle of the group (indices into it, ascending).
  const std::vector<uint32_t>& everyone() const { return everyone_; }

  // For each centroid, the group's triangles whose boxes meet its box (ascending), through two
  // box trees: a large group -- many coplanar faces of many operands -- makes many CDT
  // triangles, and testing each against every group triangle was quadratic. Empty for a small
  // group, whose triangles are all tested (everyone()).
  std::vector<std::vector<uint32_t>> candidates(const std::vector<kernel::IntervalPoint3>& centroids) const {
    if (group_.size() <= 32) return {};
    std::vector<std::vector<uint32_t>> out(centroids.size());
    std::vector<Box3> boxes(centroids.size());
    std::vector<uint32_t> ids(centroids.size());
    for (uint32_t i = 0; i < centroids.size(); ++i) {
      ids[i] = i;
      boxes[i] = box_of(centroids[i]);
    }
    PairList pairs;
    BoxTree(boxes, ids).pairs_with(BoxTree(boxes_, everyone_), pairs, /*ordered=*/true);
    for (auto [t, g] : pairs) out[t].push_back(g);
    for (auto& o : out) std::sort(o.begin(), o.end());
    return out;
  }

  // Indices into the group of the triangles among `candidates` covering (p, q, r), whose
  // centroid is `c`.
  std::vector<size_t> covering(const LazyPoint& p, const LazyPoint& q, const LazyPoint& r,
                               const kernel::IntervalPoint3& c, const std::vector<uint32_t>& candidates) const {
    std::optional<kernel::ExactPoint3> exact;
    std::vector<size_t> out;
    for (size_t i : candidates) {
      bool outside = false;
      for (int k = 0; k < 3 && !outside; ++k)
        outside = c.c[k].lo > boxes_[i].hi[k] || c.c[k].hi < boxes_[i].lo[k];
      if (outside) continue;
      bool inside = true;
      for (int e = 0; e < 3 && inside; ++e) {
        Vec3 a = soup_.corner(group_[i], (e + 1) % 3), b = soup_.corner(group_[i], (e + 2) % 3);
        Sign s = kernel::orient2d(kernel::interval_point(a), kernel::interval_point(b), c, axis_);
        if (s == Sign::Zero) {
          if (!exact) exact = kernel::centroid(p.exact(), q.exact(), r.exact());
          s = kernel::orient2d(kernel::exact_point(a), kernel::exact_point(b), *exact, axis_);
        }
        inside = s == orientation_[i] || (s == Sign::Zero && (closed_on_[i] >> e & 1));
      }
      if (inside) out.push_back(i);
    }
    return out;
  }
  Sign orientation(size_t i) const { return orientation_[i]; }

 private:
  const Soup& soup_;
  const std::vector<uint32_t>& group_;
  int axis_;
  std::vector<Sign> orientation_;
  std::vector<uint8_t> closed_on_;  // per member: the open edges (bit e: opposite corner e) it covers
  std::vector<Box3> boxes_;
  std::vector<uint32_t> everyone_;
};

// Distinct keys in Morton order of their projected positions: each insertion's walk starts
// near the previous one. (The triangulation does not depend on the order.)
std::vector<PointKey> spatially_sorted(const Soup& soup, std::vector<PointKey> keys, int axis) {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  if (keys.size() < 8) return keys;
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::vector<std::pair<double, double>> at(keys.size());
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (size_t i = 0; i < keys.size(); ++i) {
    kernel::IntervalPoint3 b = interval_of(keys[i], soup);
    at[i] = {b.c[u].mid(), b.c[v].mid()};
    if (!std::isfinite(at[i].first) || !std::isfinite(at[i].second)) at[i] = {0, 0};
    lo[0] = std::min(lo[0], at[i].first), hi[0] = std::max(hi[0], at[i].first);
    lo[1] = std::min(lo[1], at[i].second), hi[1] = std::max(hi[1], at[i].second);
  }
  std::vector<std::pair<uint64_t, size_t>> order(keys.size());
  for (size_t i = 0; i < keys.size(); ++i)
    order[i] = {spread_bits(quantize21(at[i].first, lo[0], hi[0])) | spread_bits(quantize21(at[i].second, lo[1], hi[1])) << 1,
                i};
  std::sort(order.begin(), order.end());
  std::vector<PointKey> out;
  out.reserve(keys.size());
  for (auto [code, i] : order) out.push_back(keys[i]);
  return out;
}

// Per point of `fresh` (the oracle's points, in insertion order): the vertex it is when an
// earlier one of `known` (already vertices) or of `fresh` is the same point, else -1 (to be
// inserted). Only points whose boxes meet are compared exactly. Each takes the smallest index
// equal to it: the boxes of equal points all hold that point, so they meet pairwise. (Known
// points are distinct vertices.)
std::vector<int> first_names(const PlanarOracle& geometry, const std::vector<int>& known, const std::vector<int>& fresh) {
  const size_t k = known.size(), n = k + fresh.size();
  const auto point = [&](size_t i) -> const LazyPoint& { return geometry.point(i < k ? known[i] : fresh[i - k]); };
  const auto vertex = [&](size_t i) { return i < k ? known[i] : fresh[i - k]; };
  std::vector<int> out(fresh.size(), -1);
  if (n <= 48) {  // (most re-triangulations: a few points, no allocation but the answer)
    for (size_t j = k; j < n; ++j)
      for (size_t i = 0; i < j; ++i)
        if (kernel::may_coincide(point(i).box(), point(j).box()) &&
            lexicographic_compare(point(i), point(j)) == Sign::Zero) {
          out[j - k] = vertex(i);
          break;
        }
    return out;
  }
  std::vector<Box3> boxes(n);
  for (size_t i = 0; i < n; ++i) boxes[i] = box_of(point(i).box());
  // Pairs come sorted by their first index: the first equal one found is the smallest.
  for (auto [i, j] : intersecting_pairs(boxes))
    if (j >= k && out[j - k] < 0 && lexicographic_compare(point(i), point(j)) == Sign::Zero) out[j - k] = vertex(i);
  return out;
}

// Whether a leaf keeping one of the covering input triangles holds the triangle (its centroid;
// the kept regions' boundaries are constraints, so a triangle lies on one side of them).
template <class Tri>
bool kept_by_culling(const CullTree& tree, const TriangleGeometry& geometry, const Tri& t,
                     const std::vector<uint32_t>& covering) {
  if (covering.empty()) return false;
  const LazyPoint &p = geometry.point(t.v[0]), &q = geometry.point(t.v[1]), &r = geometry.point(t.v[2]);
  kernel::IntervalPoint3 c;
  for (int k = 0; k < 3; ++k) c.c[k] = (p.box().c[k] + q.box().c[k] + r.box().c[k]) / kernel::Interval(3.0);
  std::optional<kernel::ExactPoint3> exact;
  const uint32_t leaf = tree.locate(c, [&]() -> const kernel::ExactPoint3& {
    if (!exact) exact = kernel::centroid(p.exact(), q.exact(), r.exact());
    return *exact;
  });
  for (uint32_t member : covering)
    if (tree.keeps(leaf, member)) return true;
  return false;
}

}  // namespace

RemeshOutput remesh(const Soup& soup, const RemeshInput& input, const PlaneClasses& classes) {
  const uint32_t plane = input.triangles.front();
  const bool group = input.triangles.size() > 1;
  TriangleGeometry geometry(soup, plane, classes);
  VertexIndex vertex_of;
  std::optional<Cdt> cdt;
  if (!group) {
    // One triangle: the CDT starts from it, its edges constrained.
    const SoupTriangle& tri = soup.triangles[plane];
    for (int k = 0; k < 3; ++k) vertex_of.insert(vertex_key(tri.v[k]), geometry.add_point(vertex_key(tri.v[k])));
    for (int k = 0; k < 3; ++k) geometry.add_constraint({Support::Kind::Line, tri.v[(k + 1) % 3], tri.v[(k + 2) % 3]});
    cdt.emplace(geometry, 0, 1, 2, 0, 1, 2);
  } else {
    // A group: a bounding triangle around all of it; the triangles' edges become constraints.
    int u = (geometry.axis() + 1) % 3, v = (geometry.axis() + 2) % 3;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (uint32_t t : input.triangles)
      for (int k = 0; k < 3; ++k) {
        Vec3 p = soup.corner(t, k);
        lo[0] = std::min(lo[0], p[u]), hi[0] = std::max(hi[0], p[u]);
        lo[1] = std::min(lo[1], p[v]), hi[1] = std::max(hi[1], p[v]);
      }
    auto [s0, s1, s2] = geometry.add_bounding_triangle(lo, hi);
    cdt.emplace(geometry, s0, s1, s2, Cdt::kNone, Cdt::kNone, Cdt::kNone);
  }

  std::vector<int> known_points;  // the oracle's points that are vertices before the input's points
  auto vertex_for = [&](const PointKey& key) {
    if (int* known = vertex_of.find(key)) return *known;
    int v = cdt->insert_point(geometry.add_point(key));
    vertex_of.insert(key, v);
    known_points.push_back(v);
    return v;
  };
  if (!group)
    for (int k = 0; k < 3; ++k) known_points.push_back(k);
  const bool member_edges = group && !input.group_edges_given;
  if (member_edges)
    for (uint32_t t : input.triangles)
      for (uint32_t v : soup.triangles[t].v) vertex_for(vertex_key(v));
  // The input's points in Morton order, each point located once, at its first name: a point
  // named twice (an edge crossing two triangles that share an edge, or coplanar ones; a
  // crossing at an input vertex) located again walked to its vertex through exact zero
  // orientations, mostly ones no recipe proves (fractal_sierpinski_spiral: 37 % of 531 k).
  {
    std::vector<PointKey> named(input.points.size());
    for (size_t i = 0; i < named.size(); ++i) named[i] = classes.canonical(input.points[i]);
    std::vector<int> fresh;  // the oracle's points of the keys not yet vertices
    for (const PointKey& p : spatially_sorted(soup, std::move(named), geometry.axis()))
      if (!vertex_of.find(p)) fresh.push_back(geometry.add_point(p));
    const std::vector<int> first = first_names(geometry, known_points, fresh);
    for (size_t i = 0; i < fresh.size(); ++i)
      vertex_of.insert(geometry.key(fresh[i]), first[i] < 0 ? cdt->insert_point(fresh[i]) : first[i]);
  }
  if (member_edges)
    for (uint32_t t : input.triangles) {
      const SoupTriangle& tri = soup.triangles[t];
      for (int k = 0; k < 3; ++k) {
        uint32_t a = tri.v[(k + 1) % 3], b = tri.v[(k + 2) % 3];
        if (!input.open_edges.empty() &&
            std::binary_search(input.open_edges.begin(), input.open_edges.end(), std::pair{std::min(a, b), std::max(a, b)}))
          continue;
        cdt->insert_constraint(vertex_for(vertex_key(a)), vertex_for(vertex_key(b)),
                               geometry.add_constraint({Support::Kind::Line, a, b}));
      }
    }
  for (const ConstraintSegment& s : input.segments) {
    int a = vertex_for(classes.canonical(s.from)), b = vertex_for(classes.canonical(s.to));
    if (a == b) continue;
    cdt->insert_constraint(a, b, geometry.add_constraint(s.support));
  }

  RemeshOutput out;
  out.parent = plane;
  const auto& tris = cdt->triangles();
  std::vector<char> keep(tris.size(), 1);
  std::vector<WindingVector> jumps(tris.size());
  std::vector<std::vector<uint32_t>> covered_by;  // for culling: the input triangles covering each
  if (input.culling) covered_by.resize(tris.size());
  if (!group) {
    WindingVector unit = WindingVector::unit(soup.triangles[plane].operand, 1);
    for (auto& j : jumps) j = unit;
    for (auto& c : covered_by) c = {plane};
  } else {
    Coverage coverage(soup, input.triangles, geometry.axis(), input.open_edges);
    Sign frame = coverage.orientation(0);  // output triangles are oriented like `plane`
    // Every group edge is a constraint, so triangles joined by unconstrained edges make a region
    // that the same group triangles cover: it is tested once, at its first triangle (a large
    // group's overlay has a few triangles per region). A region touching the bounding triangle
    // lies outside them all. Not when culling: a member's edges are constraints only over the
    // leaves that keep it, and each triangle is tested on its own.
    UnionFind regions(tris.size());
    if (!input.group_edges_given)
      for (size_t i = 0; i < tris.size(); ++i)
        for (int e = 0; e < 3; ++e)
          if (tris[i].c[e] == Cdt::kNone && tris[i].n[e] != Cdt::kNone)
            regions.unite(uint32_t(i), uint32_t(tris[i].n[e]));
    std::vector<uint32_t> root(tris.size());  // the region's first triangle
    std::vector<char> outside(tris.size(), 0);  // by root
    for (size_t i = 0; i < tris.size(); ++i) {
      root[i] = regions.find(uint32_t(i));
      const auto& t = tris[i];
      if (t.v[0] < 3 || t.v[1] < 3 || t.v[2] < 3) outside[root[i]] = 1;
    }
    std::vector<uint32_t> tested;
    std::vector<kernel::IntervalPoint3> centroids;
    for (uint32_t i = 0; i < tris.size(); ++i)
      if (root[i] == i && !outside[i]) {
        const auto& t = tris[i];
        tested.push_back(i);
        centroids.push_back(Coverage::centroid(geometry.point(t.v[0]), geometry.point(t.v[1]), geometry.point(t.v[2])));
      }
    const std::vector<std::vector<uint32_t>> candidates = coverage.candidates(centroids);
    for (size_t k = 0; k < tested.size(); ++k) {
      const uint32_t i = tested[k];
      const auto& t = tris[i];
      for (size_t g : coverage.covering(geometry.point(t.v[0]), geometry.point(t.v[1]), geometry.point(t.v[2]),
                                        centroids[k], candidates.empty() ? coverage.everyone() : candidates[k])) {
        jumps[i].add(WindingVector::unit(soup.triangles[input.triangles[g]].operand,
                                         coverage.orientation(g) == frame ? 1 : -1));
        if (input.culling) covered_by[i].push_back(input.triangles[g]);
      }
    }
    for (size_t i = 0; i < tris.size(); ++i) {
      if (outside[root[i]]) {
        keep[i] = 0;
        continue;
      }
      if (root[i] != i) {
        jumps[i] = jumps[root[i]];
        if (input.culling) covered_by[i] = covered_by[root[i]];
      }
      keep[i] = !jumps[i].is_zero();
    }
  }
  if (input.culling)
    for (size_t i = 0; i < tris.size(); ++i)
      if (keep[i]) keep[i] = kept_by_culling(*input.culling, geometry, tris[i], covered_by[i]);
  collect(geometry, tris, keep, std::move(jumps), out);
  return out;
}

std::vector<RemeshOutput> remesh_all(const Soup& soup, const std::vector<RemeshInput>& inputs) {
  // The triangles whose planes the inputs' keys and supports name (plane_classes.hpp), flagged
  // side by side (the same byte written by several tasks, atomically).
  std::vector<char> named(soup.triangles.size(), 0);
  const auto flag = [&](uint32_t t) { std::atomic_ref<char>(named[t]).store(1, std::memory_order_relaxed); };
  const auto name = [&](const PointKey& k) {
    if (k.kind == PointKind::EdgePlane) flag(k.id[2]);
    if (k.kind == PointKind::ThreePlanes)
      for (int i = 0; i < 3; ++i) flag(k.id[i]);
  };
  tbb::parallel_for(size_t(0), inputs.size(), [&](size_t i) {
    const RemeshInput& in = inputs[i];
    for (uint32_t t : in.triangles) flag(t);
    for (const PointKey& k : in.points) name(k);
    for (const ConstraintSegment& s : in.segments) {
      name(s.from);
      name(s.to);
      if (s.support.kind == Support::Kind::Plane) flag(s.support.a);
    }
  });
  const PlaneClasses classes(soup, named);
  std::vector<RemeshOutput> outputs(inputs.size());
  // One input per task: the few large inputs (a coplanar group of hundreds of triangles takes
  // a tenth of a second, a triangle crossed once microseconds) sit side by side in the list,
  // and TBB's default chunks left one thread with several of them (YAF_body4grommet, two
  // threads: 0.84-0.92 s against 0.59-0.64 s; one thread alike).
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, inputs.size(), 1),
      [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i < r.end(); ++i) outputs[i] = remesh(soup, inputs[i], classes);
      },
      tbb::simple_partitioner());
  return outputs;
}

}  // namespace csgeval::arrangement
