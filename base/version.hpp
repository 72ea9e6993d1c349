#pragma once

namespace csgeval {
// "csgeval 0.1.0"
const char* version_string();
}  // namespace csgeval
