#include "parser/number_literal.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <system_error>

namespace csgeval::parser {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

const char* skip_digits(const char* p, const char* end) {
  while (p != end && is_digit(*p)) ++p;
  return p;
}

// from_chars reports a value that rounds to 0 or to inf as out of range without saying which.
// Which one is decided by the decimal exponent of the first significant digit: overflow needs it
// above 308, underflow below -323, so its sign suffices. Saturating arithmetic keeps absurdly long
// tokens (a megabyte of digits, an exponent of 10^30) exact enough for that sign.
double out_of_range_value(const char* first, const char* last) {
  constexpr int64_t kCap = int64_t{1} << 59;  // kCap * 10 + 9 and 2 * kCap fit in int64_t
  auto saturate = [&](int64_t v) { return v > kCap ? kCap : v < -kCap ? -kCap : v; };
  int64_t magnitude = 0;  // position of the first significant digit relative to the point
  bool seen_significant = false, after_point = false;
  const char* p = first;
  for (; p != last && *p != 'e' && *p != 'E'; ++p) {
    if (*p == '.') {
      after_point = true;
    } else if (!seen_significant && *p == '0') {
      if (after_point) magnitude = saturate(magnitude - 1);
    } else {
      seen_significant = true;
      if (!after_point) magnitude = saturate(magnitude + 1);
    }
  }
  int64_t exponent = 0;
  if (p != last) {
    ++p;
    bool negative = *p == '-';
    if (*p == '-' || *p == '+') ++p;
    for (; p != last; ++p) exponent = std::min(kCap, exponent * 10 + (*p - '0'));
    if (negative) exponent = -exponent;
  }
  return saturate(magnitude + exponent) > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

// Clinger's fast path: with at most 15 significant digits the digits are an exact double m, and
// 10^k is exact for k <= 22, so m * 10^k and m / 10^k, each rounded once, are correctly rounded,
// which is what strtod returns. Most numbers OpenSCAD writes ("0", "750", "0.866025") qualify.
bool fast_value(const char* first, const char* last, double& value) {
  static constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  uint64_t mantissa = 0;
  int digits = 0, scale = 0;  // value = mantissa * 10^scale
  bool after_point = false;
  const char* p = first;
  for (; p != last && *p != 'e' && *p != 'E'; ++p) {
    if (*p == '.') {
      after_point = true;
      continue;
    }
    if (digits == 0 && *p == '0') {
      if (after_point) --scale;
      continue;
    }
    if (++digits > 15) return false;
    mantissa = mantissa * 10 + uint64_t(*p - '0');
    if (after_point) --scale;
  }
  if (p != last) {
    ++p;
    bool negative = *p == '-';
    if (*p == '-' || *p == '+') ++p;
    int exponent = 0;
    for (; p != last; ++p) {
      if (exponent > 1000) return false;
      exponent = exponent * 10 + (*p - '0');
    }
    scale += negative ? -exponent : exponent;
  }
  if (mantissa == 0) {
    value = 0;
  } else if (scale >= 0 && scale <= 22) {
    value = double(mantissa) * kPowersOfTen[scale];
  } else if (scale < 0 && scale >= -22) {
    value = double(mantissa) / kPowersOfTen[-scale];
  } else {
    return false;
  }
  return true;
}

}  // namespace

bool scan_number(const char*& pos, const char* end, double& value) {
  const char* p = pos;
  const char* integer_end = skip_digits(p, end);
  bool has_digits = integer_end != p;
  p = integer_end;
  if (p != end && *p == '.') {
    const char* fraction_end = skip_digits(p + 1, end);
    has_digits = has_digits || fraction_end != p + 1;
    p = fraction_end;
  }
  if (!has_digits) return false;
  if (p != end && (*p == 'e' || *p == 'E')) {
    const char* q = p + 1;
    if (q != end && (*q == '+' || *q == '-')) ++q;
    const char* exponent_end = skip_digits(q, end);
    if (exponent_end != q) p = exponent_end;  // "1e" is the number 1 followed by "e"
  }
  if (fast_value(pos, p, value)) {
    pos = p;
    return true;
  }
  auto [last, error] = std::from_chars(pos, p, value, std::chars_format::general);
  if (error == std::errc::result_out_of_range) {
    value = out_of_range_value(pos, p);
  } else if (error != std::errc() || last != p) {
    return false;  // cannot happen for text matching the token pattern
  }
  pos = p;
  return true;
}

bool is_number_token(std::string_view text) {
  const char* p = text.data();
  const char* end = p + text.size();
  double ignored;
  return scan_number(p, end, ignored) && p == end;
}

void append_number(std::string& out, double value) {
  if (std::isnan(value)) {
    out += std::signbit(value) ? "-nan" : "nan";
    return;
  }
  char buffer[32];
  // 32 bytes always suffice for the shortest form of a double.
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

}  // namespace csgeval::parser
