#include "parser/identifier.hpp"

#include <array>

#include "parser/number_literal.hpp"

namespace csgeval::parser {
namespace {

bool is_keyword(std::string_view word, NameUse use) {
  if (word.size() < 2 || word.size() > 8) return false;  // the lengths of the keywords below
  static constexpr std::array<std::string_view, 7> kAlways = {
      "module", "function", "if", "else", "true", "false", "undef"};
  static constexpr std::array<std::string_view, 5> kNotModuleNames = {
      "for", "let", "assert", "echo", "each"};
  for (std::string_view k : kAlways)
    if (word == k) return true;
  if (use == NameUse::kArgument)
    for (std::string_view k : kNotModuleNames)
      if (word == k) return true;
  return false;
}

}  // namespace

std::size_t identifier_length(std::string_view text, NameUse use) {
  std::size_t n = !text.empty() && text[0] == '$' ? 1 : 0;
  std::size_t word_begin = n;
  while (n < text.size() && is_identifier_char(text[n])) ++n;
  if (n == word_begin) return 0;
  std::string_view word = text.substr(0, n);
  if (word_begin == 0 && (is_number_token(word) || is_keyword(word, use))) return 0;
  return n;
}

}  // namespace csgeval::parser
