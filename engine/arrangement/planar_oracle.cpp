#include "engine/arrangement/planar_oracle.hpp"

#include "kernel/perturbed_incircle.hpp"

namespace csgeval::arrangement {

kernel::Sign PlanarOracle::incircle(int a, int b, int c, int d) const {
  const int rows[4] = {a, b, c, d};
  Sign exact = mirror_ * arrangement::incircle(*points_[a], *points_[b], *points_[c], *points_[d], axis_);
  return kernel::perturbed_incircle(
      exact, [&](int i, int j, int k) { return orient2d(rows[i], rows[j], rows[k]); },
      [&](int i, int j) { return lexicographic_compare(*points_[rows[i]], *points_[rows[j]]) == Sign::Negative; });
}

}  // namespace csgeval::arrangement
