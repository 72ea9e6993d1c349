// Quickhull in 3D (Barber, Dobkin, Huhdanpaa, "The Quickhull Algorithm for Convex Hulls", 1996)
// with exact predicates, making the decisions of CGAL's ch_quickhull_3_scan (what OpenSCAD
// 2021.01 runs) where they shape the result:
//  - every point outside the current hull is kept in the outside set of one facet it sees
//    strictly (orient3d > 0); a point that sees no facet is inside or on the hull and is dropped;
//  - the next point added is the farthest of a facet's outside set (here by the filter's double
//    estimate of its height: any point of the set gives the same hull, the farthest just keeps
//    the work low);
//  - the facets it replaces by a cone to their border: CGAL takes every facet the point is above
//    or in the plane of (orient3d >= 0), reached across edges. Then a vertex is removed exactly
//    when all its facets are so seen: such a vertex is no longer extreme, and a vertex with a
//    facet the point is strictly below stays extreme (its normal cone keeps a direction in which
//    the point is lower), as the new point is. Here the region is the facets the point is
//    strictly above plus the stars of the vertices to remove (each has a strictly seen facet,
//    since an extreme vertex's facet normals span space, so it is on that region's border):
//    the same vertices go, fewer flat facets are rebuilt (find_visible).
// So every vertex is extreme, as in CGAL's result. No new facet is degenerate: a border edge
// through which the point's line passes would have a non-extreme end, which is removed.
// The outside points of removed facets go to the new facets only: a point above a removed facet
// that is still outside the hull sees one of the new facets (the segment from it to the removed
// facet leaves the new hull through the cone).
#include "engine/geometry/quickhull_3d.hpp"

#include <optional>
#include <vector>

#include "kernel/plane_side.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::geometry {
namespace {

using kernel::Sign;
constexpr uint32_t kNone = 0xffffffffu;

// An outside point with its coordinates, so that moving outside sets reads memory in order.
struct OutsidePoint {
  Vec3 p;
  uint32_t id;
};

// Where the point being added lies with respect to a facet's plane.
enum class View : uint8_t { kAbove, kInPlane, kBelow };

struct Facet {
  uint32_t v[3];        // counter-clockwise seen from outside
  uint32_t next[3];     // next[e]: the facet across edge v[e] -> v[(e + 1) % 3]
  uint32_t viewed = 0;  // the insertion that last classified it, as `view`
  uint32_t region = 0;  // the region stamp when it is to be replaced
  View view = View::kBelow;
  bool alive = false;
  uint32_t farthest = 0;  // in `outside`, the point of greatest estimated height
  double farthest_height = 0;
  kernel::PlaneSide plane;
  std::vector<OutsidePoint> outside;  // the points that see it strictly; capacity kept on reuse
};

struct BorderEdge {
  uint32_t from, to, beyond;  // an edge of the visible region and the facet across it
};

class Quickhull {
 public:
  explicit Quickhull(std::span<const Vec3> points)
      : points_(points), leaving_(points.size(), kNone), vertex_mark_(points.size(), 0) {}

  // The tetrahedron a, b, c, d (orient3d(a, b, c, d) < 0), then every other point.
  void run(uint32_t a, uint32_t b, uint32_t c, uint32_t d);
  TriangleMesh mesh() const;

 private:
  Sign side(const Facet& f, Vec3 q, double& height) const {
    const std::optional<Sign> s = f.plane.filtered(q, height);
    return s ? *s : kernel::orient3d(points_[f.v[0]], points_[f.v[1]], points_[f.v[2]], q);
  }
  uint32_t new_facet(uint32_t a, uint32_t b, uint32_t c);
  // q goes to the outside set of the first of `candidates` it sees strictly, from `hint` on.
  bool assign(const OutsidePoint& q, std::span<const uint32_t> candidates, size_t& hint);
  void add_farthest_point(uint32_t f);
  View view(uint32_t f, Vec3 p);
  bool sees_all_around(uint32_t vertex, uint32_t f, Vec3 p);
  void add_star(uint32_t vertex, uint32_t f);
  bool border_is_one_cycle();
  void find_visible(uint32_t f, Vec3 p);
  void build_cone(uint32_t p);

