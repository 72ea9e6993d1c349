#include "scad/echo_format.hpp"

#include <cstring>

namespace csgeval::scad {

namespace {

bool digit(char c) { return c >= '0' && c <= '9'; }

// The length of a boost::format directive starting at text[i] == '%' (a digit follows), or 0 when
// it does not parse (then the text is kept).
std::size_t directive_length(const std::string& text, std::size_t i) {
  std::size_t j = i + 1;
  while (j < text.size() && digit(text[j])) ++j;
  if (j < text.size() && text[j] == '%') return j + 1 - i;  // %N%
  if (j < text.size() && text[j] == '$') ++j;               // %N$...
  while (j < text.size() && std::strchr("-+ #0'", text[j])) ++j;
  while (j < text.size() && digit(text[j])) ++j;
  if (j < text.size() && text[j] == '.') {
    ++j;
    while (j < text.size() && digit(text[j])) ++j;
  }
  while (j < text.size() && std::strchr("hlLqjzt", text[j])) ++j;
  if (j >= text.size()) return 0;
  return j + 1 - i;  // the conversion character
}

}  // namespace

std::string format_without_arguments(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 1 < text.size() && digit(text[i + 1])) {
      if (const std::size_t n = directive_length(text, i)) {
        i += n - 1;
        continue;
      }
    }
    out += text[i];
  }
  return out;
}

}  // namespace csgeval::scad
