// OpenSCAD's convexity test before a boolean (cgalutils.cc, is_approximately_convex), with the
// same double-precision CGAL kernel so that borderline cases decide alike.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/normal_vector_newell_3.h>

#include <bit>
#include <cstdint>
#include <queue>
#include <vector>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {
namespace {

using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Plane = K::Plane_3;
using Edge = std::pair<Vec3, Vec3>;  // equal when both ends are equal, as OpenSCAD's VecPairCompare

// The edges' facets: an open-addressing table (OpenSCAD's std::map is only looked up, never
// walked in order, so a hash gives its answers; one flat array instead of a node per edge).
// Equal edges (-0 and 0 are equal coordinates) share a hash.
class EdgeTable {
 public:
  explicit EdgeTable(size_t edges) {
    size_t n = 16;
    while (n < 2 * edges) n *= 2;
    slots_.assign(n, 0);
    entries_.reserve(edges);
  }
  // The facet of edge e, or -1.
  int find(const Edge& e) const {
    for (size_t i = hash(e) & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i] == 0) return -1;
      const auto& [key, facet] = entries_[slots_[i] - 1];
      if (key == e) return facet;
    }
  }
  // Adds e (not present) with its facet.
  void insert(const Edge& e, int facet) {
    size_t i = hash(e) & (slots_.size() - 1);
    while (slots_[i] != 0) i = (i + 1) & (slots_.size() - 1);
    entries_.push_back({e, facet});
    slots_[i] = uint32_t(entries_.size());
  }

 private:
  static size_t hash(const Edge& e) {
    uint64_t h = 0;
    for (const Vec3* v : {&e.first, &e.second})
      for (int k = 0; k < 3; ++k) h = mix(h ^ std::bit_cast<uint64_t>((*v)[k] + 0.0));
    return size_t(h);
  }
  // splitmix64's finalizer: every input bit reaches the low bits the table uses.
  static uint64_t mix(uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  }
  std::vector<uint32_t> slots_;  // entry + 1, 0 empty
  std::vector<std::pair<Edge, int>> entries_;
};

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
  size_t edges = 0;
  for (size_t i = 0; i < ps.polygon_count(); ++i) edges += ps.polygon(i).size();
  EdgeTable edge_to_facet(edges);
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
        if (edge_to_facet.find(e) >= 0) return false;  // non-manifold
        edge_to_facet.insert(e, int(i));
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
      const int other = edge_to_facet.find(Edge(poly[(j + 1) % n], poly[j]));
      if (other < 0) return false;  // open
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
  std::vector<char> explored(n_polys, 0);
  size_t explored_count = 1;
  explored[0] = 1;
  std::queue<int> to_visit;
  to_visit.push(0);
  while (!to_visit.empty()) {
    const int f = to_visit.front();
    to_visit.pop();
    auto poly = ps.polygon(f);
    for (size_t i = 0; i < poly.size(); ++i) {
      const size_t j = (i + 1) % poly.size();
      const int other = edge_to_facet.find(Edge(poly[j], poly[i]));
      if (other < 0) return false;
      if (!explored[size_t(other)]) {
        explored[size_t(other)] = 1;
        ++explored_count;
        to_visit.push(other);
      }
    }
  }
  return explored_count == n_polys;
}

}  // namespace csgeval::geometry
