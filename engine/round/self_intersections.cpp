#include "engine/round/self_intersections.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/soup.hpp"
#include "engine/arrangement/triangle_intersection.hpp"

namespace csgeval::round {

using namespace arrangement;

std::vector<std::pair<uint32_t, uint32_t>> find_self_intersections(const TriangleMesh& mesh) {
  Soup soup = make_soup(std::span<const TriangleMesh>(&mesh, 1));
  std::vector<Box3> boxes(soup.triangles.size());
  for (uint32_t t = 0; t < boxes.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      double a = soup.corner(t, 0)[k], b = soup.corner(t, 1)[k], c = soup.corner(t, 2)[k];
      boxes[t].lo[k] = std::min({a, b, c});
      boxes[t].hi[k] = std::max({a, b, c});
    }
  auto pairs = intersecting_pairs(boxes);
  std::vector<char> bad(pairs.size(), 0);
  tbb::parallel_for(size_t(0), pairs.size(), [&](size_t i) {
    auto [t, u] = pairs[i];
    TriangleIntersection r = intersect_triangles(soup, t, u);
    for (const IntersectionPoint& p : r.points) {
      bool shared = is_vertex(p.in_first) && is_vertex(p.in_second) &&
                    soup.triangles[t].v[p.in_first] == soup.triangles[u].v[p.in_second];
      if (!shared) {
        bad[i] = 1;
        break;
      }
    }
  });
  std::vector<std::pair<uint32_t, uint32_t>> out;
  for (size_t i = 0; i < pairs.size(); ++i)
    if (bad[i]) {
      uint32_t a = soup.triangles[pairs[i].first].source, b = soup.triangles[pairs[i].second].source;
      out.push_back({std::min(a, b), std::max(a, b)});
    }
  return out;
}

}  // namespace csgeval::round
