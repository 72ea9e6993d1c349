// Writers of a 3D result, in OpenSCAD 2021.01's layouts (export_stl.cc, export_off.cc,
// export_amf.cc, export_3mf.cc) but with every number written exactly (number_text.hpp), and OBJ.
// The mesh is written as given: make it representable in the format first (representable.hpp).
#pragma once

#include <array>
#include <optional>
#include <ostream>
#include <vector>

#include "engine/io/format.hpp"
#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::io {

// An RGBA color per triangle (nullopt: none), for the formats that carry colors (OFF, AMF).
using FaceColors = std::vector<std::optional<std::array<float, 4>>>;

void write_ascii_stl(const TriangleMesh& mesh, std::ostream& out);
// 80-byte header, count, then per triangle a float normal, three float corners, 2 zero bytes.
void write_binary_stl(const TriangleMesh& mesh, std::ostream& out);
// With colors, each face line ends with "r g b a" (0..1; OpenSCAD's default face color where a
// triangle has none).
void write_off(const TriangleMesh& mesh, std::ostream& out, const FaceColors* colors = nullptr);
void write_obj(const TriangleMesh& mesh, std::ostream& out);
// With colors, each triangle carries a <color> element.
void write_amf(const TriangleMesh& mesh, std::ostream& out, const FaceColors* colors = nullptr);
// Through lib3mf (float coordinates), one mesh object named "OpenSCAD Model" as OpenSCAD does.
void write_3mf(const TriangleMesh& mesh, std::ostream& out);

// Dispatch by format (colors where the format has them); throws std::invalid_argument for a 2D
// format.
void write_mesh(const TriangleMesh& mesh, Format format, std::ostream& out, const FaceColors* colors = nullptr);

}  // namespace csgeval::io
