// UTF-8 as OpenSCAD 2021.01 handles it through glib: characters are stepped over by their lead byte
// (g_utf8_next_char's table, even in invalid text), counted up to the first NUL (g_utf8_strlen),
// decoded with g_utf8_get_char (encoding: parser/string_literal.hpp's append_code_point).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace csgeval::scad {

// g_utf8_skip: the byte length of the character whose lead byte is `b`.
inline std::size_t utf8_step(unsigned char b) {
  if (b < 0xC0) return 1;
  if (b < 0xE0) return 2;
  if (b < 0xF0) return 3;
  if (b < 0xF8) return 4;
  if (b < 0xFC) return 5;
  if (b < 0xFE) return 6;
  return 1;
}

// g_utf8_strlen(s, -1): characters before the first NUL (a last character cut short counts).
inline std::size_t utf8_length(std::string_view s) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size() && s[i] != '\0'; i += utf8_step((unsigned char)s[i])) ++n;
  return n;
}

// The byte offset of character `index` (g_utf8_offset_to_pointer).
inline std::size_t utf8_offset(std::string_view s, std::size_t index) {
  std::size_t i = 0;
  for (std::size_t k = 0; k < index && i < s.size(); ++k) i += utf8_step((unsigned char)s[i]);
  return i;
}

// The character starting at byte `i`, as its own string (g_utf8_strncpy(buf, p, 1)).
inline std::string utf8_char_at(std::string_view s, std::size_t i) {
  if (i >= s.size()) return "";
  const std::size_t n = utf8_step((unsigned char)s[i]);
  return std::string(s.substr(i, n));
}

// g_utf8_get_char: the code point at byte `i` (no validation, as glib).
inline uint32_t utf8_decode(std::string_view s, std::size_t i) {
  const unsigned char c = (unsigned char)s[i];
  if (c < 0x80) return c;
  std::size_t n = utf8_step(c);
  uint32_t code = n == 2 ? (c & 0x1F) : n == 3 ? (c & 0x0F) : n == 4 ? (c & 0x07) : n == 5 ? (c & 0x03) : (c & 0x01);
  if (n == 1) return c;
  for (std::size_t k = 1; k < n; ++k) code = (code << 6) | ((i + k < s.size() ? (unsigned char)s[i + k] : 0) & 0x3F);
  return code;
}

// g_unichar_validate.
inline bool unichar_valid(uint32_t c) { return c < 0x110000 && (c & 0xFFFFF800) != 0xD800; }

// g_utf8_validate(s, -1, NULL): well-formed UTF-8 up to the first NUL.
bool utf8_valid(std::string_view s);

// lexer.l's {UNICODE}+: the length of the run of well-formed 2-4 byte characters at the start.
std::size_t utf8_run_length(std::string_view s);

}  // namespace csgeval::scad
