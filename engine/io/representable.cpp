#include "engine/io/representable.hpp"

#include "engine/compile/shell_orientation.hpp"
#include "engine/evaluate.hpp"
#include "engine/extract/boolean_functions.hpp"
#include "engine/io/mesh_builder.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "engine/round/self_intersections.hpp"
#include "parser/diagnostics.hpp"

namespace csgeval::io {

namespace {

constexpr int kMaxRepairs = 8;

// Nearest floats; vertices that meet are merged and triangles left with a repeated vertex go
// (which keeps every edge cancelling, so the mesh stays closed).
TriangleMesh round_to_float(const TriangleMesh& mesh) {
  MeshBuilder b;
  std::vector<uint32_t> index(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    index[i] = b.vertex({double(float(v.x)), double(float(v.y)), double(float(v.z))});
  }
  for (const Triangle& t : mesh.triangles) b.triangle(index[t[0]], index[t[1]], index[t[2]]);
  return b.take();
}

}  // namespace

Precision precision_of(Format f) { return is_binary(f) ? Precision::kFloat : Precision::kDouble; }

Validity check_validity(const TriangleMesh& mesh) {
  Validity v;
  v.closed = is_closed(mesh);
  v.degenerate_triangles = count_degenerate_triangles(mesh);
  v.self_intersections = round::find_self_intersections(mesh).size();
  if (v.closed && v.self_intersections == 0) v.misoriented_shells = compile::misoriented_shells(mesh);
  return v;
}

TriangleMesh make_representable(const TriangleMesh& mesh, Precision p) {
  if (p == Precision::kDouble || mesh.empty()) return mesh;
  TriangleMesh current = round_to_float(mesh);
  for (int pass = 0; pass < kMaxRepairs; ++pass) {
    if (check_validity(current).valid()) return current;
    const TriangleMesh operands[1] = {std::move(current)};
    try {
      current = round_to_float(evaluate_boolean(operands, extract::union_of()));
    } catch (const std::exception& e) {
      throw Error(std::string("cannot round the result to float precision: ") + e.what());
    }
  }
  if (check_validity(current).valid()) return current;
  throw Error("cannot round the result to float precision without self-intersections");
}

}  // namespace csgeval::io
