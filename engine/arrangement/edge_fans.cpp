#include "engine/arrangement/edge_fans.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <set>
#include <string>

#include "engine/mesh/fresh_pages.hpp"
#include "engine/mesh/vertex_bucket_sort.hpp"

namespace csgeval::arrangement {

EdgeFans build_edge_fans(const std::vector<ArrangementFace>& faces, uint32_t vertex_count) {
  // Half-edges bucketed by their smaller vertex; the record holds the larger one and the
  // face's edge slot 3 f + k, whose top bit says the face runs from smaller to larger.
  struct HalfEdge {
    uint32_t b, slot_forward;
  };
  constexpr uint32_t kForward = 1u << 31;
  if (faces.size() >= kForward / 3) throw ArrangementError("too many faces");
  auto produce = [&](size_t first, size_t last, auto emit) {
    for (uint32_t f = uint32_t(first); f < last; ++f)
      for (uint32_t k = 0; k < 3; ++k) {
        uint32_t u = faces[f].v[k], v = faces[f].v[(k + 1) % 3];
        emit(std::min(u, v), HalfEdge{std::max(u, v), (3 * f + k) | (u < v ? kForward : 0)});
      }
  };
  // Within a bucket by the other vertex, then by slot (that is, by face).
  auto less = [](const HalfEdge& x, const HalfEdge& y) {
    return x.b != y.b ? x.b < y.b : (x.slot_forward & ~kForward) < (y.slot_forward & ~kForward);
  };
  VertexBuckets<HalfEdge> buckets = bucket_by_vertex_parallel<HalfEdge>(vertex_count, faces.size(), produce, less);
  const std::vector<HalfEdge>& half = buckets.items;
  // Blocks of vertices side by side: their fans counted, then placed where one pass in vertex
  // order puts them (entries follow the half-edges' order, so a block's start is known).
  constexpr uint32_t kBlock = 1u << 14;
  const uint32_t blocks = (vertex_count + kBlock - 1) / kBlock;
  std::vector<uint32_t> fan_start(blocks + 1, 0);
  tbb::parallel_for(uint32_t(0), blocks, [&](uint32_t block) {
    uint32_t n = 0;
    for (uint32_t a = block * kBlock, last = std::min(vertex_count, (block + 1) * kBlock); a < last; ++a)
      for (uint32_t i = buckets.start[a]; i < buckets.start[a + 1]; ++i) n += i == buckets.start[a] || half[i].b != half[i - 1].b;
    fan_start[block + 1] = n;
  });
  for (uint32_t b = 0; b < blocks; ++b) fan_start[b + 1] += fan_start[b];
  EdgeFans out;
  resize_with_fresh_pages(out.entries, half.size());
  resize_with_fresh_pages(out.fans, fan_start[blocks]);
  resize_with_fresh_pages(out.face_fans, half.size());
  tbb::parallel_for(uint32_t(0), blocks, [&](uint32_t block) {
    uint32_t fan = fan_start[block];
    for (uint32_t a = block * kBlock, last = std::min(vertex_count, (block + 1) * kBlock); a < last; ++a)
      for (uint32_t i = buckets.start[a], end = buckets.start[a + 1]; i < end;) {
        uint32_t j = i;
        for (; j < end && half[j].b == half[i].b; ++j) {
          const uint32_t slot = half[j].slot_forward & ~kForward;
          out.entries[j] = {slot / 3, (half[j].slot_forward & kForward) != 0};
          out.face_fans[slot] = fan;
        }
        out.fans[fan++] = EdgeFan{a, half[i].b, i, j};
        i = j;
      }
  });
  return out;
}

void check_closed(const EdgeFans& fans, const std::vector<ArrangementFace>& faces) {
  std::set<uint32_t> open;
  for (const EdgeFan& fan : fans.fans) {
    if (fan.end - fan.begin == 2) {  // most edges: two faces, closed when their jumps cancel
      const FanEntry &x = fans.entries[fan.begin], &y = fans.entries[fan.begin + 1];
      if (faces[x.face].jump.cancels(faces[y.face].jump, x.forward == y.forward)) continue;
    }
    WindingVector sum;
    for (uint32_t i = fan.begin; i < fan.end; ++i) {
      const FanEntry& e = fans.entries[i];
      sum.add(faces[e.face].jump, e.forward ? 1 : -1);
    }
    for (const auto& [operand, value] : sum.entries()) open.insert(operand);
  }
  if (open.empty()) return;
  std::string list;
  for (uint32_t o : open) list += (list.empty() ? "" : ", ") + std::to_string(o);
  throw NotClosedError(std::vector<uint32_t>(open.begin(), open.end()),
                       "operands not closed (no well-defined inside): " + list);
}

}  // namespace csgeval::arrangement
