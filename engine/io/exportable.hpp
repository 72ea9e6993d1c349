// OpenSCAD's checkAndExport: a result is written only in a format of its dimension, and only
// when it is not empty.
#pragma once

#include <string>

#include "engine/geometry/geometry.hpp"
#include "engine/io/format.hpp"

namespace csgeval::io {

// Throws csgeval::Error naming `input` when `format` cannot hold the result.
void check_exportable(geometry::Dimension dimension, bool empty, Format format, const std::string& input);

}  // namespace csgeval::io
