// How every point of an arrangement is constructed from the soup (Lévy 2.1.3): an input
// vertex, an edge crossing a triangle's plane, two coplanar edges crossing, or three
// triangles' planes meeting. The key is the recipe; equal keys are equal points, and equal
// points may have different keys (then exact comparison merges them).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "engine/arrangement/soup.hpp"
#include "kernel/exact_point.hpp"

namespace csgeval::arrangement {

enum class PointKind : uint8_t { Vertex, EdgePlane, CoplanarEdges, ThreePlanes };

struct PointKey {
  PointKind kind = PointKind::Vertex;
  uint8_t axis = 0;  // CoplanarEdges: the projection that computes the crossing
  // Vertex: {v}; EdgePlane: {edge v0 < v1, triangle}; CoplanarEdges: {v0 < v1, v2 < v3} with
  // (v0, v1) < (v2, v3); ThreePlanes: triangles t0 < t1 < t2.
  uint32_t id[4] = {0, 0, 0, 0};

  friend bool operator==(const PointKey&, const PointKey&) = default;
  friend auto operator<=>(const PointKey&, const PointKey&) = default;
};

struct PointKeyHash {
  size_t operator()(const PointKey& k) const {
    uint64_t h = uint64_t(k.kind) * 0x9E3779B97F4A7C15ull + k.axis;
    for (uint32_t v : k.id) h = (h ^ v) * 0x100000001B3ull + (h >> 29);
    return size_t(h);
  }
};

PointKey vertex_key(uint32_t v);
PointKey edge_plane_key(uint32_t e0, uint32_t e1, uint32_t triangle);
PointKey coplanar_edges_key(uint32_t a0, uint32_t a1, uint32_t b0, uint32_t b1, int axis);
PointKey three_planes_key(uint32_t t0, uint32_t t1, uint32_t t2);

// The coordinates the recipe shows to be doubles, one at a time (bit k for coordinate k, its
// value in values[k]): those an edge's ends share, the one a triangle's plane is perpendicular
// to. All three (7) for an input vertex, an axis-parallel edge through a plane perpendicular to
// that axis, two coplanar edges each constant along what the other varies in, three planes
// perpendicular to the three axes: axis-aligned models (boxes, grids, extrusions' tops and
// walls) construct mostly such points, and predicates on them take the double paths instead of
// rational arithmetic. Points on a model's axis-aligned faces and edges share single such
// coordinates with many others, and comparing them then needs no exact coordinates (the
// assembly's sort). A coordinate left out may still be a double.
unsigned double_coordinates(const PointKey& key, const Soup& soup, Vec3& values);

kernel::IntervalPoint3 interval_of(const PointKey& key, const Soup& soup);
kernel::ExactPoint3 exact_of(const PointKey& key, const Soup& soup);

}  // namespace csgeval::arrangement
