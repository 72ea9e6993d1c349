// OpenSCAD's number tokens (lexer.l: `{D}+{E}? | {D}*\.{D}+{E}? | {D}+\.{D}*{E}?`), read to the
// double OpenSCAD gets (boost::lexical_cast, i.e. correctly rounded strtod), and written back in the
// shortest text that reads to the same double.
#pragma once

#include <string>
#include <string_view>

namespace csgeval::parser {

// Scans one unsigned number token at `pos`. On success advances `pos` past it, stores the value
// (overflow is inf, underflow 0) and returns true; otherwise leaves `pos` and returns false.
bool scan_number(const char*& pos, const char* end, double& value);

// True when the whole of `text` is one number token (such a word is a number, not an identifier).
bool is_number_token(std::string_view text);

// Appends the shortest text reading back to exactly `value`: "12", "0.5", "1e+06", "-0", "inf",
// "-inf", "nan", "-nan" (a sign on NaN, as OpenSCAD writes it).
void append_number(std::string& out, double value);

}  // namespace csgeval::parser
