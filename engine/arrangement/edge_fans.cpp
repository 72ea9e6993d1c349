#include "engine/arrangement/edge_fans.hpp"

#include <algorithm>
#include <set>
#include <string>

#include "engine/arrangement/vertex_bucket_sort.hpp"

namespace csgeval::arrangement {

EdgeFans build_edge_fans(const std::vector<ArrangementFace>& faces, uint32_t vertex_count) {
  // Half-edges bucketed by their smaller vertex; the record holds the larger one and the
  // face's edge slot 3 f + k, whose top bit says the face runs from smaller to larger.
  struct HalfEdge {
    uint32_t b, slot_forward;
  };
  constexpr uint32_t kForward = 1u << 31;
  if (faces.size() >= kForward / 3) throw ArrangementError("too many faces");
  auto produce = [&](auto emit) {
    for (uint32_t f = 0; f < faces.size(); ++f)
      for (uint32_t k = 0; k < 3; ++k) {
        uint32_t u = faces[f].v[k], v = faces[f].v[(k + 1) % 3];
        emit(std::min(u, v), HalfEdge{std::max(u, v), (3 * f + k) | (u < v ? kForward : 0)});
      }
  };
  // Within a bucket by the other vertex, then by slot (that is, by face).
  auto less = [](const HalfEdge& x, const HalfEdge& y) {
    return x.b != y.b ? x.b < y.b : (x.slot_forward & ~kForward) < (y.slot_forward & ~kForward);
  };
  VertexBuckets<HalfEdge> buckets = bucket_by_vertex<HalfEdge>(vertex_count, produce, less);
  const std::vector<HalfEdge>& half = buckets.items;
  EdgeFans out;
  out.entries.reserve(half.size());
  out.fans.reserve(half.size() / 2 + 1);
  out.face_fans.resize(half.size());
  for (uint32_t a = 0; a < vertex_count; ++a)
    for (uint32_t i = buckets.start[a], end = buckets.start[a + 1]; i < end;) {
      uint32_t j = i;
      EdgeFan fan{a, half[i].b, uint32_t(out.entries.size()), 0};
      for (; j < end && half[j].b == half[i].b; ++j) {
        uint32_t slot = half[j].slot_forward & ~kForward;
        out.entries.push_back({slot / 3, (half[j].slot_forward & kForward) != 0});
        out.face_fans[slot] = uint32_t(out.fans.size());
      }
      fan.end = uint32_t(out.entries.size());
      out.fans.push_back(fan);
      i = j;
    }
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
