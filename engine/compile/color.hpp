// color() as provenance: the RGBA it sets (OpenSCAD's .csg export writes color([r, g, b, a])).
#pragma once

#include <optional>

#include "engine/compile/compiled.hpp"
#include "parser/ast.hpp"

namespace csgeval::compile {

// The color of a color() node: a vector of 3 or 4 numbers (positional or `c`), or a "#rgb",
// "#rgba", "#rrggbb", "#rrggbbaa" string; `alpha` overrides. nullopt when there is none.
std::optional<Rgba> color_of(const parser::Node& node);

}  // namespace csgeval::compile
