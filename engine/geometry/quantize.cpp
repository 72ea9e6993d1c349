#include <cmath>
#include <cstdint>

#include "engine/geometry/grid.hpp"
#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {

bool Grid3::has_cell_near(const Key& k) const {
  for (int64_t bx = (k.x - 1) >> 3; bx <= (k.x + 1) >> 3; ++bx)
    for (int64_t by = (k.y - 1) >> 3; by <= (k.y + 1) >> 3; ++by)
      for (int64_t bz = (k.z - 1) >> 3; bz <= (k.z + 1) >> 3; ++bz)
        if (blocks_.find(Key{bx, by, bz}) != blocks_.kAbsent) return true;
  return false;
}

// OpenSCAD's Grid3d<int>::align: truncate v / 2^-20; when that cell is new, take the nearest
// already-seen cell among the 26 neighbours (first in x, y, z order on ties); return the index
// of the vertex and move v onto the cell.
int Grid3::align(Vec3& v) {
  Key key{int64_t(v.x / kGridFine), int64_t(v.y / kGridFine), int64_t(v.z / kGridFine)};
  uint32_t it = cells_.find(key);
  if (it == cells_.kAbsent && has_cell_near(key)) {
    float dist = 10.0f;
    for (int64_t jx = key.x - 1; jx <= key.x + 1; ++jx)
      for (int64_t jy = key.y - 1; jy <= key.y + 1; ++jy)
        for (int64_t jz = key.z - 1; jz <= key.z + 1; ++jz) {
          const uint32_t n = cells_.find(Key{jx, jy, jz});
          if (n == cells_.kAbsent) continue;
          const int64_t dx = key.x - jx, dy = key.y - jy, dz = key.z - jz;
          const float d = std::sqrt(double(dx * dx + dy * dy + dz * dz));
          if (d < dist) dist = d, it = n;
        }
  }
  if (it == cells_.kAbsent) {
    it = cells_.insert(key);
    blocks_.insert(Key{key.x >> 3, key.y >> 3, key.z >> 3});
  }
  key = cells_.key(it);
  v = {key.x * kGridFine, key.y * kGridFine, key.z * kGridFine};
  return int(it);
}

void quantize_vertices(PolySet& ps) {
  Grid3 grid;
  PolySet out;
  out.convex = ps.convex;
  out.convexity = ps.convexity;
  out.from_boolean = ps.from_boolean;
  out.points.reserve(ps.points.size());
  std::vector<int> indices;
  for (size_t i = 0; i < ps.polygon_count(); ++i) {
    std::span<Vec3> p = ps.polygon(i);
    indices.resize(p.size());
    for (size_t k = 0; k < p.size(); ++k) indices[k] = grid.align(p[k]);
    const size_t start = out.points.size();
    for (size_t k = 0; k < p.size(); ++k)
      if (indices[k] != indices[(k + 1) % p.size()]) out.points.push_back(p[k]);
    if (out.points.size() - start < 3) {
      out.points.resize(start);  // collapsed polygon
    } else {
      out.offsets.push_back(static_cast<uint32_t>(out.points.size()));
    }
  }
  ps = std::move(out);
}

}  // namespace csgeval::geometry
