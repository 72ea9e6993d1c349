// Numbers in text formats: the shortest decimal that reads back to the same double (OpenSCAD
// writes 6 significant digits, which can merge vertices and break a valid solid; csgeval keeps
// every bit). Locale-independent; -0 is written as 0.
#pragma once

#include <charconv>
#include <ostream>
#include <string_view>

namespace csgeval::io {

struct NumberText {
  explicit NumberText(double v) {
    if (v == 0) v = 0;
    length = size_t(std::to_chars(buf, buf + sizeof buf, v).ptr - buf);
  }
  explicit NumberText(float v) {  // the shortest decimal that reads back to the same float
    if (v == 0) v = 0;
    length = size_t(std::to_chars(buf, buf + sizeof buf, v).ptr - buf);
  }
  std::string_view view() const { return {buf, length}; }
  char buf[32];
  size_t length;
};

inline std::ostream& operator<<(std::ostream& out, const NumberText& n) { return out.write(n.buf, std::streamsize(n.length)); }

}  // namespace csgeval::io
