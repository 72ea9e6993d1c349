// Open edges (RemeshInput::open_edges): in a group of overlapping coplanar triangles, an edge
// two triangles of one operand share and nothing else uses is no constraint of the group's
// triangulation, and a partner meeting the group along a group edge makes no point where that
// edge crosses an open one. Every case against CGAL's Nef polyhedra (the exact volume) and as a
// valid solid: stacks of boxes whose tops' diagonals cross, a wedge through a top across its
// diagonal, a corner on a diagonal, an edge along part of one, and random stacks.
#include <gtest/gtest.h>

#include <random>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/corefine.hpp"
#include "engine/arrangement/corefine_parts.hpp"
#include "engine/arrangement/soup.hpp"
#include "engine/extract/boolean_functions.hpp"
#include "exact_result.hpp"
#include "nef_oracle.hpp"
#include "test_meshes.hpp"

namespace csgeval::testing {
namespace {

// The number of open edges of the full co-refinement's groups (the tests below must have some).
size_t open_edges_of(const std::vector<TriangleMesh>& solids) {
  const arrangement::Soup soup = arrangement::make_soup(solids);
  const arrangement::PairList pairs = arrangement::candidate_pairs(soup, {});
  const auto hits = arrangement::detail::intersect_pairs(soup, pairs);
  const arrangement::detail::RemeshPlan plan(soup, uint32_t(soup.triangles.size()), pairs, hits);
  size_t n = 0;
  for (const arrangement::RemeshInput& in : plan.inputs()) n += in.open_edges.size();
  return n;
}

void expect_nef(const std::vector<TriangleMesh>& solids, const std::string& what) {
  const std::pair<extract::InsideFunction, NefOperation> cases[] = {
      {extract::union_of(), NefOperation::Union},
      {extract::intersection_of(uint32_t(solids.size())), NefOperation::Intersection},
      {extract::difference_of(), NefOperation::Difference}};
  const char* names[] = {"union", "intersection", "difference"};
  const arrangement::Arrangement arr = arrangement::build_arrangement(solids);
  for (int k = 0; k < 3; ++k) {
    const ExactResult r = evaluate_exact(arr, cases[k].first);
    EXPECT_EQ(r.volume, nef_volume(solids, cases[k].second)) << what << " " << names[k] << ": " << r.describe();
    EXPECT_TRUE(r.valid()) << what << " " << names[k] << ": " << r.describe();
  }
}

// Boxes of one height turned about z: their tops (and bottoms) overlap in one plane, each split
// by a diagonal that crosses the others' edges.
std::vector<TriangleMesh> stack(int n, double step_degrees) {
  std::vector<TriangleMesh> s;
  for (int i = 0; i < n; ++i) s.push_back(rotated_z(box({-1, -0.5, 0}, {1, 0.5, 1}), i * step_degrees));
  return s;
}

TEST(OpenEdges, StackedTopsWhoseDiagonalsCross) {
  for (int n : {2, 3, 7}) {
    const std::vector<TriangleMesh> s = stack(n, 180.0 / n + 1);
    EXPECT_GT(open_edges_of(s), 0u) << n;
    expect_nef(s, std::to_string(n) + " boxes");
  }
  // Shifted, not turned: the partners' side faces meet the tops along group edges that cross
  // the open diagonals.
  expect_nef({box({0, 0, 0}, {2, 2, 2}), box({1, 0.5, 0}, {3, 2.5, 2}), box({0.25, -1, 0}, {1.75, 3, 2})}, "shifted");
}

TEST(OpenEdges, AWedgeThroughATopAcrossItsDiagonal) {
  std::vector<TriangleMesh> s = stack(3, 37);
  // A tetrahedron through the tops: its faces cross them, and the diagonals, inside.
  s.push_back(tetrahedron({-0.6, -0.3, 0.6}, {0.7, -0.2, 0.7}, {0.1, 0.6, 0.65}, {0.05, 0.02, 1.6}));
  EXPECT_GT(open_edges_of(s), 0u);
  expect_nef(s, "wedge");
}

TEST(OpenEdges, ACornerOnADiagonalAndAnEdgeAlongPartOfOne) {
  // The top of box({0, 0, 0}, {2, 2, 1}) is split along (2, 0, 1) - (0, 2, 1); a second box
  // makes the top a group.
  const TriangleMesh base = box({0, 0, 0}, {2, 2, 1}), other = box({1, -1, 0}, {3, 1, 1});
  // An octahedron standing on the diagonal's midpoint (1, 1, 1).
  expect_nef({base, other, octahedron({1, 1, 1.25}, 0.25)}, "corner on the diagonal");
  // A tetrahedron lying on the top with an edge along the middle half of the diagonal.
  expect_nef({base, other, tetrahedron({1.5, 0.5, 1}, {0.5, 1.5, 1}, {1.5, 1.5, 1}, {1.2, 1.2, 1.5})},
             "edge along the diagonal");
  // The same edge below the top, inside the box: the tetrahedron's face in the top's plane.
  expect_nef({base, other, tetrahedron({1.5, 0.5, 1}, {0.5, 1.5, 1}, {1.5, 1.5, 1}, {1.2, 1.2, 0.5})},
             "edge along the diagonal, below");
  // A tetrahedron whose edge is the whole diagonal: the edge is then not open.
  expect_nef({base, other, tetrahedron({2, 0, 1}, {0, 2, 1}, {2, 2, 1}, {1.5, 1.5, 2})}, "edge on the diagonal");
}

TEST(OpenEdges, RandomStacksMatchNef) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> angle(0, 180), shift(-0.5, 0.5);
  for (int round = 0; round < 40; ++round) {
    std::vector<TriangleMesh> s;
    const int n = 2 + int(rng() % 4);
    for (int i = 0; i < n; ++i)
      s.push_back(rotated_z(box({-1, -0.5, 0}, {1, 0.5, 1}), angle(rng), {shift(rng), shift(rng), 0}));
    if (rng() % 2) s.push_back(rotated_z(box({-0.3, -0.3, -0.5}, {0.3, 0.3, 0.5}), angle(rng), {shift(rng), shift(rng), 1}));
    expect_nef(s, "round " + std::to_string(round));
    if (HasFailure()) return;
  }
}

}  // namespace
}  // namespace csgeval::testing
