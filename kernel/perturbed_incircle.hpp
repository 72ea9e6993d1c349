// Simulation of Simplicity for the Delaunay test (Edelsbrunner & Mücke 1990; Lévy 2.4): the
// lifted coordinate x^2 + y^2 of each point is raised by eps^rank, rank being its position in
// the lexicographic order of the points. When the exact incircle determinant is zero, the first
// nonzero coefficient, in increasing rank, decides; the coefficient of row r of
// det[(u, v, u^2 + v^2, 1)] is (-1)^r orient2d(the three other rows, in order). The result is
// never Zero for four points of which three are not collinear, and it is consistent: one
// regular triangulation, whatever the order in which the questions are asked.
#pragma once

#include <algorithm>
#include <stdexcept>

#include "kernel/sign.hpp"

namespace csgeval::kernel {

// `exact`: the unperturbed incircle(p0, p1, p2, p3); orient(i, j, k): orient2d of points i, j, k
// (indices into the four); less(i, j): point i before point j lexicographically.
template <class Orient, class Less>
Sign perturbed_incircle(Sign exact, Orient orient, Less less) {
  if (exact != Sign::Zero) return exact;
  int order[4] = {0, 1, 2, 3};
  std::sort(order, order + 4, less);
  for (int r : order) {
    int others[3], n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != r) others[n++] = i;
    Sign m = orient(others[0], others[1], others[2]);
    if (m != Sign::Zero) return r % 2 == 0 ? m : -m;
  }
  throw std::logic_error("incircle of four collinear points");
}

}  // namespace csgeval::kernel
