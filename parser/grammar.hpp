// The Spirit X3 grammar of one call: `modifiers name ( arguments )`, with every value an argument
// can hold. Statement structure (`;`, `{ }`, nesting) is read by parse.cpp's loop, so nesting depth
// never turns into recursion depth.
#pragma once

#include "parser/ast.hpp"
#include "parser/parse_state.hpp"

namespace csgeval::parser {

// Skips blanks and comments (blanks.hpp); throws SyntaxError for a comment that never ends.
void skip_blanks_or_throw(const char*& p, const char* end);

// True when a call can start with this byte (a modifier or an identifier character).
bool starts_call(char c);

// Reads a call at `pos` (blanks already skipped) into `node`, then skips the blanks after it.
// Throws SyntaxError when the text there is not a complete call.
void parse_call(const char*& pos, const char* end, ParseState& state, Node& node);

}  // namespace csgeval::parser
