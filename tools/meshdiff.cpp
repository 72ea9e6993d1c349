// meshdiff: DESIGN.md's comparison of a result with a reference, as one JSON object on stdout.
//   meshdiff RESULT REFERENCE   figures of both, differences, "match"; exit 0 match, 1 differs
//   meshdiff FILE               figures of one mesh; exit 0 when it is a valid solid, 1 if not
// Exit 2 on bad usage or an unreadable file.
#include <cstdio>
#include <exception>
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

constexpr const char* kUsage = "usage: meshdiff RESULT [REFERENCE]  (STL, OFF, OBJ, AMF, 3MF)\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files(argv + 1, argv + argc);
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
