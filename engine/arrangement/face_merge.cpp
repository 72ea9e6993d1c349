#include "engine/arrangement/face_merge.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <iterator>

#include "engine/mesh/fresh_pages.hpp"
#include "engine/mesh/vertex_bucket_sort.hpp"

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

std::vector<ArrangementFace> merge_faces(const std::vector<CorefinedFace>& faces, uint32_t vertex_count) {
  // Bucketed by the smallest vertex; the record holds the other two and the face, whose top
  // bit says whether the face's order is an even permutation of its sorted triple.
  struct Item {
    uint32_t v1, v2, face_even;
  };
  constexpr uint32_t kEven = 1u << 31;
  if (faces.size() >= kEven) throw ArrangementError("too many faces");
  auto produce = [&](size_t first, size_t last, auto emit) {
    for (uint32_t i = uint32_t(first); i < last; ++i) {
      bool even;
      std::array<uint32_t, 3> key = sorted_key(faces[i].v, even);
      emit(key[0], Item{key[1], key[2], i | (even ? kEven : 0)});
    }
  };
  auto less = [](const Item& a, const Item& b) {
    return a.v1 != b.v1 ? a.v1 < b.v1 : a.v2 != b.v2 ? a.v2 < b.v2 : (a.face_even & ~kEven) < (b.face_even & ~kEven);
  };
  VertexBuckets<Item> buckets = bucket_by_vertex_parallel<Item>(vertex_count, faces.size(), produce, less);
  const std::vector<Item>& items = buckets.items;
  // Blocks of vertices side by side: each counts its merged faces, then writes them where one
  // pass in vertex order puts them (each block's faces in a list of its own, moved together
  // afterwards, had cost a copy of every face and the fresh pages of both).
  constexpr uint32_t kBlock = 1u << 14;
  const uint32_t blocks = (vertex_count + kBlock - 1) / kBlock;
  // Calls f(merged face) for each group of equal faces in the block whose jumps do not cancel.
  const auto merge_block = [&](uint32_t block, auto f) {
    const uint32_t last = std::min(vertex_count, (block + 1) * kBlock);
    for (uint32_t v = block * kBlock; v < last; ++v)
      for (uint32_t i = buckets.start[v], end = buckets.start[v + 1]; i < end;) {
        uint32_t j = i;
        const CorefinedFace& first = faces[items[i].face_even & ~kEven];
        ArrangementFace merged{first.v, first.parent, {}, 0, false};
        for (; j < end && items[j].v1 == items[i].v1 && items[j].v2 == items[i].v2; ++j) {
          const CorefinedFace& g = faces[items[j].face_even & ~kEven];
          int sign = (items[j].face_even & kEven) == (items[i].face_even & kEven) ? 1 : -1;
          merged.jump.add(g.jump, sign);
        }
        if (!merged.jump.is_zero()) f(std::move(merged));
        i = j;
      }
  };
  std::vector<size_t> offset(blocks + 1, 0);
  tbb::parallel_for(uint32_t(0), blocks, [&](uint32_t block) {
    size_t n = 0;
    merge_block(block, [&](ArrangementFace&&) { ++n; });
    offset[block + 1] = n;
  });
  for (uint32_t b = 0; b < blocks; ++b) offset[b + 1] += offset[b];
  std::vector<ArrangementFace> out;
  resize_with_fresh_pages(out, offset[blocks]);
  tbb::parallel_for(uint32_t(0), blocks, [&](uint32_t block) {
    size_t at = offset[block];
    merge_block(block, [&](ArrangementFace&& merged) { out[at++] = std::move(merged); });
  });
  return out;
}

}  // namespace csgeval::arrangement
