// OpenSCAD's Grid3d<int> (grid.h): the 2^-20 snapping grid with neighbour merging.
#pragma once

#include <cstdint>

#include "engine/geometry/flat_index.hpp"
#include "engine/geometry/fragments.hpp"
#include "engine/mesh/vec.hpp"

namespace csgeval::geometry {

class Grid3 {
 public:
  // Snaps v onto the grid (see quantize.cpp) and returns its vertex index (0, 1, 2 ... in order
  // of first appearance).
  int align(Vec3& v);
  size_t size() const { return cells_.size(); }

 private:
  struct Key {
    int64_t x, y, z;
    friend bool operator==(const Key&, const Key&) = default;
  };
  struct KeyHash {
    size_t operator()(const Key& k) const { return size_t(mix3(uint64_t(k.x), uint64_t(k.y), uint64_t(k.z))); }
  };
  bool has_cell_near(const Key& k) const;

  FlatIndex<Key, KeyHash> cells_;   // numbered by first appearance: the vertex index
  // The 8x8x8 blocks of cells that hold a cell: a new cell whose neighbourhood meets none of
  // them (the usual case) skips the 26 neighbour lookups.
  FlatIndex<Key, KeyHash> blocks_;
};

}  // namespace csgeval::geometry
