// The names the builtins use, interned once per session, and the parameter lists of the builtin
// modules (the AssignmentLists OpenSCAD builds in each instantiate()).
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <unordered_map>

#include "scad/symbols.hpp"
#include "scad/syntax.hpp"
#include "scad/value.hpp"

namespace csgeval::scad {

struct BuiltinNames {
  explicit BuiltinNames(Symbols& s) : symbols(s) {
    pi = s.intern("PI");
    fn = s.intern("$fn"), fa = s.intern("$fa"), fs = s.intern("$fs"), t = s.intern("$t");
    preview = s.intern("$preview");
    children = s.intern("$children"), parent_modules = s.intern("$parent_modules");
    condition = s.intern("condition"), message = s.intern("message");
    assert_parameters = list({"condition", "message"});
  }

  // A builtin's parameters without defaults, e.g. list({"size", "center"}).
  AssignmentList list(std::initializer_list<const char*> names) {
    AssignmentList out;
    for (const char* n : names) out.push_back(Assignment{symbols.intern(n), nullptr, Location{}});
    return out;
  }
  // The parameter lists of builtin `module` (and its optional, not positional ones).
  const AssignmentList& parameters(const std::string& module, std::initializer_list<const char*> names) {
    auto [it, fresh] = parameter_lists.try_emplace(module);
    if (fresh) it->second = list(names);
    return it->second;
  }
  Symbol get(std::string_view name) const { return symbols.find(name); }

  Symbols& symbols;
  Symbol pi, fn, fa, fs, t, preview, children, parent_modules, condition, message;
  Value pi_value{3.14159265358979323846};
  AssignmentList assert_parameters;
  std::unordered_map<std::string, AssignmentList> parameter_lists;
};

}  // namespace csgeval::scad
