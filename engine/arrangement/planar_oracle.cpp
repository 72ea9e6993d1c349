#include "engine/arrangement/planar_oracle.hpp"

#include <algorithm>
#include <stdexcept>

namespace csgeval::arrangement {

kernel::Sign PlanarOracle::incircle(int a, int b, int c, int d) const {
  Sign s = arrangement::incircle(*points_[a], *points_[b], *points_[c], *points_[d], axis_);
  if (s != Sign::Zero) return mirror_ * s;
  int rows[4] = {a, b, c, d};
  int order[4] = {0, 1, 2, 3};
  std::sort(order, order + 4, [&](int x, int y) {
    return lexicographic_compare(*points_[rows[x]], *points_[rows[y]]) == Sign::Negative;
  });
  for (int r : order) {
    int others[3], n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != r) others[n++] = rows[i];
    Sign m = orient2d(others[0], others[1], others[2]);
    if (m != Sign::Zero) return r % 2 == 0 ? m : -m;
  }
  throw std::logic_error("incircle of four collinear points");
}

}  // namespace csgeval::arrangement