  std::span<const Vec3> points_;
  std::vector<Facet> facets_;
  std::vector<uint32_t> free_;        // dead facets, reused
  std::vector<uint32_t> leaving_;      // per border vertex: the border edge leaving it, then its cone facet
  std::vector<uint32_t> vertex_mark_;  // per vertex: 2 region + 0 examined, + 1 starts a border edge
  std::vector<uint32_t> pending_;     // facets that may have an outside set
  std::vector<uint32_t> visible_, cone_;
  std::vector<BorderEdge> border_;
  std::vector<std::pair<uint32_t, uint32_t>> corners_;  // border vertex, a visible facet at it
  uint32_t insertion_ = 0, region_ = 0;
};

uint32_t Quickhull::new_facet(uint32_t a, uint32_t b, uint32_t c) {
  uint32_t id;
  if (free_.empty()) {
    id = uint32_t(facets_.size());
    facets_.emplace_back();
  } else {
    id = free_.back();
    free_.pop_back();
  }
  Facet& f = facets_[id];
  f.v[0] = a, f.v[1] = b, f.v[2] = c;
  f.viewed = f.region = 0;
  f.alive = true;
  f.farthest_height = 0;
  f.plane = kernel::PlaneSide(points_[a], points_[b], points_[c]);
  f.outside.clear();
  return id;
}

bool Quickhull::assign(const OutsidePoint& q, std::span<const uint32_t> candidates, size_t& hint) {
  for (size_t k = 0, n = candidates.size(); k < n; ++k) {
    const size_t i = hint + k < n ? hint + k : hint + k - n;
    Facet& f = facets_[candidates[i]];
    double height;
    if (side(f, q.p, height) != Sign::Positive) continue;
    if (f.outside.empty() || height > f.farthest_height)
      f.farthest = uint32_t(f.outside.size()), f.farthest_height = height;
    f.outside.push_back(q);
    hint = i;
    return true;
  }
  return false;
}

void Quickhull::run(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  const uint32_t t[4] = {new_facet(a, b, c), new_facet(a, d, b), new_facet(b, d, c), new_facet(c, d, a)};
  for (uint32_t f : t)
    for (int e = 0; e < 3; ++e)
      for (uint32_t g : t)
        for (int k = 0; k < 3; ++k)
          if (facets_[g].v[k] == facets_[f].v[(e + 1) % 3] && facets_[g].v[(k + 1) % 3] == facets_[f].v[e])
            facets_[f].next[e] = g;
  size_t hint = 0;
  for (uint32_t q = 0; q < points_.size(); ++q)
    if (q != a && q != b && q != c && q != d) assign({points_[q], q}, t, hint);
  for (uint32_t f : t)
    if (!facets_[f].outside.empty()) pending_.push_back(f);
  while (!pending_.empty()) {
    const uint32_t f = pending_.back();
    pending_.pop_back();
    if (facets_[f].alive && !facets_[f].outside.empty()) add_farthest_point(f);
  }
}

View Quickhull::view(uint32_t f, Vec3 p) {
  Facet& g = facets_[f];
  if (g.viewed != insertion_) {
    double height;
    const Sign s = side(g, p, height);
    g.view = s == Sign::Positive ? View::kAbove : s == Sign::Zero ? View::kInPlane : View::kBelow;
    g.viewed = insertion_;
  }
  return g.view;
}

// Around `vertex`, from its facet f on: g.next[index of vertex in g] is the next facet.
template <class Visit>
void around(std::vector<Facet>& facets, uint32_t vertex, uint32_t f, Visit visit) {
  uint32_t g = f;
  do {
    const Facet& h = facets[g];
    g = h.next[h.v[0] == vertex ? 0 : h.v[1] == vertex ? 1 : 2];
  } while (g != f && visit(g));
}

bool Quickhull::sees_all_around(uint32_t vertex, uint32_t f, Vec3 p) {
  bool all = true;
  around(facets_, vertex, f, [&](uint32_t g) { return all = view(g, p) != View::kBelow; });
  return all;
}

void Quickhull::add_star(uint32_t vertex, uint32_t f) {
  around(facets_, vertex, f, [&](uint32_t g) {
    if (facets_[g].region != region_) facets_[g].region = region_, visible_.push_back(g);
    return true;
  });
}

bool Quickhull::border_is_one_cycle() {
  border_.clear();
  for (uint32_t f : visible_) {
    const Facet& v = facets_[f];
    for (int e = 0; e < 3; ++e) {
      if (facets_[v.next[e]].region == region_) continue;
      uint32_t& mark = vertex_mark_[v.v[e]];
      if (mark == 2 * region_ + 1) return false;  // the region pinches at this vertex
      mark = 2 * region_ + 1;
      leaving_[v.v[e]] = uint32_t(border_.size());
      border_.push_back({v.v[e], v.v[(e + 1) % 3], v.next[e]});
    }
  }
  size_t length = 0;  // of the cycle through the first edge: not an annulus
  for (uint32_t e = 0; (length == 0 || e != 0) && length <= border_.size(); e = leaving_[border_[e].to]) ++length;
  return length == border_.size();
}

// The facets to replace by the cone from p: those p is strictly above (connected, from f), and
// the stars of their border vertices that p makes non-extreme, i.e. all of whose facets p is
// above or in the plane of. A point in the plane of a flat part (a cylinder's cap) so replaces
// only the part near it, not the whole flat part as CGAL's weak visibility does; the vertices
// removed are the same (see the top). Should that region pinch at a vertex, CGAL's region is
// taken instead: every facet p is above or in the plane of, connected to f.
void Quickhull::find_visible(uint32_t f, Vec3 p) {
  ++insertion_, ++region_;
  visible_.assign(1, f);
  facets_[f].region = region_;
  for (size_t i = 0; i < visible_.size(); ++i)
    for (uint32_t g : facets_[visible_[i]].next)
      if (facets_[g].region != region_ && view(g, p) == View::kAbove) facets_[g].region = region_, visible_.push_back(g);
  corners_.clear();
  for (uint32_t v : visible_)
    for (int e = 0; e < 3; ++e)
      if (facets_[facets_[v].next[e]].region != region_ && vertex_mark_[facets_[v].v[e]] != 2 * region_)
        vertex_mark_[facets_[v].v[e]] = 2 * region_, corners_.push_back({facets_[v].v[e], v});
  for (const auto& [vertex, at] : corners_)
    if (sees_all_around(vertex, at, p)) add_star(vertex, at);
  if (border_is_one_cycle()) return;
  ++region_;
  visible_.assign(1, f);
  facets_[f].region = region_;
  for (size_t i = 0; i < visible_.size(); ++i)
    for (uint32_t g : facets_[visible_[i]].next)
      if (facets_[g].region != region_ && view(g, p) != View::kBelow) facets_[g].region = region_, visible_.push_back(g);
  border_is_one_cycle();
}

// New facets (from, to, p) on the border edges, linked to the facets beyond and to each other
// (the border is one cycle: each of its vertices starts exactly one border edge).
void Quickhull::build_cone(uint32_t p) {
  cone_.clear();
  for (const BorderEdge& e : border_) {
    const uint32_t id = new_facet(e.from, e.to, p);
    Facet& beyond = facets_[e.beyond];
    for (int k = 0; k < 3; ++k)
      if (beyond.v[k] == e.to) beyond.next[k] = id;
    facets_[id].next[0] = e.beyond;
    leaving_[e.from] = id;
    cone_.push_back(id);
  }
  for (uint32_t id : cone_) {
    const uint32_t after = leaving_[facets_[id].v[1]];
    facets_[id].next[1] = after;
    facets_[after].next[2] = id;
  }
}

void Quickhull::add_farthest_point(uint32_t f) {
  const OutsidePoint p = facets_[f].outside[facets_[f].farthest];
  find_visible(f, p.p);
  build_cone(p.id);  // before the replaced facets are freed: their outside sets move from there
  size_t hint = 0;
  for (uint32_t v : visible_) {
    Facet& dead = facets_[v];
    for (const OutsidePoint& q : dead.outside)
      if (q.id != p.id) assign(q, cone_, hint);
    dead.outside.clear();
    dead.alive = false;
    free_.push_back(v);
  }
  for (uint32_t id : cone_)
    if (!facets_[id].outside.empty()) pending_.push_back(id);
}

// Sized exactly (V = F/2 + 2 for a closed triangulated sphere): leaves are kept until the
// arrangement, tens of millions of triangles for the largest models.
TriangleMesh Quickhull::mesh() const {
  TriangleMesh m;
  const size_t facets = facets_.size() - free_.size();
  m.triangles.reserve(facets);
  m.vertices.reserve(facets / 2 + 2);
  std::vector<uint32_t> index(points_.size(), kNone);
  for (const Facet& f : facets_) {
    if (!f.alive) continue;
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      uint32_t& i = index[f.v[k]];
      if (i == kNone) i = uint32_t(m.vertices.size()), m.vertices.push_back(points_[f.v[k]]);
      t[k] = i;
    }
    m.triangles.push_back(t);
  }
  return m;
}

}  // namespace

TriangleMesh quickhull_3d(std::span<const Vec3> points, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  Quickhull hull(points);
  hull.run(a, b, c, d);
  return hull.mesh();
}

}  // namespace csgeval::geometry
