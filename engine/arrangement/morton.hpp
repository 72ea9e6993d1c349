// Morton (Z-curve) codes: interleaved bits of quantized coordinates, for spatial orderings.
#pragma once

#include <cstdint>

namespace csgeval::arrangement {

// The low 21 bits of x, with two zero bits after each (so that three may interleave).
inline uint64_t spread_bits(uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

// x in [lo, hi] quantized to 21 bits (0 when the range is empty or not finite).
inline uint64_t quantize21(double x, double lo, double hi) {
  double range = hi - lo;
  if (!(range > 0) || !(range < 1e308)) return 0;
  double q = (x - lo) / range * 2097151.0;
  return q > 0 ? uint64_t(q < 2097151.0 ? q : 2097151.0) : 0;
}

}  // namespace csgeval::arrangement
