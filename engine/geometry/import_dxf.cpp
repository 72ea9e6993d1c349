#include "engine/geometry/imports.hpp"

namespace csgeval::geometry {

Polygon2d import_dxf(const std::filesystem::path& file, const DxfOptions&, Warnings&) {
  throw ImportFailure("DXF import is not supported yet: " + file.string());
}

}  // namespace csgeval::geometry
