#include "engine/arrangement/patches.hpp"

#include <numeric>

namespace csgeval::arrangement {

namespace {

// Disjoint sets of faces whose links carry a parity: whether a face is oriented opposite to
// its parent. Roots are the smallest face of their set (union by index: deterministic), and
// a sequential pass over the edges touches only these two small arrays, not the faces.
class OrientedSets {
 public:
  explicit OrientedSets(size_t n) : parent_(n), parity_(n, 0) { std::iota(parent_.begin(), parent_.end(), 0u); }

  // The root of x, and x's orientation relative to it; compresses the path.
  uint32_t find(uint32_t x, uint8_t& parity) {
    uint32_t r = x;
    uint8_t p = 0;
    while (parent_[r] != r) {
      p ^= parity_[r];
      r = parent_[r];
    }
    for (uint32_t y = x, py = p; parent_[y] != y;) {
      uint32_t next = parent_[y];
      uint8_t pn = uint8_t(py ^ parity_[y]);
      parent_[y] = r;
      parity_[y] = uint8_t(py);
      y = next;
      py = pn;
    }
    parity = p;
    return r;
  }
  // Joins a and b with b's orientation = a's xor `relative`; false when they are joined
  // already with the other orientation (a non-orientable patch).
  bool join(uint32_t a, uint32_t b, uint8_t relative) {
    uint8_t pa, pb;
    uint32_t ra = find(a, pa), rb = find(b, pb);
    if (ra == rb) return (pa ^ pb) == relative;
    uint8_t link = uint8_t(pa ^ pb ^ relative);
    if (ra < rb) {
      parent_[rb] = ra;
      parity_[rb] = link;
    } else {
      parent_[ra] = rb;
      parity_[ra] = link;
    }
    return true;
  }

 private:
  std::vector<uint32_t> parent_;
  std::vector<uint8_t> parity_;
};

}  // namespace

std::vector<Patch> build_patches(std::vector<ArrangementFace>& faces, const EdgeFans& fans, bool open) {
  const uint32_t n = uint32_t(faces.size());
  OrientedSets sets(n);
  for (const EdgeFan& fan : fans.fans) {
    if (fan.end - fan.begin != 2) continue;
    const FanEntry &x = fans.entries[fan.begin], &y = fans.entries[fan.begin + 1];
    // Surfaces ending in the edge (culled ones) leave two faces that are not one surface.
    if (open && !faces[x.face].jump.cancels(faces[y.face].jump, x.forward == y.forward)) continue;
    // Consistent orientation runs the shared edge in opposite directions.
    if (!sets.join(x.face, y.face, x.forward == y.forward ? 1 : 0)) throw ArrangementError("non-orientable patch");
  }
  // Patches numbered by their smallest face, which keeps its orientation (as a flood fill
  // from it would); faces listed in index order.
  constexpr uint32_t kUnset = ~0u;
  std::vector<uint32_t> patch_of_root(n, kUnset), count;
  for (uint32_t f = 0; f < n; ++f) {
    uint8_t parity;
    uint32_t root = sets.find(f, parity);
    if (patch_of_root[root] == kUnset) {
      patch_of_root[root] = uint32_t(count.size());
      count.push_back(0);
    }
    faces[f].patch = patch_of_root[root];
    faces[f].flipped = parity != 0;
    ++count[faces[f].patch];
  }
  std::vector<Patch> patches(count.size());
  for (size_t p = 0; p < patches.size(); ++p) patches[p].faces.reserve(count[p]);
  for (uint32_t f = 0; f < n; ++f) {
    Patch& patch = patches[faces[f].patch];
    if (patch.faces.empty()) patch.jump = faces[f].jump;  // the root: not flipped
    patch.faces.push_back(f);
    // The jump, negated when flipped, equals the patch's.
    if (!faces[f].jump.cancels(patch.jump, faces[f].flipped)) throw ArrangementError("winding jump varies within a patch");
  }
  return patches;
}

}  // namespace csgeval::arrangement
