// The written mesh must be a valid solid (engine/round/valid_solid.hpp) in the precision the file
// holds. Binary STL stores float32, 3MF (lib3mf 1.8, as OpenSCAD) floats
// written with 6 decimals: rounding a valid double mesh to those can make triangles flat or make
// them cross. Here the mesh is rounded, checked exactly,
// and where needed repaired by the engine (the self-union repair of the rounded mesh; the vertices it adds
// join a float vertex a few float spacings away, else round) until it is valid.
#pragma once

#include "engine/io/format.hpp"
#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::io {

enum class Precision : uint8_t { kDouble, kFloat, kSixDecimals };
Precision precision_of(Format f);

// `mesh` (valid in doubles) with every coordinate representable in `p` and still valid. Throws
// csgeval::Error when no valid rounding is found.
TriangleMesh make_representable(const TriangleMesh& mesh, Precision p);

}  // namespace csgeval::io
