// The echo module's text goes to OpenSCAD's LOG as the format string itself (control.cc), so
// boost::format reads it: a '%' followed by a digit starts a directive, which prints nothing for
// want of arguments; any other '%' is kept (printutils.h's MessageClass escapes it).
#pragma once

#include <string>

namespace csgeval::scad {

std::string format_without_arguments(const std::string& text);

}  // namespace csgeval::scad
