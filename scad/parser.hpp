// Parsing OpenSCAD 2021.01 source text into a FileModule (parser.y's grammar, by recursive
// descent). Accepts exactly what the bison grammar accepts; a syntax error is reported at the
// token where bison reports it, with its message: "Parser error: syntax error in file F, line N"
// (N counted as flex's yylineno counts), and parsing stops there.
//
// Parse-time behaviour kept from OpenSCAD: assignments are hoisted within their scope (the first
// place, the last value, with the "was assigned on line N but was overwritten" warnings);
// `include <...>` is textual (scad/lexer.hpp); `use <...>` records the library; the text after the
// end-of-text mark \x03 (the -D assignments) overrides without warnings.
#pragma once

#include <memory>
#include <string>

#include "scad/lexer.hpp"
#include "scad/messages.hpp"
#include "scad/syntax.hpp"

namespace csgeval::scad {

class Session;

// Parses `text` (the file's contents with "\n\x03\n" and the -D assignments appended, as OpenSCAD
// does) of the file `path` (absolute). Returns null after a syntax error (already logged).
// `main_path` is the main file's absolute path (the reassignment warnings compare with it).
std::unique_ptr<FileModule> parse_program(Session& session, const std::string& path, std::string text,
                                          const std::string& main_path);

}  // namespace csgeval::scad
