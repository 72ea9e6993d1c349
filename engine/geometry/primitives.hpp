// The 3D and 2D leaves, meshed exactly as OpenSCAD 2021.01's primitives.cc: same vertex
// positions, same polygon order and vertex order (which grid snapping depends on).
#pragma once

#include <vector>

#include "engine/geometry/fragments.hpp"
#include "engine/geometry/polyset.hpp"

namespace csgeval::geometry {

// Empty when a size is not positive or not finite (OpenSCAD's behaviour).
PolySet mesh_cube(double x, double y, double z, bool center);
PolySet mesh_sphere(double r, const Resolution& res);
PolySet mesh_cylinder(double h, double r1, double r2, bool center, const Resolution& res);

Polygon2d mesh_square(double x, double y, bool center);
Polygon2d mesh_circle(double r, const Resolution& res);

// generate_circle(): point i of n at 360*i/n degrees on a circle of radius r.
void generate_circle(double r, int fragments, std::vector<Vec2>& out);

}  // namespace csgeval::geometry
