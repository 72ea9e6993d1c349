#include "engine/extract/extract.hpp"

namespace csgeval::extract {

std::vector<std::array<uint32_t, 3>> extract_boundary(const arrangement::Arrangement& arr, const InsideFunction& inside,
                                                      std::vector<uint32_t>* faces) {
  std::vector<char> cell_inside(arr.cells.size());
  for (size_t c = 0; c < arr.cells.size(); ++c) cell_inside[c] = inside(arr.cells[c].winding) ? 1 : 0;
  std::vector<std::array<uint32_t, 3>> out;
  // Refilled, not appended to: when a culled arrangement is built again in full
  // (evaluate_boolean), the same vector is passed twice, and stale entries of the culled
  // arrangement before the new ones gave merge_coplanar wrong parents (fuzz seed 410736 under
  // CSGEVAL_CULL_ALWAYS: "degenerate triangle in the triangulation").
  if (faces) faces->clear();
  for (const arrangement::Patch& p : arr.patches) {
    // A culled arrangement's patches carry their sides' values (of the same function).
    bool back = arr.classified ? p.back_inside : cell_inside[p.back_cell];
    bool front = arr.classified ? p.front_inside : cell_inside[p.front_cell];
    if (back == front) continue;
    for (uint32_t f : p.faces) {
      const arrangement::ArrangementFace& face = arr.faces[f];
      // Patch orientation keeps the inside behind when the back cell is inside.
      bool keep = back != face.flipped;
      out.push_back(keep ? face.v : std::array<uint32_t, 3>{face.v[0], face.v[2], face.v[1]});
      if (faces) faces->push_back(f);
    }
  }
  return out;
}

}  // namespace csgeval::extract
