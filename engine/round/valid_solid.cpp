#include "engine/round/valid_solid.hpp"

#include "engine/mesh/mesh_checks.hpp"
#include "engine/mesh/shell_orientation.hpp"
#include "engine/round/self_intersections.hpp"

namespace csgeval::round {

Validity check_validity(const TriangleMesh& input, bool test_crossings) {
  const TriangleMesh mesh = without_collapsed_triangles(input);
  Validity v;
  v.closed = is_closed(mesh);
  v.degenerate_triangles = count_degenerate_triangles(input);
  if (!test_crossings) return v;
  v.self_intersections = find_self_intersections(mesh).size();
  if (v.closed && v.self_intersections == 0) v.misoriented_shells = misoriented_shells(mesh);
  return v;
}

}  // namespace csgeval::round
