// ArrangementOptions::only_pairs (rounding's repair): a self-intersecting mesh arranged with only
// the pairs find_self_intersections reports gives the same arrangement's boundary as intersecting
// every pair. The meshes are unions written as one operand: solids that cross, touch in a face,
// share an edge, and are rotated so that their crossings are constructed points.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/arrangement/arrangement.hpp"
#include "engine/extract/extract.hpp"
#include "engine/round/round.hpp"
#include "engine/round/self_intersections.hpp"
#include "tests/arrangement/test_meshes.hpp"

namespace csgeval::arrangement {
namespace {

using testing::cube;
using testing::rotated_z;
using testing::sphere;

// The meshes as one operand (their vertices not merged: equal coordinates are one soup vertex).
TriangleMesh one_mesh(const std::vector<TriangleMesh>& parts) {
  TriangleMesh m;
  for (const TriangleMesh& p : parts) {
    const uint32_t base = uint32_t(m.vertices.size());
    m.vertices.insert(m.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (Triangle t : p.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return m;
}

// The boundary of where the winding number is positive, rounded, triangles sorted by their
// corners' coordinates (the same surface, whatever the order faces were made in).
std::vector<std::array<Vec3, 3>> positive_boundary(const TriangleMesh& m, const ArrangementOptions& options) {
  const Arrangement arr = build_arrangement(std::span<const TriangleMesh>(&m, 1), options);
  const auto tris = extract::extract_boundary(arr, [](const WindingVector& w) { return w[0] > 0; });
  const TriangleMesh r = round::round_vertices(arr, tris);
  std::vector<std::array<Vec3, 3>> out;
  for (const Triangle& t : r.triangles) {
    std::array<Vec3, 3> c = {r.vertices[t[0]], r.vertices[t[1]], r.vertices[t[2]]};
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());  // (orientation kept)
    out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(OnlyPairs, TheCrossingPairsGiveTheFullArrangementsBoundary) {
  struct Case {
    std::vector<TriangleMesh> parts;
    bool cross;  // some pair meets beyond corners or an edge at equal coordinates
  };
  const std::vector<Case> cases = {
      {{cube(2), cube(2, {1, 1, 1})}, true},                      // crossing
      {{cube(1), cube(1, {1, 0, 0})}, true},                      // a shared face
      {{cube(1), cube(1, {1, 1, 0})}, false},                     // a shared edge: no pair to cut
      {{cube(2), rotated_z(cube(2), 30, {1, 0.5, 0.25})}, true},  // constructed crossings
      {{sphere({0, 0, 0}, 1, 12, 6), sphere({0.7, 0.3, 0.1}, 1, 10, 5), cube(1, {-0.5, -0.5, 0})}, true},
      {{cube(4), cube(1, {1, 1, 1})}, false},                     // one inside the other
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const TriangleMesh m = one_mesh(cases[i].parts);
    const std::vector<std::pair<uint32_t, uint32_t>> crossing = round::find_self_intersections(m);
    EXPECT_EQ(!crossing.empty(), cases[i].cross) << "case " << i;
    ArrangementOptions given;
    given.only_pairs = &crossing;
    const auto expected = positive_boundary(m, {});
    EXPECT_FALSE(expected.empty()) << "case " << i;
    EXPECT_EQ(positive_boundary(m, given), expected) << "case " << i;
  }
}

// With fewer pairs than cross, the claim is false and the boundary is not the union's (or the
// arrangement fails): the option is what the arrangement intersects, not a hint it checks.
TEST(OnlyPairs, TheOptionIsWhatIsIntersected) {
  const TriangleMesh m = one_mesh({cube(2), cube(2, {1, 1, 1})});
  const auto full = positive_boundary(m, {});
  const std::vector<std::pair<uint32_t, uint32_t>> none;
  ArrangementOptions given;
  given.only_pairs = &none;
  bool differs = true;
  try {
    differs = positive_boundary(m, given) != full;
  } catch (const std::exception&) {
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace csgeval::arrangement
