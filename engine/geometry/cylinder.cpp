#include <cmath>

#include "engine/geometry/primitives.hpp"

namespace csgeval::geometry {

// Side quads (or triangles for a cone), then the bottom and top polygons; fragments from the
// larger radius (OpenSCAD's primitives.cc, CYLINDER).
PolySet mesh_cylinder(double h, double r1, double r2, bool center, const Resolution& res) {
  PolySet p;
  p.convex = Convexity::kConvex;
  if (!(h > 0) || std::isinf(h) || !(r1 >= 0 && r2 >= 0 && (r1 > 0 || r2 > 0)) || std::isinf(r1) ||
      std::isinf(r2))
    return p;
  const int fragments = get_fragments_from_r(std::fmax(r1, r2), res);
  const double z1 = center ? -h / 2 : 0;
  const double z2 = center ? +h / 2 : h;
  std::vector<Vec2> c1, c2;
  generate_circle(r1, fragments, c1);
  generate_circle(r2, fragments, c2);
  auto lo = [&](int i) { return Vec3{c1[i].x, c1[i].y, z1}; };
  auto hi = [&](int i) { return Vec3{c2[i].x, c2[i].y, z2}; };

  for (int i = 0; i < fragments; ++i) {
    const int j = (i + 1) % fragments;
    if (r1 == r2) {
      p.begin_polygon();
      p.insert_vertex(lo(i));
      p.insert_vertex(hi(i));
      p.insert_vertex(hi(j));
      p.insert_vertex(lo(j));
    } else {
      if (r1 > 0) {
        p.begin_polygon();
        p.insert_vertex(lo(i));
        p.insert_vertex(hi(i));
        p.insert_vertex(lo(j));
      }
      if (r2 > 0) {
        p.begin_polygon();
        p.insert_vertex(hi(i));
        p.insert_vertex(hi(j));
        p.insert_vertex(lo(j));
      }
    }
  }
  if (r1 > 0) {
    p.begin_polygon();
    for (int i = 0; i < fragments; ++i) p.insert_vertex(lo(i));
  }
  if (r2 > 0) {
    p.begin_polygon();
    for (int i = 0; i < fragments; ++i) p.append_vertex(hi(i));
  }
  return p;
}

}  // namespace csgeval::geometry
