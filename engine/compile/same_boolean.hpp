// Whether two nested booleans are the same computation: the same leaf meshes (exactly, vertex
// by vertex and triangle by triangle) under the same expression. The engine is deterministic,
// so such booleans have the same result: a tree whose branches repeat a subtree in their own
// frames (fractal trees, OpenSCAD's tree example) evaluates each distinct branch once, as
// OpenSCAD's geometry cache does. Provenance is not part of it: it names where leaves come from,
// not what they are.
#pragma once

#include <cstdint>

#include "engine/compile/compiled.hpp"

namespace csgeval::compile {

// A hash of what same_boolean compares (equal for same booleans).
uint64_t boolean_hash(const Compiled& c);

bool same_boolean(const Compiled& a, const Compiled& b);

// The triangles of the leaves (what keeping a copy costs).
size_t leaf_triangles(const Compiled& c);

}  // namespace csgeval::compile
