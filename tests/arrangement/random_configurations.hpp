// Random small configurations of 2-6 solids for the exact oracle: cubes, tetrahedra, octahedra
// and low-resolution spheres, randomly placed, or built to be degenerate (coplanar faces,
// shared edges and vertices, identical copies, nested shells). Deterministic in the seed.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "engine/arrangement/boolean_formula.hpp"
#include "engine/mesh/triangle_mesh.hpp"
#include "test_meshes.hpp"

namespace csgeval::testing {

inline TriangleMesh random_solid(std::mt19937_64& rng, bool lattice) {
  std::uniform_int_distribution<int> kind(0, 3), step(-4, 4);
  auto lattice_point = [&] { return Vec3{step(rng) * 0.25, step(rng) * 0.25, step(rng) * 0.25}; };
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto random_point = [&] { return Vec3{unit(rng), unit(rng), unit(rng)}; };
  Vec3 at = lattice ? lattice_point() : random_point();
  double size = lattice ? 0.25 * std::uniform_int_distribution<int>(2, 6)(rng) : 0.5 + 0.5 * (unit(rng) + 1);
  TriangleMesh m;
  switch (kind(rng)) {
    case 0:
      m = cube(size, at);
      break;
    case 1: {
      Vec3 b = at + Vec3{size, 0, 0}, c = at + Vec3{0, size, 0}, d = at + Vec3{0, 0, size};
      m = tetrahedron(at, b, c, d);
      break;
    }
    case 2:
      m = octahedron(at, size);
      break;
    default:
      m = sphere(at, size, 6, 4);
  }
  if (!lattice) {
    // A random rotation (about a random axis) and no further care: generic position.
    double R[9];
    Vec3 axis = random_point();
    double len = norm(axis);
    if (len < 1e-3) axis = {0, 0, 1}, len = 1;
    axis = (1 / len) * axis;
    double a = unit(rng) * M_PI, c = std::cos(a), s = std::sin(a), t = 1 - c;
    double x = axis.x, y = axis.y, z = axis.z;
    double r[9] = {t * x * x + c,     t * x * y - s * z, t * x * z + s * y, t * x * y + s * z, t * y * y + c,
                   t * y * z - s * x, t * x * z - s * y, t * y * z + s * x, t * z * z + c};
    for (int i = 0; i < 9; ++i) R[i] = r[i];
    m = transformed(m, R, {});
  }
  return m;
}

// Configuration `seed`: mostly lattice-degenerate, a quarter in generic position; some
// solids are exact copies or nested copies of an earlier one.
inline std::vector<TriangleMesh> random_configuration(uint64_t seed) {
  std::mt19937_64 rng(seed);
  int n = std::uniform_int_distribution<int>(2, 6)(rng);
  bool lattice = seed % 4 != 0;
  std::vector<TriangleMesh> solids;
  for (int i = 0; i < n; ++i) {
    int trick = std::uniform_int_distribution<int>(0, 5)(rng);
    if (i > 0 && trick == 0) {
      solids.push_back(solids[rng() % solids.size()]);  // identical copy
    } else if (i > 0 && trick == 1 && lattice) {
      // A copy shrunk about its first vertex by 1/2: nested, sharing that corner's planes.
      TriangleMesh m = solids[rng() % solids.size()];
      Vec3 o = m.vertices[0];
      for (Vec3& p : m.vertices) p = o + 0.5 * (p - o);
      solids.push_back(m);
    } else {
      solids.push_back(random_solid(rng, lattice));
    }
  }
  return solids;
}

using Formula = arrangement::BooleanFormula;

// A random read-once formula over operands 0..n-1 (each once), in postfix; with `complements`,
// a quarter of its operations are complemented.
inline void random_formula(std::mt19937_64& rng, std::vector<uint32_t> ops, std::vector<Formula::Node>& out,
                           bool complements = false) {
  if (ops.size() == 1) {
    out.push_back({Formula::Op::kLeaf, 0, ops[0]});
    return;
  }
  const size_t parts = std::min<size_t>(ops.size(), 2 + rng() % 2);
  std::vector<std::vector<uint32_t>> groups(parts);
  for (size_t i = 0; i < ops.size(); ++i) groups[i < parts ? i : rng() % parts].push_back(ops[i]);
  for (auto& g : groups) random_formula(rng, g, out, complements);
  const Formula::Op kinds[3] = {Formula::Op::kUnion, Formula::Op::kIntersection, Formula::Op::kDifference};
  const uint64_t k = rng() % (complements ? 4 : 3);
  out.push_back({kinds[k % 3], uint32_t(parts), 0});
  if (k == 3) out.push_back({Formula::Op::kComplement, 1, 0});
}

inline Formula random_formula(std::mt19937_64& rng, uint32_t n, bool complements = false) {
  std::vector<uint32_t> ops(n);
  for (uint32_t i = 0; i < n; ++i) ops[i] = i;
  std::shuffle(ops.begin(), ops.end(), rng);
  std::vector<Formula::Node> nodes;
  random_formula(rng, ops, nodes, complements);
  return Formula(std::move(nodes));
}

// (A - (B - (C - D))) over operands 0..3.
inline Formula nested_differences_formula() {
  using Op = Formula::Op;
  return Formula(std::vector<Formula::Node>{{Op::kLeaf, 0, 0},
                                            {Op::kLeaf, 0, 1},
                                            {Op::kLeaf, 0, 2},
                                            {Op::kLeaf, 0, 3},
                                            {Op::kDifference, 2, 0},
                                            {Op::kDifference, 2, 0},
                                            {Op::kDifference, 2, 0}});
}

}  // namespace csgeval::testing
