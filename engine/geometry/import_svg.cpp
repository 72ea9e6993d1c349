#include "engine/geometry/imports.hpp"

namespace csgeval::geometry {

Polygon2d import_svg(const std::filesystem::path& file, double, bool, const Resolution&) {
  throw ImportFailure("SVG import is not supported yet: " + file.string());
}

}  // namespace csgeval::geometry
