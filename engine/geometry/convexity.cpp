// OpenSCAD's convexity test before a boolean (cgalutils.cc, is_approximately_convex), with the
// same double-precision CGAL kernel so that borderline cases decide alike.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/normal_vector_newell_3.h>

#include <map>
#include <queue>
#include <set>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {
namespace {

using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Plane = K::Plane_3;
using Edge = std::pair<Vec3, Vec3>;  // compared lexicographically, as OpenSCAD's VecPairCompare

Point to_point(const Vec3& v) { return Point(v.x, v.y, v.z); }

}  // namespace

bool is_convex(const PolySet& tessellated) {
  if (tessellated.convex == Convexity::kConvex || tessellated.empty()) return true;
  if (tessellated.convex == Convexity::kNotConvex) return false;
  return is_approximately_convex(tessellated);
}

// Every edge shared by exactly two faces in opposite directions, every dihedral angle convex or
// within 0.1 degree of flat, and all faces reachable from the first.
bool is_approximately_convex(const PolySet& ps) {
  const double angle_threshold = cos_degrees(.1);
  std::map<Edge, int> edge_to_facet;
  std::vector<Plane> planes;
  const size_t n_polys = ps.polygon_count();
  planes.reserve(n_polys);
  for (size_t i = 0; i < n_polys; ++i) {
    Plane plane;
    auto poly = ps.polygon(i);
    const size_t n = poly.size();
    if (n >= 3) {
      std::vector<Point> v(n);
      for (size_t j = 0; j < n; ++j) {
        v[j] = to_point(poly[j]);
        Edge e(poly[j], poly[(j + 1) % n]);
        if (edge_to_facet.count(e)) return false;  // non-manifold
        edge_to_facet[e] = int(i);
      }
      Vector normal;
      CGAL::normal_vector_newell_3(v.begin(), v.end(), normal);
      plane = Plane(v[0], normal);
    }
    planes.push_back(plane);
  }
  for (size_t i = 0; i < n_polys; ++i) {
    auto poly = ps.polygon(i);
    const size_t n = poly.size();
    if (n < 3) continue;
    for (size_t j = 0; j < n; ++j) {
      auto it = edge_to_facet.find(Edge(poly[(j + 1) % n], poly[j]));
      if (it == edge_to_facet.end()) return false;  // open
      const int other = it->second;
      const Point p = to_point(poly[(j + 2) % n]);
      if (planes[other].has_on_positive_side(p)) {
        const Vector u = planes[other].orthogonal_vector();
        const Vector v = planes[i].orthogonal_vector();
        const double cos_angle = u / std::sqrt(u * u) * v / std::sqrt(v * v);
        if (cos_angle < angle_threshold) return false;
      }
    }
  }
  if (n_polys == 0) return true;
  std::set<int> explored{0};
  std::queue<int> to_visit;
  to_visit.push(0);
  while (!to_visit.empty()) {
    const int f = to_visit.front();
    to_visit.pop();
    auto poly = ps.polygon(f);
    for (size_t i = 0; i < poly.size(); ++i) {
      const size_t j = (i + 1) % poly.size();
      auto it = edge_to_facet.find(Edge(poly[j], poly[i]));
      if (it == edge_to_facet.end()) return false;
      if (explored.insert(it->second).second) to_visit.push(it->second);
    }
  }
  return explored.size() == n_polys;
}

}  // namespace csgeval::geometry
