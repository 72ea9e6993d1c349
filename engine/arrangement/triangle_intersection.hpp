// The exact, combinatorial intersection of two input triangles (Lévy 2.1.2). Each triangle is
// a simplicial set of 7 open simplices; every intersection point is named by the unique pair
// of simplices (one of each triangle) that contain it, which also says how to construct it.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/arrangement/soup.hpp"
#include "kernel/sign.hpp"

namespace csgeval::arrangement {

// V_k: vertex k; E_k: the open edge opposite vertex k, (V_{k+1}, V_{k+2}); T: the open face.
enum Simplex : uint8_t { kV0, kV1, kV2, kE0, kE1, kE2, kT };

inline bool is_vertex(uint8_t s) { return s <= kV2; }
inline bool is_edge(uint8_t s) { return s >= kE0 && s <= kE2; }
// The vertices of edge simplex E_k.
inline uint8_t edge_start(uint8_t e) { return uint8_t((e - kE0 + 1) % 3); }
inline uint8_t edge_end(uint8_t e) { return uint8_t((e - kE0 + 2) % 3); }
// Both simplices lie on one closed edge of their triangle (Lévy's polygon-edge test).
bool on_same_edge(uint8_t s1, uint8_t s2);

struct IntersectionPoint {
  uint8_t in_first;   // simplex of the first triangle
  uint8_t in_second;  // simplex of the second triangle
  friend bool operator==(const IntersectionPoint&, const IntersectionPoint&) = default;
};

struct TriangleIntersection {
  bool coplanar = false;
  std::vector<IntersectionPoint> points;        // distinct
  std::vector<std::pair<int, int>> segments;    // indices into points: the intersection's edges
};

// Triangles a and b, each crossing the other's plane with no corner on it (sa: the signs of a's
// corners against b's plane, orient3d(b0, b1, b2, a_k); sb: of b's against a's), meet nowhere:
// the segments they cut from the planes' common line do not overlap (Guigue and Devillers' test,
// two orient3d signs, exact).
bool apart_along_plane_line(const Vec3 (&a)[3], const kernel::Sign (&sa)[3], const Vec3 (&b)[3],
                            const kernel::Sign (&sb)[3]);

// The intersection of soup triangles t and u (t != u).
TriangleIntersection intersect_triangles(const Soup& soup, uint32_t t, uint32_t u);

// The projection axis of a triangle: the largest component of its normal (exact; ties go to
// the lowest axis), so that coplanar triangles always project alike.
int dominant_axis(Vec3 a, Vec3 b, Vec3 c);
// +1 when the triangle is counter-clockwise in its dominant projection, -1 otherwise.
int projected_orientation(Vec3 a, Vec3 b, Vec3 c, int axis);

}  // namespace csgeval::arrangement
