// Reading a mesh file back as an indexed TriangleMesh (for meshdiff and tests): STL (ASCII or
// binary), OFF, AMF and 3MF through the import readers, OBJ here. Vertices are merged by
// position; polygons are triangulated.
#pragma once

#include <filesystem>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::io {

// Throws csgeval::Error naming the file when it cannot be read or parsed.
TriangleMesh read_mesh(const std::filesystem::path& file);

}  // namespace csgeval::io
