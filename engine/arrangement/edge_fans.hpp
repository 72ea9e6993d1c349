// The faces around every edge of the arrangement, and the PWN test on them: along every edge,
// each operand's incident faces must cancel (as a chain), or its winding number is undefined.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/arrangement/arrangement.hpp"

namespace csgeval::arrangement {

struct FanEntry {
  uint32_t face;
  bool forward;  // the face runs along the edge from its lower to its higher vertex
};

struct EdgeFan {
  uint32_t a, b;  // a < b
  uint32_t begin, end;  // range in EdgeFans::entries
};

struct EdgeFans {
  std::vector<EdgeFan> fans;
  std::vector<FanEntry> entries;
  std::vector<uint32_t> face_fans;  // 3 per face: the fan of edge (v[k], v[k+1])
};

// Vertex indices are below `vertex_count`.
EdgeFans build_edge_fans(const std::vector<ArrangementFace>& faces, uint32_t vertex_count);

// Throws NotClosedError naming the operands whose boundary does not cancel along some edge.
void check_closed(const EdgeFans& fans, const std::vector<ArrangementFace>& faces);

}  // namespace csgeval::arrangement
