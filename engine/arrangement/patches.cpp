#include "engine/arrangement/patches.hpp"

namespace csgeval::arrangement {

std::vector<Patch> build_patches(std::vector<ArrangementFace>& faces, const EdgeFans& fans) {
  constexpr uint32_t kUnset = ~0u;
  std::vector<Patch> patches;
  std::vector<uint32_t> patch_of(faces.size(), kUnset);
  std::vector<uint32_t> stack;
  for (uint32_t seed = 0; seed < faces.size(); ++seed) {
    if (patch_of[seed] != kUnset) continue;
    uint32_t p = uint32_t(patches.size());
    patches.push_back({});
    patches[p].jump = faces[seed].jump;
    patch_of[seed] = p;
    faces[seed].flipped = false;
    stack.push_back(seed);
    while (!stack.empty()) {
      uint32_t f = stack.back();
      stack.pop_back();
      patches[p].faces.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const EdgeFan& fan = fans.fans[fans.face_fans[3 * f + k]];
        if (fan.end - fan.begin != 2) continue;
        const FanEntry& x = fans.entries[fan.begin];
        const FanEntry& y = fans.entries[fan.begin + 1];
        const FanEntry& mine = x.face == f ? x : y;
        const FanEntry& other = x.face == f ? y : x;
        // Consistent orientation runs the shared edge in opposite directions.
        bool flip = faces[f].flipped ^ (mine.forward == other.forward);
        if (patch_of[other.face] == kUnset) {
          patch_of[other.face] = p;
          faces[other.face].flipped = flip;
          stack.push_back(other.face);
        } else if (faces[other.face].flipped != flip) {
          throw ArrangementError("non-orientable patch");
        }
      }
    }
  }
  for (uint32_t f = 0; f < faces.size(); ++f) {
    faces[f].patch = patch_of[f];
    // jump (negated when flipped) equals the patch's: jump - patch == 0, or jump + patch.
    if (!faces[f].jump.cancels(patches[patch_of[f]].jump, faces[f].flipped))
      throw ArrangementError("winding jump varies within a patch");
  }
  return patches;
}

}  // namespace csgeval::arrangement
