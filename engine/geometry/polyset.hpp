// OpenSCAD's two geometry kinds, as OpenSCAD 2021.01 builds them: a 3D polygon soup (PolySet)
// and 2D outlines (Polygon2d).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/mesh/vec.hpp"

namespace csgeval::geometry {

// OpenSCAD's boost::tribool PolySet::convex: primitives that are known convex (cube, sphere,
// cylinder, hull results) say kConvex and skip the convexity test before a boolean.
enum class Convexity : uint8_t { kUnknown, kConvex, kNotConvex };

// A 3D polygon mesh exactly as OpenSCAD stores it: a list of polygons, each a list of vertex
// positions (not indexed: the same point appears once per polygon that uses it, and the order in
// which vertices are visited matters for grid snapping).
// Orientation: counter-clockwise seen from outside (right-hand normal points out). OpenSCAD's
// polyhedron() faces are clockwise seen from outside; polyhedron meshing reverses them, as
// OpenSCAD's insert_vertex does.
// Polygons may be non-convex and (after a transformation) non-planar; they may have fewer than
// 3 vertices when the input had such faces.
struct PolySet {
  std::vector<Vec3> points;             // every polygon's vertices, one after the other
  std::vector<uint32_t> offsets{0};     // polygon i is points[offsets[i] .. offsets[i+1])
  Convexity convex = Convexity::kUnknown;
  int convexity = 1;                    // the `convexity` render hint, carried along
  // True when this geometry is the result of a boolean (OpenSCAD would hold a Nef polyhedron
  // here): hull() then takes its vertices as they are; resize()/multmatrix act alike.
  bool from_boolean = false;

  size_t polygon_count() const { return offsets.size() - 1; }
  bool empty() const { return polygon_count() == 0; }
  std::span<const Vec3> polygon(size_t i) const {
    return {points.data() + offsets[i], points.data() + offsets[i + 1]};
  }
  std::span<Vec3> polygon(size_t i) { return {points.data() + offsets[i], points.data() + offsets[i + 1]}; }

  // OpenSCAD's append_poly(): start a new polygon.
  void begin_polygon() { offsets.push_back(static_cast<uint32_t>(points.size())); }
  // OpenSCAD's append_vertex(): add at the end of the current polygon.
  void append_vertex(Vec3 v) {
    points.push_back(v);
    ++offsets.back();
  }
  // OpenSCAD's insert_vertex(): add at the front of the current polygon (reverses the order).
  void insert_vertex(Vec3 v) {
    points.insert(points.begin() + offsets[offsets.size() - 2], v);
    ++offsets.back();
  }
  // Appends all polygons of `other` (OpenSCAD's PolySet::append).
  void append(const PolySet& other);
  void reverse_polygon(size_t i);
};

// A closed 2D contour. `positive` is OpenSCAD's Outline2d::positive: counter-clockwise outer
// boundary (true) or clockwise hole (false), as Clipper reports it.
struct Outline2d {
  std::vector<Vec2> vertices;
  bool positive = true;
};

// OpenSCAD's Polygon2d. When `sanitized`, outlines do not intersect, outer boundaries are
// counter-clockwise and holes clockwise (the output of Clipper, or a square/circle); otherwise
// outlines are as the user wrote them and are sanitized (even-odd union) before use.
struct Polygon2d {
  std::vector<Outline2d> outlines;
  bool sanitized = false;
  int convexity = 1;

  bool empty() const { return outlines.empty(); }
};

// Outer boundaries minus holes (the signed areas of the outlines, summed).
double signed_area(const Polygon2d& polygon);

// OpenSCAD's Polygon2d::is_convex(): one outline with no right turn.
bool is_convex(const Polygon2d& polygon);

// Axis-aligned bounds; empty input gives an inverted box (min > max).
struct Box3 {
  Vec3 min{1e300, 1e300, 1e300}, max{-1e300, -1e300, -1e300};
  bool empty() const { return min.x > max.x; }
};
Box3 bounding_box(const PolySet& ps);
Box3 bounding_box(const Polygon2d& polygon);

}  // namespace csgeval::geometry
