// Trigonometry in degrees, exact at multiples of 30 and 45 degrees, as OpenSCAD 2021.01's
// degree_trig.cc (so cos(90) is exactly 0 and circle vertices land where OpenSCAD's do).
#pragma once

namespace csgeval::geometry {

double sin_degrees(double x);
double cos_degrees(double x);

}  // namespace csgeval::geometry
