// Writers of a 2D result, in OpenSCAD 2021.01's layouts (export_svg.cc, export_dxf.cc), numbers
// written exactly.
#pragma once

#include <ostream>

#include "engine/geometry/polyset.hpp"
#include "engine/io/format.hpp"

namespace csgeval::io {

// One <path> with an "M x,-y L ... z" subpath per outline (y flipped), viewBox from the integer
// bounds, as OpenSCAD.
void write_svg(const geometry::Polygon2d& polygon, std::ostream& out);
// A LINE entity per outline edge, with the BLOCKS and OBJECTS sections importers expect.
void write_dxf(const geometry::Polygon2d& polygon, std::ostream& out);

// Dispatch by format; throws std::invalid_argument for a 3D format.
void write_polygon(const geometry::Polygon2d& polygon, Format format, std::ostream& out);

}  // namespace csgeval::io
