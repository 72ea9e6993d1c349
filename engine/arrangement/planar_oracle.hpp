// The predicates a planar CDT needs, on points of one plane seen in its dominant projection
// and mirrored so that the plane's reference orientation is counter-clockwise.
#pragma once

#include <array>
#include <deque>
#include <vector>

#include "engine/arrangement/lazy_point.hpp"

namespace csgeval::arrangement {

class PlanarOracle {
 public:
  using Sign = kernel::Sign;

  PlanarOracle(int axis, Sign mirror) : axis_(axis), mirror_(mirror) {}
  // Points of `soup` added here all lie in the plane of its triangle `plane`: orientation zeros
  // their recipes prove (recipe_collinear.hpp) then need no exact coordinates.
  PlanarOracle(int axis, Sign mirror, const Soup& soup, uint32_t plane)
      : axis_(axis), mirror_(mirror), recipe_soup_(&soup), recipe_plane_(plane) {}

  int axis() const { return axis_; }
  // Adds a point owned elsewhere (it must outlive the oracle) or owned here.
  int add(const LazyPoint* p) {
    points_.push_back(p);
    return int(points_.size()) - 1;
  }
  int add(LazyPoint p) {
    owned_.push_back(std::move(p));
    return add(&owned_.back());
  }
  const LazyPoint& point(int i) const { return *points_[i]; }
  // Adds three points (not in any soup) of a triangle whose projection strictly contains the
  // box [lo, hi] of the two projected coordinates; returns them counter-clockwise.
  std::array<int, 3> add_bounding_triangle(const double (&lo)[2], const double (&hi)[2]);
  size_t size() const { return points_.size(); }

  Sign orient2d(int a, int b, int c) const;

  // The Delaunay test with Simulation of Simplicity (kernel/perturbed_incircle.hpp): never Zero.
  Sign incircle(int a, int b, int c, int d) const;

 private:
  int axis_;
  Sign mirror_;
  const Soup* recipe_soup_ = nullptr;
  uint32_t recipe_plane_ = 0;
  std::vector<const LazyPoint*> points_;
  std::deque<LazyPoint> owned_;
};

}  // namespace csgeval::arrangement
