#include "engine/extract/extract.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace csgeval::extract {

std::vector<std::array<uint32_t, 3>> extract_boundary(const arrangement::Arrangement& arr, const InsideFunction& inside,
                                                      std::vector<uint32_t>* faces) {
  std::vector<char> cell_inside(arr.cells.size());
  for (size_t c = 0; c < arr.cells.size(); ++c) cell_inside[c] = inside(arr.cells[c].winding) ? 1 : 0;
  // Refilled, not appended to: when a culled arrangement is built again in full
  // (evaluate_boolean), the same vector is passed twice, and stale entries of the culled
  // arrangement before the new ones gave merge_coplanar wrong parents (fuzz seed 410736 under
  // CSGEVAL_CULL_ALWAYS: "degenerate triangle in the triangulation").
  if (faces) faces->clear();
  // Each patch on the boundary contributes its faces, in patch order: counted, then placed side
  // by side (millions of faces).
  const size_t patches = arr.patches.size();
  std::vector<size_t> start(patches + 1, 0);
  std::vector<char> kept_back(patches, 0);
  for (size_t i = 0; i < patches; ++i) {
    const arrangement::Patch& p = arr.patches[i];
    // A culled arrangement's patches carry their sides' values (of the same function).
    const bool back = arr.classified ? p.back_inside : cell_inside[p.back_cell];
    const bool front = arr.classified ? p.front_inside : cell_inside[p.front_cell];
    kept_back[i] = back;
    start[i + 1] = start[i] + (back == front ? 0 : p.faces.size());
  }
  std::vector<std::array<uint32_t, 3>> out(start.back());
  if (faces) faces->resize(start.back());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, patches, 64), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) {
      size_t slot = start[i];
      if (slot == start[i + 1]) continue;
      for (uint32_t f : arr.patches[i].faces) {
        const arrangement::ArrangementFace& face = arr.faces[f];
        // Patch orientation keeps the inside behind when the back cell is inside.
        const bool keep = kept_back[i] != face.flipped;
        out[slot] = keep ? face.v : std::array<uint32_t, 3>{face.v[0], face.v[2], face.v[1]};
        if (faces) (*faces)[slot] = f;
        ++slot;
      }
    }
  });
  return out;
}

}  // namespace csgeval::extract
