#include "scad/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace csgeval::scad {

namespace {

// The first 6 significant digits of |value| rounded half up from the exact binary value (as
// double-conversion's bignum path rounds), and the decimal exponent of the first one.
void six_digits(double value, char digits[6], int& exponent) {
  // 40 digits: a double differs from a 7-digit decimal by 0 or by more than 1e-23 of itself, so
  // digit 7 onwards are exact enough to decide the rounding.
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, std::fabs(value), std::chars_format::scientific, 40);
  *r.ptr = 0;
  // "d.dddd...e+XX"
  char all[41];
  all[0] = buffer[0];
  for (int i = 1; i < 41; ++i) all[i] = buffer[i + 1];
  exponent = std::atoi(buffer + 43);
  for (int i = 0; i < 6; ++i) digits[i] = all[i];
  if (all[6] >= '5') {
    int i = 5;
    while (i >= 0 && digits[i] == '9') digits[i--] = '0';
    if (i >= 0) {
      ++digits[i];
    } else {
      digits[0] = '1';
      ++exponent;
    }
  }
}

// Drops trailing zeros after a decimal point, and the point when nothing follows it.
void trim_fraction(std::string& s) {
  if (s.find('.') == std::string::npos) return;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
}

}  // namespace

void append_number(std::string& out, double value) {
  if (std::isinf(value)) {
    out += value < 0 ? "-inf" : "inf";
    return;
  }
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  if (value == 0) {
    out += '0';
    return;
  }
  char d[6];
  int e = 0;
  six_digits(value, d, e);
  if (value < 0) out += '-';
  std::string s;
  if (e < -5 || e >= 6) {
    s.assign(1, d[0]);
    s += '.';
    s.append(d + 1, 5);
    trim_fraction(s);
    out += s;
    out += 'e';
    out += e < 0 ? '-' : '+';
    out += std::to_string(std::abs(e));
    return;
  }
  const int point = e + 1;  // digits before the decimal point
  if (point <= 0) {
    s = "0.";
    s.append(std::size_t(-point), '0');
    s.append(d, 6);
  } else {
    s.assign(d, std::size_t(point));
    if (point < 6) {
      s += '.';
      s.append(d + point, std::size_t(6 - point));
    }
  }
  trim_fraction(s);
  out += s;
}

std::string format_number(double value) {
  std::string s;
  append_number(s, value);
  return s;
}

std::string format_stream_number(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

std::string format_fixed(double value) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, "%f", value);
  return buffer;
}

}  // namespace csgeval::scad
