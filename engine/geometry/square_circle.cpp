#include <cmath>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/primitives.hpp"

namespace csgeval::geometry {

// Counter-clockwise from the lower left corner; already sanitized (OpenSCAD sets the flag).
Polygon2d mesh_square(double x, double y, bool center) {
  Polygon2d p;
  p.sanitized = true;
  if (!(x > 0 && y > 0) || std::isinf(x) || std::isinf(y)) return p;
  Vec2 v1{0, 0}, v2{x, y};
  if (center) {
    v1 = v1 - Vec2{x / 2, y / 2};
    v2 = v2 - Vec2{x / 2, y / 2};
  }
  p.outlines.push_back({{v1, {v2.x, v1.y}, v2, {v1.x, v2.y}}, true});
  return p;
}

Polygon2d mesh_circle(double r, const Resolution& res) {
  Polygon2d p;
  p.sanitized = true;
  if (!(r > 0) || std::isinf(r)) return p;
  const int fragments = get_fragments_from_r(r, res);
  Outline2d o;
  o.vertices.resize(fragments);
  for (int i = 0; i < fragments; ++i) {
    const double phi = (360.0 * i) / fragments;
    o.vertices[i] = {r * cos_degrees(phi), r * sin_degrees(phi)};
  }
  p.outlines.push_back(std::move(o));
  return p;
}

}  // namespace csgeval::geometry
