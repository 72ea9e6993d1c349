#include "engine/round/self_intersections.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/soup.hpp"
#include "engine/arrangement/triangle_intersection.hpp"

namespace csgeval::round {

using namespace arrangement;

std::vector<std::pair<uint32_t, uint32_t>> find_self_intersections(const TriangleMesh& mesh,
                                                                   const std::vector<char>* moved) {
  Soup soup = make_soup(std::span<const TriangleMesh>(&mesh, 1));
  std::vector<Box3> boxes(soup.triangles.size());
  for (uint32_t t = 0; t < boxes.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      double a = soup.corner(t, 0)[k], b = soup.corner(t, 1)[k], c = soup.corner(t, 2)[k];
      boxes[t].lo[k] = std::min({a, b, c});
      boxes[t].hi[k] = std::max({a, b, c});
    }
  PairList pairs;
  if (!moved) {
    pairs = intersecting_pairs(boxes);
  } else {
    // The triangles with a moved vertex against all.
    std::vector<uint32_t> all(boxes.size()), touched;
    std::vector<Box3> touched_boxes;
    for (uint32_t t = 0; t < boxes.size(); ++t) {
      all[t] = t;
      const Triangle& tri = mesh.triangles[soup.triangles[t].source];
      if ((*moved)[tri[0]] || (*moved)[tri[1]] || (*moved)[tri[2]]) {
        touched.push_back(t);
        touched_boxes.push_back(boxes[t]);
      }
    }
    BoxTree(touched_boxes, touched).pairs_with(BoxTree(boxes, all), pairs);
    pairs.erase(std::remove_if(pairs.begin(), pairs.end(), [](const auto& p) { return p.first == p.second; }),
                pairs.end());
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  }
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
