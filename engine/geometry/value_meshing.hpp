// Meshing of the leaves whose geometry comes from value lists.
#pragma once

#include "engine/geometry/arguments.hpp"
#include "engine/geometry/polyset.hpp"

namespace csgeval::geometry {

PolySet mesh_polyhedron(const Arguments& args);
Polygon2d mesh_polygon(const Arguments& args);

}  // namespace csgeval::geometry
