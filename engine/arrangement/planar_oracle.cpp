#include "engine/arrangement/planar_oracle.hpp"

#include <algorithm>
#include <cmath>

#include "engine/arrangement/recipe_collinear.hpp"
#include "kernel/perturbed_incircle.hpp"

namespace csgeval::arrangement {

std::array<int, 3> PlanarOracle::add_bounding_triangle(const double (&lo)[2], const double (&hi)[2]) {
  int u = (axis_ + 1) % 3, v = (axis_ + 2) % 3;
  // Corners on integers plus powers of two: exact doubles, far outside the box.
  double span = std::ldexp(1.0, std::ilogb(std::max({hi[0] - lo[0], hi[1] - lo[1], 1.0})) + 4);
  double cu = std::floor(lo[0]), cv = std::floor(lo[1]);
  auto corner = [&](double du, double dv) {
    Vec3 p{};
    p[u] = cu + du;
    p[v] = cv + dv;
    return add(LazyPoint(p));
  };
  int s0 = corner(-span, -span), s1 = corner(4 * span, -span), s2 = corner(-span, 4 * span);
  if (orient2d(s0, s1, s2) != Sign::Positive) std::swap(s1, s2);
  return {s0, s1, s2};
}

kernel::Sign PlanarOracle::orient2d(int a, int b, int c) const {
  const LazyPoint &p = *points_[a], &q = *points_[b], &r = *points_[c];
  if (std::optional<Sign> s = orient2d_filtered(p, q, r, axis_)) return mirror_ * *s;
  if (recipe_soup_ && p.in_soup() && q.in_soup() && r.in_soup() &&
      recipes_prove_collinear(*recipe_soup_, recipe_plane_, p.key(), q.key(), r.key()))
    return Sign::Zero;
  return mirror_ * kernel::orient2d(p.exact(), q.exact(), r.exact(), axis_);
}

kernel::Sign PlanarOracle::incircle(int a, int b, int c, int d) const {
  const int rows[4] = {a, b, c, d};
  Sign exact = mirror_ * arrangement::incircle(*points_[a], *points_[b], *points_[c], *points_[d], axis_);
  return kernel::perturbed_incircle(
      exact, [&](int i, int j, int k) { return orient2d(rows[i], rows[j], rows[k]); },
      [&](int i, int j) { return lexicographic_compare(*points_[rows[i]], *points_[rows[j]]) == Sign::Negative; });
}

}  // namespace csgeval::arrangement
