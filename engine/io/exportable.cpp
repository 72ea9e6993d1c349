#include "engine/io/exportable.hpp"

#include "base/diagnostics.hpp"

namespace csgeval::io {

void check_exportable(geometry::Dimension dimension, bool empty, Format format, const std::string& input) {
  using geometry::Dimension;
  if (empty || dimension == Dimension::kNone) throw Error(input + ": the top level object is empty");
  if (is_2d(format) && dimension != Dimension::k2)
    throw Error(input + ": the top level object is not a 2D object; " + std::string(format_name(format)) +
                " needs a 2D result");
  if (!is_2d(format) && dimension != Dimension::k3)
    throw Error(input + ": the top level object is not a 3D object; write a 2D result as .svg or .dxf");
}

}  // namespace csgeval::io
