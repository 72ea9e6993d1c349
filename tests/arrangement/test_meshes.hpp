// Small closed meshes for arrangement tests, built from exact (dyadic) coordinates where a
// test needs exact degeneracies.
#pragma once

#include <cmath>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::testing {

inline TriangleMesh box(Vec3 lo, Vec3 hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  // Outward, counter-clockwise.
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

inline TriangleMesh cube(double size, Vec3 at = {}) { return box(at, {at.x + size, at.y + size, at.z + size}); }

// A box [0, 4]^3 whose top front edge has an input vertex at its middle, (2, 0, 4) (its faces
// there triangulated around it): a straight vertex that OpenSCAD's Nef result does not have.
inline TriangleMesh box_with_a_vertex_on_an_edge() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}, {0, 0, 4}, {4, 0, 4}, {4, 4, 4}, {0, 4, 4}, {2, 0, 4}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 8, 7}, {8, 6, 7}, {8, 5, 6}, {0, 1, 8}, {1, 5, 8},
                 {0, 8, 4}, {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  return m;
}

inline TriangleMesh tetrahedron(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  TriangleMesh m;
  m.vertices = {a, b, c, d};
  // Orient so that d is behind abc.
  Vec3 n = cross(b - a, c - a);
  if (dot(n, d - a) > 0)
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  else
    m.triangles = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
  return m;
}

inline TriangleMesh octahedron(Vec3 c, double r) {
  TriangleMesh m;
  m.vertices = {{c.x + r, c.y, c.z}, {c.x - r, c.y, c.z}, {c.x, c.y + r, c.z},
                {c.x, c.y - r, c.z}, {c.x, c.y, c.z + r}, {c.x, c.y, c.z - r}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

// A UV sphere with `slices` around and `stacks` from pole to pole.
inline TriangleMesh sphere(Vec3 c, double r, int slices, int stacks) {
  TriangleMesh m;
  m.vertices.push_back({c.x, c.y, c.z + r});
  for (int i = 1; i < stacks; ++i) {
    double phi = M_PI * i / stacks;
    for (int j = 0; j < slices; ++j) {
      double th = 2 * M_PI * j / slices;
      m.vertices.push_back({c.x + r * std::sin(phi) * std::cos(th), c.y + r * std::sin(phi) * std::sin(th), c.z + r * std::cos(phi)});
    }
  }
  m.vertices.push_back({c.x, c.y, c.z - r});
  auto ring = [&](int i, int j) { return uint32_t(1 + (i - 1) * slices + (j % slices)); };
  uint32_t bottom = uint32_t(m.vertices.size() - 1);
  for (int j = 0; j < slices; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < slices; ++j) m.triangles.push_back({bottom, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
  return m;
}

inline TriangleMesh reversed(TriangleMesh m) {
  for (Triangle& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

// Applies x -> R x + t for a 3x3 matrix R (row-major).
inline TriangleMesh transformed(TriangleMesh m, const double (&R)[9], Vec3 t) {
  for (Vec3& p : m.vertices)
    p = {R[0] * p.x + R[1] * p.y + R[2] * p.z + t.x, R[3] * p.x + R[4] * p.y + R[5] * p.z + t.y,
         R[6] * p.x + R[7] * p.y + R[8] * p.z + t.z};
  return m;
}

inline TriangleMesh rotated_z(TriangleMesh m, double degrees, Vec3 t = {}) {
  double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  double R[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  return transformed(std::move(m), R, t);
}

}  // namespace csgeval::testing
