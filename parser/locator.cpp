#include "parser/locator.hpp"

#include <string.h>  // memchr, memrchr (a GNU extension)

namespace csgeval::parser {
namespace {

uint32_t column(const char* line_start, const char* p) { return uint32_t(p - line_start) + 1; }

}  // namespace

SourceLocation Locator::locate(const char* p) {
  if (p < line_start_) {
    // Rare (a query behind the line of the previous one): count back to it.
    while (line_start_ > begin_ && p < line_start_) {
      --line_;
      line_start_ = static_cast<const char*>(::memrchr(begin_, '\n', line_start_ - 1 - begin_));
      line_start_ = line_start_ ? line_start_ + 1 : begin_;
    }
    last_ = p;
    return {line_, column(line_start_, p)};
  }
  const char* q = last_ > p ? p : last_;
  if (q < line_start_) q = line_start_;
  while (const void* newline = ::memchr(q, '\n', p - q)) {
    ++line_;
    q = static_cast<const char*>(newline) + 1;
    line_start_ = q;
  }
  last_ = p;
  return {line_, column(line_start_, p)};
}

}  // namespace csgeval::parser
