// Convex hulls with CGAL, the kernels OpenSCAD 2021.01 uses: 3D on Epick (exact predicates, the
// hull's vertices are input points), 2D on Cartesian<double> (applyHull2D).
#include <CGAL/Cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <list>
#include <unordered_map>

#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

bool hull_3d(const std::vector<Vec3>& points, PolySet& result) {
  if (points.size() <= 3) return false;
  std::list<Epick::Point_3> pts;
  for (const Vec3& p : points) pts.emplace_back(p.x, p.y, p.z);
  CGAL::Polyhedron_3<Epick> r;
  try {
    CGAL::convex_hull_3(pts.begin(), pts.end(), r);
  } catch (const std::exception&) {
    return false;
  }
  // createPolySetFromPolyhedron: facets in order, vertices counter-clockwise.
  for (auto f = r.facets_begin(); f != r.facets_end(); ++f) {
    result.begin_polygon();
    auto h = f->facet_begin(), end = h;
    do {
      const auto& p = h->vertex()->point();
      result.append_vertex({p.x(), p.y(), p.z()});
    } while (++h != end);
  }
  result.convex = Convexity::kConvex;
  return !result.empty();
}

Polygon2d hull_2d(const std::vector<const Polygon2d*>& children) {
  using Point2 = CGAL::Point_2<CGAL::Cartesian<double>>;
  std::list<Point2> points;
  for (const Polygon2d* p : children)
    if (p)
      for (const Outline2d& o : p->outlines)
        for (const Vec2& v : o.vertices) points.emplace_back(v.x, v.y);
  Polygon2d out;
  if (points.empty()) return out;
  std::list<Point2> result;
  try {
    CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(result));
  } catch (const std::exception&) {
    return out;
  }
  Outline2d o;
  for (const Point2& p : result) o.vertices.push_back({p.x(), p.y()});
  out.outlines.push_back(std::move(o));
  return out;  // not flagged sanitized, as OpenSCAD's
}

}  // namespace csgeval::geometry

namespace csgeval::geometry {

// applyMinkowski's hull of a point sum: hull, keep the vertices that are neither on a line
// through two hull neighbours nor in a flat neighbourhood, hull again.
bool hull_3d_strict(const std::vector<Vec3>& points, PolySet& result) {
  if (points.size() <= 3) return false;
  using Poly = CGAL::Polyhedron_3<Epick>;
  std::vector<Epick::Point_3> pts;
  pts.reserve(points.size());
  for (const Vec3& p : points) pts.emplace_back(p.x, p.y, p.z);
  Poly r;
  try {
    CGAL::convex_hull_3(pts.begin(), pts.end(), r);
  } catch (const std::exception&) {
    return false;
  }
  std::vector<Epick::Point_3> strict;
  for (auto v = r.vertices_begin(); v != r.vertices_end(); ++v) {
    const Epick::Point_3& p = v->point();
    auto h = v->halfedge(), e = h;
    bool collinear = false, coplanar = true;
    do {
      const Epick::Point_3& q = h->opposite()->vertex()->point();
      if (coplanar && !CGAL::coplanar(p, q, h->next_on_vertex()->opposite()->vertex()->point(),
                                      h->next_on_vertex()->next_on_vertex()->opposite()->vertex()->point()))
        coplanar = false;
      for (auto j = h->next_on_vertex(); j != h && !collinear && !coplanar; j = j->next_on_vertex())
        if (CGAL::collinear(p, q, j->opposite()->vertex()->point())) collinear = true;
      h = h->next_on_vertex();
    } while (h != e && !collinear);
    if (!collinear && !coplanar) strict.push_back(p);
  }
  std::vector<Vec3> keep;
  for (const auto& p : strict) keep.push_back({p.x(), p.y(), p.z()});
  return hull_3d(keep, result);
}

}  // namespace csgeval::geometry

