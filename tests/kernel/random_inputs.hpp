// Random and deliberately degenerate inputs for the kernel tests. Every generator is
// deterministic in its std::mt19937_64, so a failing case is replayed from its printed seed.
#pragma once

#include <cmath>
#include <random>

#include "kernel/vec.hpp"

namespace csgeval::kernel::testing {

enum class Flavor { Uniform, Grid, WideExponent, Extreme };
constexpr Flavor kFlavors[] = {Flavor::Uniform, Flavor::Grid, Flavor::WideExponent, Flavor::Extreme};

inline double random_double(std::mt19937_64& rng, Flavor flavor) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  switch (flavor) {
    case Flavor::Uniform:
      return unit(rng);
    case Flavor::Grid:  // OpenSCAD's 2^-20 grid, within +-100
      return std::ldexp(double(std::uniform_int_distribution<int64_t>(-100 << 20, 100 << 20)(rng)), -20);
    case Flavor::WideExponent:
      return std::ldexp(unit(rng), std::uniform_int_distribution<int>(-60, 60)(rng));
    case Flavor::Extreme:  // outside the range where expansions are safe
      return std::ldexp(unit(rng), std::uniform_int_distribution<int>(-700, 700)(rng));
  }
  return 0;
}

inline Vec3 random_point(std::mt19937_64& rng, Flavor flavor) {
  return {random_double(rng, flavor), random_double(rng, flavor), random_double(rng, flavor)};
}

// Small integers on a grid, offset far from the origin: exact, and degenerate combinations of
// them stay exact.
inline Vec3 random_lattice_point(std::mt19937_64& rng, double offset) {
  std::uniform_int_distribution<int> small(-8, 8);
  return {offset + small(rng) * 0.125, offset + small(rng) * 0.25, offset + small(rng) * 0.5};
}

// Moves one coordinate of p by one ulp (up or down): near-degenerate, the filters fail.
inline Vec3 nudge(std::mt19937_64& rng, Vec3 p) {
  int k = std::uniform_int_distribution<int>(0, 2)(rng);
  double dir = std::uniform_int_distribution<int>(0, 1)(rng) ? INFINITY : -INFINITY;
  p[k] = std::nextafter(p[k], dir);
  return p;
}

}  // namespace csgeval::kernel::testing
