#include "engine/io/read_mesh.hpp"

#include <fstream>
#include <sstream>

#include "engine/compile/leaf_mesh.hpp"
#include "engine/geometry/imports.hpp"
#include "engine/geometry/node_support.hpp"
#include "engine/mesh/mesh_builder.hpp"
#include "base/diagnostics.hpp"

namespace csgeval::io {

namespace {

// "v x y z" and "f a b c ..." lines (1-based, negative = from the end, "a/t/n" forms).
geometry::PolySet read_obj(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw geometry::MissingFile("cannot open '" + file.string() + "'");
  std::vector<Vec3> v;
  geometry::PolySet ps;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    s.imbue(std::locale::classic());
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Vec3 p;
      if (!(s >> p.x >> p.y >> p.z)) throw geometry::ImportFailure("bad OBJ vertex line '" + line + "'");
      v.push_back(p);
    } else if (tag == "f") {
      ps.begin_polygon();
      for (std::string corner; s >> corner;) {
        long i = std::stol(corner.substr(0, corner.find('/')));
        if (i < 0) i += long(v.size()) + 1;
        if (i < 1 || i > long(v.size())) throw geometry::ImportFailure("OBJ face index out of range in '" + line + "'");
        ps.append_vertex(v[size_t(i - 1)]);
      }
    }
  }
  return ps;
}

}  // namespace

TriangleMesh read_mesh(const std::filesystem::path& file) {
  const std::string ext = geometry::lower_extension(file);
  try {
    geometry::PolySet ps;
    if (ext == ".stl") ps = geometry::import_stl(file);
    else if (ext == ".off") ps = geometry::import_off(file);
    else if (ext == ".obj") ps = read_obj(file);
    else if (ext == ".amf") ps = geometry::import_amf(file);
    else if (ext == ".3mf") ps = geometry::import_3mf(file);
    else throw Error(file.string() + ": unknown mesh format (stl, off, obj, amf, 3mf)");
    // Triangles as the file has them (a float32 file may collapse a sliver to a segment: it stays,
    // a degenerate triangle); larger polygons triangulated.
    MeshBuilder b;
    geometry::PolySet polygons;
    for (size_t i = 0; i < ps.polygon_count(); ++i) {
      const auto poly = ps.polygon(i);
      if (poly.size() == 3) {
        b.triangle_as_is(poly[0], poly[1], poly[2]);
      } else {
        polygons.begin_polygon();
        for (const Vec3& v : poly) polygons.append_vertex(v);
      }
    }
    TriangleMesh rest = compile::triangulate_polyset(polygons);
    for (const Triangle& t : rest.triangles) b.triangle(rest.vertices[t[0]], rest.vertices[t[1]], rest.vertices[t[2]]);
    return b.take();
  } catch (const geometry::ImportFailure& e) {
    throw Error(file.string() + ": " + e.what());
  } catch (const std::logic_error& e) {  // std::stol on a malformed index
    throw Error(file.string() + ": " + e.what());
  }
}

}  // namespace csgeval::io
