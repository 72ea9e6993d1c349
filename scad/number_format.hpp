// The two ways OpenSCAD 2021.01 writes a number.
//  - format_number: a Value's text (value.cc, double-conversion's ToPrecision with 6 digits, then
//    trailing zeros trimmed): what echo(), str() and the .csg's matrices and point lists show.
//    Ties round up; exponents have no padding ("1e+6", "1e-7"); -0 is "0".
//  - format_stream_number: C++ ostream's default (printf "%g", 6 digits, ties to even, "1e+06",
//    "-0"): what the .csg shows for most node parameters and what messages show for numbers.
#pragma once

#include <string>

namespace csgeval::scad {

std::string format_number(double value);
void append_number(std::string& out, double value);
std::string format_stream_number(double value);
// boost::format's %f: fixed with 6 decimals.
std::string format_fixed(double value);

}  // namespace csgeval::scad
