#include "base/version.hpp"

namespace csgeval {
const char* version_string() { return "csgeval " CSGEVAL_VERSION; }
}  // namespace csgeval
