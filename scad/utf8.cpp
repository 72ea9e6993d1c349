#include "scad/utf8.hpp"

namespace csgeval::scad {

namespace {

bool continuation(unsigned char c) { return c >= 0x80 && c <= 0xBF; }

// lexer.l: U2{U} | U3{U}{U} | U4{U}{U}{U} with U2 = [\xc2-\xdf], U3 = [\xe0-\xef], U4 = [\xf0-\xf4].
std::size_t lexer_unicode_char(std::string_view s, std::size_t i) {
  const unsigned char c = (unsigned char)s[i];
  const std::size_t n = (c >= 0xC2 && c <= 0xDF) ? 2 : (c >= 0xE0 && c <= 0xEF) ? 3 : (c >= 0xF0 && c <= 0xF4) ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if (!continuation((unsigned char)s[i + k])) return 0;
  return n;
}

}  // namespace

std::size_t utf8_run_length(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const std::size_t n = lexer_unicode_char(s, i);
    if (n == 0) break;
    i += n;
  }
  return i;
}

bool utf8_valid(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && s[i] != '\0') {
    const unsigned char c = (unsigned char)s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t n;
    uint32_t code, min;
    if (c >= 0xC2 && c <= 0xDF) n = 2, code = c & 0x1F, min = 0x80;
    else if (c >= 0xE0 && c <= 0xEF) n = 3, code = c & 0x0F, min = 0x800;
    else if (c >= 0xF0 && c <= 0xF4) n = 4, code = c & 0x07, min = 0x10000;
    else return false;
    if (i + n > s.size()) return false;
    for (std::size_t k = 1; k < n; ++k) {
      if (!continuation((unsigned char)s[i + k])) return false;
      code = (code << 6) | ((unsigned char)s[i + k] & 0x3F);
    }
    if (code < min || !unichar_valid(code)) return false;
    i += n;
  }
  return true;
}

}  // namespace csgeval::scad
