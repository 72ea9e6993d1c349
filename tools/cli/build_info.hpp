// --info: what csgeval was built with (OpenSCAD's --info prints its libraries' versions).
#pragma once

#include <string>

namespace csgeval::tools {

std::string build_info();

}  // namespace csgeval::tools
