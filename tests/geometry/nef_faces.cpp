#include "tests/geometry/nef_faces.hpp"

#include <CGAL/Cartesian.h>
#include <CGAL/Gmpq.h>
#include <CGAL/IO/Nef_polyhedron_iostream_3.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>

#include <algorithm>
#include <iterator>
#include <sstream>

namespace csgeval::geometry::test {
namespace {

// OpenSCAD 2021.01's kernel: its .nef3 files read back as written.
using Kernel = CGAL::Cartesian<CGAL::Gmpq>;
using Nef = CGAL::Nef_polyhedron_3<Kernel>;

ExactPoint exact(const Kernel::Point_3& p) {
  return {mpq_class(p.x().mpq()), mpq_class(p.y().mpq()), mpq_class(p.z().mpq())};
}

// Each boundary facet seen from the solid's inside (the halffacet whose volume is marked).
std::vector<NefFace> faces_of(const Nef& nef) {
  std::vector<NefFace> faces;
  for (auto f = nef.halffacets_begin(); f != nef.halffacets_end(); ++f) {
    if (!f->incident_volume()->mark() || f->twin()->incident_volume()->mark()) continue;
    NefFace face;
    for (auto c = f->facet_cycles_begin(); c != f->facet_cycles_end(); ++c) {
      if (!c.is_shalfedge()) continue;
      Nef::SHalfedge_const_handle start(c), e(c);
      FaceCycle cycle;
      do {
        cycle.push_back(exact(e->source()->source()->point()));
        e = e->next();
      } while (e != start);
      std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
      face.push_back(std::move(cycle));
    }
    std::sort(face.begin(), face.end());
    faces.push_back(std::move(face));
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

std::string show(const NefFace& face) {
  std::ostringstream s;
  for (const FaceCycle& c : face) {
    s << (&c == &face.front() ? "" : " / ");
    for (const ExactPoint& p : c) s << "(" << p[0] << " " << p[1] << " " << p[2] << ")";
  }
  return s.str();
}

}  // namespace

std::vector<NefFace> nef3_faces(const std::string& nef3) {
  std::istringstream in(nef3);
  Nef nef;
  in >> nef;
  return faces_of(nef);
}

std::vector<NefFace> nef_faces(const TriangleMesh& mesh) {
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  std::vector<Kernel::Point_3> points;
  for (const Vec3& v : mesh.vertices) points.emplace_back(CGAL::Gmpq(v.x), CGAL::Gmpq(v.y), CGAL::Gmpq(v.z));
  std::vector<std::vector<std::size_t>> polygons;
  for (const Triangle& t : mesh.triangles) polygons.push_back({t[0], t[1], t[2]});
  Polyhedron p;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, p);
  return faces_of(Nef(p));
}

std::string describe_faces(const std::vector<NefFace>& ours, const std::vector<NefFace>& ref) {
  std::vector<NefFace> only_ours, only_ref;
  std::set_difference(ours.begin(), ours.end(), ref.begin(), ref.end(), std::back_inserter(only_ours));
  std::set_difference(ref.begin(), ref.end(), ours.begin(), ours.end(), std::back_inserter(only_ref));
  std::ostringstream s;
  s << ours.size() << " faces here, " << ref.size() << " in OpenSCAD; " << only_ours.size() << " only here, "
    << only_ref.size() << " only in OpenSCAD.";
  for (size_t i = 0; i < std::min<size_t>(only_ours.size(), 3); ++i) s << "\n  here: " << show(only_ours[i]);
  for (size_t i = 0; i < std::min<size_t>(only_ref.size(), 3); ++i) s << "\n  OpenSCAD: " << show(only_ref[i]);
  return s.str();
}

}  // namespace csgeval::geometry::test
