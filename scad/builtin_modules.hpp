// The builtin modules and functions, by name (builtin.cc's registry).
#pragma once

#include <optional>
#include <string>

#include "scad/interpreter.hpp"

namespace csgeval::scad {

using ModuleHandler = std::optional<Node> (*)(Interpreter&, const Instantiation&, Context* call);
using FunctionHandler = Value (*)(Interpreter&, Context* call);

// Null when there is no builtin of that name.
ModuleHandler find_builtin_module(const std::string& name);
FunctionHandler find_builtin_function(const std::string& name);

// What replaces a deprecated builtin module ("linear_extrude()" for dxf_linear_extrude), or null.
const char* deprecated_module_replacement(const std::string& name);

// The registries of each file of builtins, merged by find_builtin_*.
struct ModuleEntry {
  const char* name;
  ModuleHandler handler;
};
struct FunctionEntry {
  const char* name;
  FunctionHandler handler;
};
extern const ModuleEntry kControlModules[];
extern const ModuleEntry kPrimitiveModules[];
extern const ModuleEntry kTransformModules[];
extern const ModuleEntry kOperationModules[];
extern const ModuleEntry kExtrusionModules[];
extern const ModuleEntry kFileModules[];
extern const FunctionEntry kMathFunctions[];
extern const FunctionEntry kListFunctions[];
extern const FunctionEntry kTypeFunctions[];
extern const FunctionEntry kDxfFunctions[];

}  // namespace csgeval::scad
