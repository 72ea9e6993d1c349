#include "parser/blanks.hpp"

#include <cstring>

namespace csgeval::parser::detail {

BlankScan skip_blanks_and_comments(const char*& pos, const char* end) {
  const char* p = pos;
  while (true) {
    while (p != end && is_blank(*p)) ++p;
    if (end - p < 2 || p[0] != '/') break;
    if (p[1] == '/') {
      const void* newline = std::memchr(p + 2, '\n', end - (p + 2));
      p = newline ? static_cast<const char*>(newline) + 1 : end;
    } else if (p[1] == '*') {
      const char* q = p + 2;
      while (true) {
        const void* star = std::memchr(q, '*', end - q);
        if (!star) {
          pos = p;
          return BlankScan::kUnterminatedComment;
        }
        q = static_cast<const char*>(star) + 1;
        if (q != end && *q == '/') break;
      }
      p = q + 1;
    } else {
      break;
    }
  }
  pos = p;
  return BlankScan::kOk;
}

}  // namespace csgeval::parser::detail
