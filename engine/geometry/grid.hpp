// OpenSCAD's Grid3d<int> (grid.h): the 2^-20 snapping grid with neighbour merging.
#pragma once

#include <cstdint>
#include <unordered_map>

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
    size_t operator()(const Key& k) const {
      uint64_t h = uint64_t(k.x) * 0x9E3779B97F4A7C15ull;
      h ^= uint64_t(k.y) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
      h ^= uint64_t(k.z) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
      return size_t(h);
    }
  };
  std::unordered_map<Key, int, KeyHash> cells_;
};

}  // namespace csgeval::geometry
