// Colors by name and by hex code (color.cc: webcolors, parse_hex_color), as float channels.
#pragma once

#include <string>

namespace csgeval::scad {

// A CSS color name (lower case) or "transparent"; false when unknown.
bool named_color(const std::string& name, float rgba[4]);
// "#rgb", "#rgba", "#rrggbb" or "#rrggbbaa"; false when it is none of these.
bool hex_color(const std::string& hex, float rgba[4]);

}  // namespace csgeval::scad
