#include <cmath>

#include "engine/geometry/primitives.hpp"

namespace csgeval::geometry {

// Six quads: top, bottom, then the four sides, each counter-clockwise seen from outside.
PolySet mesh_cube(double x, double y, double z, bool center) {
  PolySet p;
  p.convex = Convexity::kConvex;
  if (!(x > 0 && y > 0 && z > 0) || std::isinf(x) || std::isinf(y) || std::isinf(z)) return p;
  double x1 = 0, y1 = 0, z1 = 0, x2 = x, y2 = y, z2 = z;
  if (center) {
    x1 = -x / 2, x2 = +x / 2;
    y1 = -y / 2, y2 = +y / 2;
    z1 = -z / 2, z2 = +z / 2;
  }
  const Vec3 quads[6][4] = {
      {{x1, y1, z2}, {x2, y1, z2}, {x2, y2, z2}, {x1, y2, z2}},  // top
      {{x1, y2, z1}, {x2, y2, z1}, {x2, y1, z1}, {x1, y1, z1}},  // bottom
      {{x1, y1, z1}, {x2, y1, z1}, {x2, y1, z2}, {x1, y1, z2}},
      {{x2, y1, z1}, {x2, y2, z1}, {x2, y2, z2}, {x2, y1, z2}},
      {{x2, y2, z1}, {x1, y2, z1}, {x1, y2, z2}, {x2, y2, z2}},
      {{x1, y2, z1}, {x1, y1, z1}, {x1, y1, z2}, {x1, y2, z2}},
  };
  for (const auto& q : quads) {
    p.begin_polygon();
    for (const Vec3& v : q) p.append_vertex(v);
  }
  return p;
}

}  // namespace csgeval::geometry
