// AMF and 3MF imports.
#include "engine/geometry/imports.hpp"

namespace csgeval::geometry {

PolySet import_amf(const std::filesystem::path& file) {
  throw ImportFailure("AMF import is not supported yet: " + file.string());
}
PolySet import_3mf(const std::filesystem::path& file) {
  throw ImportFailure("3MF import is not supported yet: " + file.string());
}

}  // namespace csgeval::geometry
