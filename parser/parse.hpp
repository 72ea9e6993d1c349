// Reading and writing OpenSCAD `.csg` text: the flat tree `openscad -o model.csg model.scad` writes.
//
// The grammar is OpenSCAD 2021.01's (src/parser.y, src/lexer.l) restricted to what a `.csg` file
// contains: statements `name(args);`, `name(args) { ... }`, `name(args) child;`, bare `{ ... }`
// blocks (their statements belong to the enclosing scope, as in OpenSCAD) and lone `;`; modifiers
// `! # % *`; arguments whose values are literals (numbers, `inf`, `nan`, strings, `true`, `false`,
// `undef`, vectors, ranges), with unary `+`/`-` on numbers. Node names are not checked.
//
// Where OpenSCAD 2021.01 behaves oddly, this parser follows it, except where noted:
//  - a raw newline or carriage return inside a string is dropped; an unknown escape drops its `\`;
//    `\x00`, `\u0000` and invalid code points become a space;
//  - the bytes 0xC2 and 0xA0 (UTF-8 no-break space) are blanks;
//  - `inf` and `nan` (what OpenSCAD's export writes for those values) are numbers here; OpenSCAD
//    would read them as unknown variables (undef);
//  - a number that overflows a double (`1e999`) is inf; OpenSCAD 2021.01 silently drops the token;
//  - a NUL byte anywhere is an error (OpenSCAD silently stops reading at it).
//
// Locations: a node's is the first byte of its name (after any modifiers), an argument's is the
// first byte of its name, or of its value when positional. Lines count '\n'; columns count bytes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "parser/ast.hpp"
#include "base/diagnostics.hpp"

namespace csgeval::parser {

// Deeper nesting is an error, not a stack overflow: the limits keep every recursive consumer of an
// Ast (destructor, comparisons, engine/compile) within a small, known stack depth. The deepest
// ThingiCSG model nests 527 statements and 3 vectors; OpenSCAD's own parser stops near 10 000.
inline constexpr std::size_t kMaxStatementDepth = 10'000;
inline constexpr std::size_t kMaxVectorDepth = 1'000;

// Throws csgeval::Error whose what() is "file:line:col: <what was expected>[, found <what>]".
// An empty text (or one with only blanks and comments) is a valid, empty program, as in OpenSCAD.
Ast parse(std::string_view text, const std::string& file_name);

// Reads and parses a file; csgeval::Error naming the file when it cannot be read.
Ast parse_file(const std::string& path);

// Canonical `.csg` text in OpenSCAD's layout (tab indentation, `name(args) {` ... `}`, `name(args);`),
// with numbers written in the shortest form that reads back to the same double, so
// parse(to_csg(a)) == a except for locations. Throws csgeval::Error for an Ast no text can express:
// a name that is not an identifier, a string holding a NUL byte, or nesting beyond the limits above.
std::string to_csg(const Ast& ast);

}  // namespace csgeval::parser
