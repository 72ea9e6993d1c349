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

namespace csgeval::geometry {
namespace {

constexpr double kRad2Deg = 57.2957795130823208767;  // OpenSCAD's M_RAD2DEG literal
constexpr double kSqrt3 = 1.73205080756887719318;
constexpr double kSqrt1_3 = 0.57735026918962573106;

// floor(x / 180) converted to int as x86-64 code does (out of range or NaN: INT_MIN).
int half_turns(double x) {
  const double f = std::floor(x / 180.0);
  return (f >= -2147483648.0 && f <= 2147483647.0) ? int(f) : int(0x80000000u);
}

}  // namespace

double tan_degrees(double x) {
  const int cycles = half_turns(x);
  if (!(x < 180.0 && x >= 0.0)) {
    if (!(x < kHuge && x > -kHuge)) return std::numeric_limits<double>::quiet_NaN();
    x -= 180.0 * cycles;
  }
  const bool oppose = x > 90.0;
  if (oppose) x = 180.0 - x;
  const double infinity = std::numeric_limits<double>::infinity();
  if (x == 0.0) x = cycles % 2 == 0 ? 0.0 : -0.0;
  else if (x == 30.0) x = kSqrt1_3;
  else if (x == 45.0) x = 1.0;
  else if (x == 60.0) x = kSqrt3;
  else if (x == 90.0) x = cycles % 2 == 0 ? infinity : -infinity;
  else x = std::tan(x * kDeg2Rad);
  return oppose ? -x : x;
}

// The inverse functions snap to a whole number of degrees when its forward value is exact.
double asin_degrees(double x) {
  const double degrees = std::asin(x) * kRad2Deg, whole = std::round(degrees);
  return sin_degrees(whole) == x ? whole : degrees;
}

double acos_degrees(double x) {
  const double degrees = std::acos(x) * kRad2Deg, whole = std::round(degrees);
  return cos_degrees(whole) == x ? whole : degrees;
}

double atan_degrees(double x) {
  const double degrees = std::atan(x) * kRad2Deg, whole = std::round(degrees);
  return tan_degrees(whole) == x ? whole : degrees;
}

double atan2_degrees(double y, double x) {
  const double degrees = std::atan2(y, x) * kRad2Deg, whole = std::round(degrees);
  return std::fabs(degrees - whole) < 3.0E-14 ? whole : degrees;
}

}  // namespace csgeval::geometry
