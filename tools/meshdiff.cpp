// meshdiff: DESIGN.md's comparison of a result with a reference, as one JSON object on stdout.
//   meshdiff RESULT REFERENCE   figures of both, differences, "match"; exit 0 match, 1 differs
//   meshdiff FILE               figures of one mesh; exit 0 when it is a valid solid, 1 if not
//   meshdiff --face-distances OUT RESULT REFERENCE
//                               also writes OUT: for RESULT, then REFERENCE, a little-endian
//                               uint64 triangle count, then per triangle 10 float64 (its three
//                               vertices' x y z, its distance to the other surface); the
//                               regression report colours faces by it
// Exit 2 on bad usage or an unreadable file.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/io/read_mesh.hpp"
#include "tools/cli/json.hpp"
#include "tools/meshdiff/metrics.hpp"

namespace {

using csgeval::tools::JsonObject;

std::string vec(const csgeval::Vec3& v) {
  return "[" + std::string(csgeval::io::NumberText(v.x).view()) + ", " +
         std::string(csgeval::io::NumberText(v.y).view()) + ", " + std::string(csgeval::io::NumberText(v.z).view()) +
         "]";
}

JsonObject figures_json(const csgeval::tools::MeshFigures& f) {
  JsonObject o;
  o.integer("vertices", int64_t(f.vertices))
      .integer("triangles", int64_t(f.triangles))
      .number("volume", f.volume)
      .number("area", f.area)
      .raw("bbox", "[" + vec(f.bbox[0]) + ", " + vec(f.bbox[1]) + "]")
      .integer("components", int64_t(f.components))
      .integer("shells", int64_t(f.shells))
      .integer("euler", f.euler)
      .boolean("closed", f.closed)
      .integer("degenerate_triangles", int64_t(f.degenerate_triangles))
      .integer("self_intersections", int64_t(f.self_intersections))
      .integer("misoriented_shells", int64_t(f.misoriented_shells))
      .boolean("valid", f.valid());
  return o;
}

constexpr const char* kUsage =
    "usage: meshdiff [--face-distances OUT] RESULT [REFERENCE]  (STL, OFF, OBJ, AMF, 3MF)\n";

// One mesh's triangles with their distances, in the layout the usage line above describes
// (x86-64 and ARM64 are little-endian; the reader is thingicsg's report).
void write_face_distances(std::ofstream& out, const csgeval::TriangleMesh& m, const std::vector<double>& d) {
  const uint64_t count = m.triangles.size();
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  for (size_t i = 0; i < m.triangles.size(); ++i) {
    double record[10];
    for (int k = 0; k < 3; ++k) {
      const csgeval::Vec3& v = m.vertices[m.triangles[i][k]];
      record[3 * k] = v.x, record[3 * k + 1] = v.y, record[3 * k + 2] = v.z;
    }
    record[9] = d[i];
    out.write(reinterpret_cast<const char*>(record), sizeof record);
  }
}

void write_face_distances(const std::string& path, const csgeval::TriangleMesh& a, const csgeval::TriangleMesh& b) {
  std::ofstream out(path, std::ios::binary);
  write_face_distances(out, a, csgeval::tools::face_distances(a, b));
  write_face_distances(out, b, csgeval::tools::face_distances(b, a));
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files(argv + 1, argv + argc);
  std::string distances;
  if (files.size() >= 2 && files[0] == "--face-distances") {
    distances = files[1];
    files.erase(files.begin(), files.begin() + 2);
    if (files.size() != 2) files.clear();  // it needs both meshes
  }
  if (files.size() == 1 && (files[0] == "--help" || files[0] == "-h")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (files.empty() || files.size() > 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  try {
    const csgeval::TriangleMesh a = csgeval::io::read_mesh(files[0]);
    if (files.size() == 1) {
      const csgeval::tools::MeshFigures f = csgeval::tools::mesh_figures(a);
      std::printf("%s\n", figures_json(f).text().c_str());
      return f.valid() ? 0 : 1;
    }
    const csgeval::TriangleMesh b = csgeval::io::read_mesh(files[1]);
    const csgeval::tools::Comparison c = csgeval::tools::compare_meshes(a, b);
    if (!distances.empty()) write_face_distances(distances, a, b);
    std::string differences = "[";
    for (const std::string& d : c.differences) differences += (differences.size() > 1 ? ", " : "") + JsonObject::quoted(d);
    differences += "]";
    JsonObject o;
    o.object("result", figures_json(c.result))
        .object("reference", figures_json(c.reference))
        .number("volume_rel", c.volume_rel)
        .number("area_rel", c.area_rel)
        .number("bbox_rel", c.bbox_rel)
        .number("hausdorff", c.hausdorff)
        .number("hausdorff_rel", c.hausdorff_rel)
        .integer("hausdorff_samples", int64_t(c.hausdorff_samples))
        .boolean("match", c.match())
        .raw("differences", differences);
    std::printf("%s\n", o.text().c_str());
    return c.match() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meshdiff: %s\n", e.what());
    return 2;
  }
}
