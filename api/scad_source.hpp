// The one place where the public API turns a .scad model into the engine's Ast: csgeval's own
// interpreter (scad/, Options::Frontend::kNative) or openscad's conversion
// (frontend/openscad_conversion.hpp, kOpenscad).
#pragma once

#include <string>

#include "base/diagnostics.hpp"
#include "csgeval/csgeval.hpp"
#include "parser/ast.hpp"

namespace csgeval::api {

struct ScadInput {
  std::string file;  // the model's file, or "" for `text`
  std::string text;
  std::string name;  // how messages name it (for `text`: where its relative files are found)
};

// The model's messages go to `warnings`. Throws csgeval::Error (with Options::strict at the
// first warning).
parser::Ast scad_to_ast(const ScadInput& input, const Options& options, Warnings& warnings);

}  // namespace csgeval::api
