// OpenSCAD's string literals (lexer.l, cond_string): `"..."` with the escapes \n \t \r \\ \"
// \xHH (HH ≤ 7F) \uHHHH \UHHHHHH, read exactly as OpenSCAD 2021.01 reads them, and written back so
// that they read to the same bytes.
#pragma once

#include <string>
#include <string_view>

namespace csgeval::parser {

enum class StringScan {
  kNotAString,    // `pos` is not at a '"'
  kOk,            // `pos` is past the closing '"'
  kUnterminated,  // end of text before the closing '"'; `pos` is at the end
  kNulByte,       // a NUL byte inside the string; `pos` is at it
};

// Reads the literal starting at `pos` into `out` (replacing its contents). OpenSCAD's quirks are
// kept: a raw '\n' or '\r' is dropped, an unknown escape drops its backslash, `\x00`, `\u0000` and
// code points that are not Unicode scalar values become a space.
StringScan scan_string(const char*& pos, const char* end, std::string& out);

// glib's g_unichar_to_utf8 after g_unichar_validate, as OpenSCAD's to_utf8(): a Unicode scalar
// value other than 0 becomes its UTF-8 bytes, anything else a space.
void append_code_point(std::string& out, long c);

// Appends `"text"` with \\ \" \n \r \t escaped and other control bytes as \xHH; bytes from 0x80 up
// are copied as they are (OpenSCAD copies them, valid UTF-8 or not).
// Precondition: no NUL byte in `text` (no literal can produce one).
void append_quoted(std::string& out, std::string_view text);

}  // namespace csgeval::parser
