#include "engine/arrangement/face_merge.hpp"

#include <algorithm>
#include <numeric>

#include "engine/arrangement/vertex_bucket_sort.hpp"

namespace csgeval::arrangement {

namespace {

// The sorted vertex triple, and whether the face's order is an even permutation of it.
std::array<uint32_t, 3> sorted_key(const std::array<uint32_t, 3>& v, bool& even) {
  std::array<uint32_t, 3> s = v;
  int swaps = 0;
  if (s[0] > s[1]) std::swap(s[0], s[1]), ++swaps;
  if (s[1] > s[2]) std::swap(s[1], s[2]), ++swaps;
  if (s[0] > s[1]) std::swap(s[0], s[1]), ++swaps;
  even = swaps % 2 == 0;
  return s;
}

}  // namespace

std::vector<ArrangementFace> merge_faces(const std::vector<CorefinedFace>& faces) {
  struct Item {
    std::array<uint32_t, 3> key;
    bool even;
    uint32_t face;
  };
  std::vector<Item> items(faces.size());
  for (uint32_t i = 0; i < faces.size(); ++i) {
    bool even;
    items[i].key = sorted_key(faces[i].v, even);
    items[i].even = even;
    items[i].face = i;
  }
  sort_by_vertex(
      items, [](const Item& x) { return x.key[0]; },
      [](const Item& a, const Item& b) { return a.key < b.key || (a.key == b.key && a.face < b.face); });
  std::vector<ArrangementFace> out;
  out.reserve(items.size());  // growth would copy and touch fresh pages again
  for (size_t i = 0; i < items.size();) {
    size_t j = i;
    const CorefinedFace& first = faces[items[i].face];
    ArrangementFace merged{first.v, first.parent, {}, 0, false, false};
    for (; j < items.size() && items[j].key == items[i].key; ++j) {
      int sign = items[j].even == items[i].even ? 1 : -1;
      merged.jump.add(faces[items[j].face].jump, sign);
      merged.remeshed |= faces[items[j].face].remeshed;
    }
    if (!merged.jump.is_zero()) out.push_back(std::move(merged));
    i = j;
  }
  return out;
}

}  // namespace csgeval::arrangement
