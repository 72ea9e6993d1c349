#include "engine/arrangement/edge_fans.hpp"

#include <algorithm>
#include <set>
#include <string>

#include "engine/arrangement/vertex_bucket_sort.hpp"

namespace csgeval::arrangement {

EdgeFans build_edge_fans(const std::vector<ArrangementFace>& faces) {
  struct HalfEdge {
    uint32_t a, b, face, slot;
    bool forward;
  };
  std::vector<HalfEdge> half(faces.size() * 3);
  for (uint32_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      uint32_t u = faces[f].v[k], v = faces[f].v[(k + 1) % 3];
      half[3 * f + k] = {std::min(u, v), std::max(u, v), f, 3 * f + k, u < v};
    }
  sort_by_vertex(
      half, [](const HalfEdge& x) { return x.a; },
      [](const HalfEdge& x, const HalfEdge& y) {
        return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.face < y.face;
      });
  EdgeFans out;
  out.entries.reserve(half.size());
  out.fans.reserve(half.size() / 2 + 1);
  out.face_fans.resize(half.size());
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    EdgeFan fan{half[i].a, half[i].b, uint32_t(out.entries.size()), 0};
    for (; j < half.size() && half[j].a == half[i].a && half[j].b == half[i].b; ++j) {
      out.entries.push_back({half[j].face, half[j].forward});
      out.face_fans[half[j].slot] = uint32_t(out.fans.size());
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
