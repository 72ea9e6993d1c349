// OpenSCAD's identifiers (lexer.l: `"$"?[a-zA-Z0-9_]+` when no longer number token matches) and
// the keywords that are not identifiers.
#pragma once

#include <string_view>

namespace csgeval::parser {

inline bool is_identifier_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// Where a name is used: OpenSCAD's grammar accepts `for`, `let`, `assert`, `echo` and `each` as
// module names (parser.y: module_id) but as no other identifier.
enum class NameUse { kModule, kArgument };

// The length of the identifier at the start of `text` (0 when there is none there): the longest
// `$?[A-Za-z0-9_]+`, unless that word is a number token or a keyword.
std::size_t identifier_length(std::string_view text, NameUse use);

// True when the whole of `name` reads back as one identifier.
inline bool is_valid_name(std::string_view name, NameUse use) {
  return !name.empty() && identifier_length(name, use) == name.size();
}

}  // namespace csgeval::parser
