#include "parser/number_literal.hpp"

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
  constexpr int64_t kCap = int64_t{1} << 60;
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
    for (; p != last; ++p) exponent = saturate(exponent * 10 + (*p - '0'));
    if (negative) exponent = -exponent;
  }
  return saturate(magnitude + exponent) > 0 ? std::numeric_limits<double>::infinity() : 0.0;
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
