// Convex hulls as OpenSCAD 2021.01 computes them: 3D through the exact hull (exact_hull_3d.cpp,
// the hull CGAL's convex_hull_3 gives on Epick), 2D with CGAL on Cartesian<double> as applyHull2D
// does (its inexact predicates decide near-collinear points as OpenSCAD's do).
#include <CGAL/Cartesian.h>
#include <CGAL/convex_hull_2.h>

#include <list>

#include "engine/geometry/exact_hull_3d.hpp"
#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {
namespace {

void append_facets(const TriangleMesh& m, PolySet& result) {
  for (const Triangle& t : m.triangles) {
    result.begin_polygon();
    for (uint32_t i : t) result.append_vertex(m.vertices[i]);
  }
  result.convex = Convexity::kConvex;
}

}  // namespace

// applyHull: no hull of 3 points or fewer (counted with repeats); CGAL's facets written as they
// are (createPolySetFromPolyhedron), a flat hull as its one-sided polygon.
bool hull_3d(const std::vector<Vec3>& points, PolySet& result) {
  if (points.size() <= 3) return false;
  append_facets(exact_hull_3d(points).mesh, result);
  return !result.empty();
}

// applyMinkowski's hull of a point sum: hull, keep the vertices that are neither on a line
// through two hull neighbours nor in a flat neighbourhood, hull again. CGAL's hull has only
// extreme vertices, none of which is either, so the second hull is the first; except a flat
// hull, all of whose vertices are in a flat neighbourhood: nothing is left, no hull.
bool hull_3d_strict(const std::vector<Vec3>& points, PolySet& result) {
  if (points.size() <= 3) return false;
  const Hull3 hull = exact_hull_3d(points);
  if (hull.dimension < 3) return false;
  append_facets(hull.mesh, result);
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
