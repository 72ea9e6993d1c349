// What OpenSCAD's lexer skips between tokens: spaces, tabs, line breaks, the bytes 0xC2 and 0xA0
// (lexer.l skips `[\xc2\xa0]+`, meant for UTF-8 no-break space), `// ...` and `/* ... */` comments.
#pragma once

namespace csgeval::parser {

enum class BlankScan {
  kOk,                   // `pos` is at the next token or at the end
  kUnterminatedComment,  // `pos` is at the `/*` of a comment that never ends
};

namespace detail {
BlankScan skip_blanks_and_comments(const char*& pos, const char* end);
}

inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\xC2' || c == '\xA0';
}

// Advances `pos` over blanks and comments. Inline for the common case (no comment in sight).
inline BlankScan skip_blanks(const char*& pos, const char* end) {
  while (pos != end && is_blank(*pos)) ++pos;
  if (pos == end || *pos != '/') return BlankScan::kOk;
  return detail::skip_blanks_and_comments(pos, end);
}

}  // namespace csgeval::parser
