// nef3_to_off: OpenSCAD's exact result (`openscad -o X.nef3`, a CGAL Nef polyhedron) as an OFF
// triangle mesh with double coordinates, for meshdiff. Used by tools/scad-examples-geometry.sh.
//   nef3_to_off IN.nef3 OUT.off
#include <CGAL/Cartesian.h>
#include <CGAL/Gmpq.h>
#include <CGAL/IO/Nef_polyhedron_iostream_3.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>

#include <cstdio>
#include <fstream>
#include <vector>

using Kernel = CGAL::Cartesian<CGAL::Gmpq>;  // OpenSCAD 2021.01's CGAL_Kernel3
using Nef = CGAL::Nef_polyhedron_3<Kernel>;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: nef3_to_off IN.nef3 OUT.off\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  Nef nef;
  in >> nef;
  if (!in && !in.eof()) {
    std::fprintf(stderr, "nef3_to_off: cannot read %s\n", argv[1]);
    return 1;
  }
  std::vector<Kernel::Point_3> points;
  std::vector<std::vector<std::size_t>> faces;
  CGAL::convert_nef_polyhedron_to_polygon_soup(nef, points, faces, true);
  std::FILE* out = std::fopen(argv[2], "w");
  if (!out) return 1;
  std::fprintf(out, "OFF\n%zu %zu 0\n", points.size(), faces.size());
  for (const auto& p : points)
    std::fprintf(out, "%.17g %.17g %.17g\n", CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  for (const auto& f : faces) {
    std::fprintf(out, "%zu", f.size());
    for (std::size_t i : f) std::fprintf(out, " %zu", i);
    std::fprintf(out, "\n");
  }
  return std::fclose(out) == 0 ? 0 : 1;
}
