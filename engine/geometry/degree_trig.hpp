// Trigonometry in degrees, exact at multiples of 30 and 45 degrees, as OpenSCAD 2021.01's
// degree_trig.cc (so cos(90) is exactly 0 and circle vertices land where OpenSCAD's do).
#pragma once

namespace csgeval::geometry {

double sin_degrees(double x);
double cos_degrees(double x);
double tan_degrees(double x);
// The inverses, in degrees (whole when the forward function gives x back exactly).
double asin_degrees(double x);
double acos_degrees(double x);
double atan_degrees(double x);
double atan2_degrees(double y, double x);

}  // namespace csgeval::geometry
