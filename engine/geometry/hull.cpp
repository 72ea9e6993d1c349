// Convex hulls with CGAL, the kernels OpenSCAD 2021.01 uses: 3D on Epick (exact predicates, the
// hull's vertices are input points), 2D on Cartesian<double> (applyHull2D).
#include <CGAL/Cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>

#include <list>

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
