#include "engine/geometry/degree_trig.hpp"

#include <cmath>
#include <limits>

namespace csgeval::geometry {
namespace {

constexpr double kDeg2Rad = 0.017453292519943295769;  // OpenSCAD's M_DEG2RAD literal
constexpr double kSqrt3_4 = 0.86602540378443859659;  // OpenSCAD's M_SQRT3_4 literal
// Beyond this the reduction to [0, 360) has no accuracy left; OpenSCAD returns NaN.
constexpr double kHuge = double(1L << 26) * 360.0 * double(1L << 26);

// Reduces x to [0, 360) as OpenSCAD does; false when x is out of range (result NaN).
bool reduce(double& x) {
  if (x < 360.0 && x >= 0.0) return true;
  if (x < kHuge && x > -kHuge) {
    x -= 360.0 * std::floor(x / 360.0);
    return true;
  }
  return false;
}

}  // namespace

double sin_degrees(double x) {
  if (!reduce(x)) return std::numeric_limits<double>::quiet_NaN();
  const bool oppose = x >= 180.0;
  if (oppose) x -= 180.0;
  if (x > 90.0) x = 180.0 - x;
  if (x < 45.0) {
    x = x == 30.0 ? 0.5 : std::sin(x * kDeg2Rad);
  } else if (x == 45.0) {
    x = M_SQRT1_2;
  } else if (x == 60.0) {
    x = kSqrt3_4;
  } else {  // NaN falls here too
    x = std::cos((90.0 - x) * kDeg2Rad);
  }
  return oppose ? -x : x;
}

double cos_degrees(double x) {
  if (!reduce(x)) return std::numeric_limits<double>::quiet_NaN();
  bool oppose = x >= 180.0;
  if (oppose) x -= 180.0;
  if (x > 90.0) {
    x = 180.0 - x;
    oppose = !oppose;
  }
  if (x > 45.0) {
    x = x == 60.0 ? 0.5 : std::sin((90.0 - x) * kDeg2Rad);
  } else if (x == 45.0) {
    x = M_SQRT1_2;
  } else if (x == 30.0) {
    x = kSqrt3_4;
  } else {
    x = std::cos(x * kDeg2Rad);
  }
  return oppose ? -x : x;
}

}  // namespace csgeval::geometry
