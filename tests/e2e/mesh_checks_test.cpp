// The mesh stage's edge checks against a plain std::map over every edge: whether edges cancel
// (the bucketed path for dense indices and the sorting path for sparse ones) and which shells
// triangles belong to, on random closed and open meshes (cubes sharing faces, edges and corners
// by index, pieces left out, faces flipped, edges used by four triangles).
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "engine/mesh/mesh_checks.hpp"
#include "engine/mesh/shell_orientation.hpp"

namespace csgeval {
namespace {

// Cubes on a 4 x 4 x 4 grid of unit cells, their corners the grid's points (shared by index).
TriangleMesh grid_cubes(std::mt19937& rng, int cubes) {
  TriangleMesh m;
  for (int x = 0; x <= 4; ++x)
    for (int y = 0; y <= 4; ++y)
      for (int z = 0; z <= 4; ++z) m.vertices.push_back({double(x), double(y), double(z)});
  auto id = [](int x, int y, int z) { return uint32_t((x * 5 + y) * 5 + z); };
  std::uniform_int_distribution<int> cell(0, 3);
  for (int c = 0; c < cubes; ++c) {
    const int x = cell(rng), y = cell(rng), z = cell(rng);
    uint32_t v[8];
    for (int i = 0; i < 8; ++i) v[i] = id(x + (i & 1), y + (i >> 1 & 1), z + (i >> 2 & 1));
    const Triangle faces[12] = {{v[0], v[2], v[1]}, {v[1], v[2], v[3]}, {v[4], v[5], v[6]}, {v[5], v[7], v[6]},
                                {v[0], v[1], v[4]}, {v[1], v[5], v[4]}, {v[2], v[6], v[3]}, {v[3], v[6], v[7]},
                                {v[0], v[4], v[2]}, {v[2], v[4], v[6]}, {v[1], v[3], v[5]}, {v[3], v[7], v[5]}};
    for (const Triangle& f : faces) m.triangles.push_back(f);
  }
  return m;
}

bool map_edges_cancel(const std::vector<Triangle>& triangles) {
  std::map<std::pair<uint32_t, uint32_t>, long> sum;
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      sum[{std::min(a, b), std::max(a, b)}] += a < b ? 1 : -1;
    }
  for (const auto& [edge, s] : sum)
    if (s != 0) return false;
  return true;
}

// Shells as sets: triangle -> the smallest triangle it is edge-connected to.
std::vector<size_t> map_shells(const TriangleMesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, std::vector<size_t>> by_edge;
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  std::vector<size_t> shell(m.triangles.size());
  for (size_t t = 0; t < shell.size(); ++t) shell[t] = t;
  for (bool changed = true; changed;) {  // relax to the smallest reachable index
    changed = false;
    for (const auto& [edge, ts] : by_edge) {
      size_t low = shell[ts[0]];
      for (size_t t : ts) low = std::min(low, shell[t]);
      for (size_t t : ts)
        if (shell[t] != low) shell[t] = low, changed = true;
    }
  }
  return shell;
}

TEST(MeshChecks, EdgeChecksMatchAMapOfEveryEdge) {
  std::mt19937 rng(7);
  size_t closed = 0, open = 0, several_shells = 0;
  for (int i = 0; i < 400; ++i) {
    TriangleMesh m = grid_cubes(rng, 1 + i % 6);
    if (i % 3 == 1) m.triangles.erase(m.triangles.begin() + long(rng() % m.triangles.size()));  // a hole
    if (i % 5 == 2) std::swap(m.triangles[0][0], m.triangles[0][1]);                            // a flipped face
    const bool expected = map_edges_cancel(m.triangles);
    closed += expected;
    open += !expected;
    ASSERT_EQ(edges_cancel(m.triangles), expected) << "case " << i;
    // The same triangles with sparse indices (far apart): the sorting path.
    std::vector<Triangle> sparse = m.triangles;
    for (Triangle& t : sparse)
      for (uint32_t& v : t) v = v * 100003u + 7u;
    ASSERT_EQ(edges_cancel(sparse), expected) << "case " << i;
    const std::vector<size_t> shells = map_shells(m);
    ASSERT_EQ(triangle_shells(m), shells) << "case " << i;
    size_t roots = 0;
    for (size_t t = 0; t < shells.size(); ++t) roots += shells[t] == t;
    several_shells += roots > 1;
  }
  EXPECT_GT(closed, 100u);  // both outcomes are exercised
  EXPECT_GT(open, 100u);
  EXPECT_GT(several_shells, 50u);
}

}  // namespace
}  // namespace csgeval