namespace csgeval::geometry {

// A closed, consistently oriented triangle mesh whose every edge is convex or flat (exact
// orientation tests) bounds a convex body (a locally convex closed surface is convex), which is
// then the convex hull of its vertices. Primitives flagged convex are nearly that after snapping:
// their planar quads, split in two, may bend the wrong way by a rounding error; flipping such a
// reflex diagonal only adds volume, so the flips end, and when they end the mesh is the hull
// (as a set; its vertices are the hull's plus some on flat faces, which no Nef keeps). Far cheaper
// than a hull of many near-cospherical points. A vertex that snapping pushed inside shows up as a
// reflex edge whose flip would duplicate an edge; if it has three neighbours and lies below them it
// is removed (it is inside the hull). Any doubt (open, non-manifold, a degenerate triangle, another
// kind of blocked flip, too many flips, inside-out) returns false and the caller runs hull_3d.
bool convexify_closed_mesh(TriangleMesh& m) {
  constexpr uint32_t kRemoved = 0xffffffffu;
  auto& tris = m.triangles;
  if (tris.size() < 4) return false;
  auto key = [](uint32_t a, uint32_t b) { return (uint64_t(a) << 32) | b; };
  auto pt = [&](uint32_t i) { return Epick::Point_3(m.vertices[i].x, m.vertices[i].y, m.vertices[i].z); };
  std::unordered_map<uint64_t, uint32_t> edge_tri;  // directed edge -> triangle
  edge_tri.reserve(tris.size() * 3);
  for (uint32_t ti = 0; ti < tris.size(); ++ti) {
    const Triangle& t = tris[ti];
    if (CGAL::collinear(pt(t[0]), pt(t[1]), pt(t[2]))) return false;
    for (int k = 0; k < 3; ++k)
      if (!edge_tri.emplace(key(t[k], t[(k + 1) % 3]), ti).second) return false;
  }
  for (const auto& [e, ti] : edge_tri)
    if (!edge_tri.count(key(uint32_t(e & 0xffffffffu), uint32_t(e >> 32)))) return false;
  auto apex = [&](uint32_t ti, uint32_t a, uint32_t b) {
    const Triangle& t = tris[ti];
    for (int k = 0; k < 3; ++k)
      if (t[k] != a && t[k] != b) return t[k];
    return t[0];
  };
  std::vector<std::pair<uint32_t, uint32_t>> work;
  for (const Triangle& t : tris)
    for (int k = 0; k < 3; ++k)
      if (t[k] < t[(k + 1) % 3]) work.push_back({t[k], t[(k + 1) % 3]});
  size_t budget = 4 * tris.size() + 16;
  while (!work.empty()) {
    const auto [a, b] = work.back();
    work.pop_back();
    auto i1 = edge_tri.find(key(a, b)), i2 = edge_tri.find(key(b, a));
    if (i1 == edge_tri.end() || i2 == edge_tri.end()) continue;  // flipped away meanwhile
    const uint32_t t1 = i1->second, t2 = i2->second;
    const uint32_t c = apex(t1, a, b), d = apex(t2, b, a);
    // Triangle t1 = (a, b, c) counter-clockwise from outside: d must not be above it.
    if (CGAL::orientation(pt(a), pt(b), pt(c), pt(d)) != CGAL::POSITIVE) continue;
    if (budget-- == 0) return false;
    // c-d already an edge: a (or b) has only three neighbours and dips below them; it lies
    // inside the hull, so it goes and its three triangles become one (again adding volume).
    auto remove_degree3 = [&](uint32_t gone, uint32_t t3, uint32_t p, uint32_t q, uint32_t r) {
      // The link of `gone` is p -> q -> r -> p (counter-clockwise from outside).
      if (CGAL::orientation(pt(p), pt(q), pt(r), pt(gone)) == CGAL::POSITIVE) return false;
      if (CGAL::collinear(pt(p), pt(q), pt(r))) return false;
      for (uint32_t n : {p, q, r}) edge_tri.erase(key(gone, n)), edge_tri.erase(key(n, gone));
      tris[t1] = {p, q, r};
      tris[t2] = {kRemoved, kRemoved, kRemoved};
      tris[t3] = {kRemoved, kRemoved, kRemoved};
      edge_tri[key(p, q)] = t1, edge_tri[key(q, r)] = t1, edge_tri[key(r, p)] = t1;
      for (auto [u, v] : {std::pair{p, q}, std::pair{q, r}, std::pair{r, p}}) work.push_back({std::min(u, v), std::max(u, v)});
      return true;
    };
    if (auto cd = edge_tri.find(key(c, d)); cd != edge_tri.end()) {
      // Triangle (a, c, d) closes the fan of a: link b -> c -> d.
      const Triangle& t3 = tris[cd->second];
      if (std::find(t3.begin(), t3.end(), a) == t3.end() || !remove_degree3(a, cd->second, b, c, d)) return false;
      continue;
    }
    if (auto dc = edge_tri.find(key(d, c)); dc != edge_tri.end()) {
      // Triangle (b, d, c) closes the fan of b: link c -> a -> d.
      const Triangle& t3 = tris[dc->second];
      if (std::find(t3.begin(), t3.end(), b) == t3.end() || !remove_degree3(b, dc->second, c, a, d)) return false;
      continue;
    }
    if (CGAL::collinear(pt(c), pt(a), pt(d)) || CGAL::collinear(pt(d), pt(b), pt(c))) return false;
    edge_tri.erase(i1);
    edge_tri.erase(key(b, a));
    tris[t1] = {c, a, d};
    tris[t2] = {d, b, c};
    edge_tri[key(c, a)] = t1, edge_tri[key(a, d)] = t1, edge_tri[key(d, c)] = t1;
    edge_tri[key(d, b)] = t2, edge_tri[key(b, c)] = t2, edge_tri[key(c, d)] = t2;
    for (auto [u, v] : {std::pair{c, a}, std::pair{a, d}, std::pair{d, b}, std::pair{b, c}})
      work.push_back({std::min(u, v), std::max(u, v)});
  }
  // Drop removed triangles and vertices.
  tris.erase(std::remove_if(tris.begin(), tris.end(), [](const Triangle& t) { return t[0] == kRemoved; }), tris.end());
  std::vector<uint32_t> remap(m.vertices.size(), kRemoved);
  std::vector<Vec3> kept;
  for (Triangle& t : tris)
    for (uint32_t& i : t) {
      if (remap[i] == kRemoved) remap[i] = uint32_t(kept.size()), kept.push_back(m.vertices[i]);
      i = remap[i];
    }
  m.vertices = std::move(kept);
  // One piece turning once around: Euler characteristic 2, positive volume.
  const long v = long(m.vertices.size()), f = long(tris.size()), e = f * 3 / 2;
  if (v - e + f != 2) return false;
  double volume6 = 0;
  for (const Triangle& t : tris) volume6 += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
  return volume6 > 0;
}

}  // namespace csgeval::geometry
