#include "parser/string_literal.hpp"

#include <cstdint>
#include <cstring>

namespace csgeval::parser {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The value of `count` hex digits at `p`, or -1 when there are fewer.
long read_hex(const char* p, const char* end, int count) {
  if (end - p < count) return -1;
  long value = 0;
  for (int i = 0; i < count; ++i) {
    int digit = hex_digit(p[i]);
    if (digit < 0) return -1;
    value = value * 16 + digit;
  }
  return value;
}


// Reads the escape whose backslash is at p[-1]; returns the position after it.
const char* read_escape(const char* p, const char* end, std::string& out) {
  if (p == end) return p;  // the backslash is dropped; the caller reports the missing '"'
  switch (*p) {
    case 'n': out += '\n'; return p + 1;
    case 't': out += '\t'; return p + 1;
    case 'r': out += '\r'; return p + 1;
    case '\\': out += '\\'; return p + 1;
    case '"': out += '"'; return p + 1;
    case 'x':
      // Only \x00..\x7F: the lexer's rule is \\x[0-7]{H}.
      if (end - p >= 3 && p[1] >= '0' && p[1] <= '7' && hex_digit(p[2]) >= 0) {
        long byte = read_hex(p + 1, end, 2);
        out += byte == 0 ? ' ' : char(byte);
        return p + 3;
      }
      break;
    case 'u':
      if (long c = read_hex(p + 1, end, 4); c >= 0) {
        append_code_point(out, c);
        return p + 5;
      }
      break;
    case 'U':
      if (long c = read_hex(p + 1, end, 6); c >= 0) {
        append_code_point(out, c);
        return p + 7;
      }
      break;
  }
  // No rule matches: flex's default rule echoes the backslash and lexing resumes after it.
  return p;
}

bool is_plain(char c) { return c != '"' && c != '\\' && c != '\n' && c != '\r' && c != '\0'; }

}  // namespace

void append_code_point(std::string& out, long c) {
  bool valid = c > 0 && c < 0x110000 && (c & 0xFFFFF800) != 0xD800;
  if (!valid) {
    out += ' ';
  } else if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6));
    out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18));
    out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  }
}

StringScan scan_string(const char*& pos, const char* end, std::string& out) {
  if (pos == end || *pos != '"') return StringScan::kNotAString;
  out.clear();
  const char* p = pos + 1;
  while (true) {
    const char* run = p;
    while (p != end && is_plain(*p)) ++p;
    out.append(run, p);
    if (p == end) {
      pos = p;
      return StringScan::kUnterminated;
    }
    switch (*p++) {
      case '"': pos = p; return StringScan::kOk;
      case '\\': p = read_escape(p, end, out); break;
      case '\0': pos = p - 1; return StringScan::kNulByte;
      default: break;  // '\n' or '\r': OpenSCAD counts the line and drops the byte
    }
  }
}

void append_quoted(std::string& out, std::string_view text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  out += '"';
  for (char c : text) {
    auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (byte < 0x20 || byte == 0x7F) {
          out += "\\x";
          out += kHex[byte >> 4];
          out += kHex[byte & 0xF];
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

}  // namespace csgeval::parser
