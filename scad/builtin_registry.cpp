// The builtins by name (builtin.cc: Builtins::initialize), and their calls from the builtin
// context (builtincontext.cc).
#include <string>
#include <unordered_map>

#include "scad/builtin_modules.hpp"

namespace csgeval::scad {

namespace {

template <class Entry, class Handler>
std::unordered_map<std::string, Handler> merge(std::initializer_list<const Entry*> tables) {
  std::unordered_map<std::string, Handler> all;
  for (const Entry* table : tables)
    for (const Entry* e = table; e->name; ++e) all.emplace(e->name, e->handler);
  return all;
}

const std::unordered_map<std::string, ModuleHandler>& modules() {
  static const auto all = merge<ModuleEntry, ModuleHandler>(
      {kControlModules, kPrimitiveModules, kTransformModules, kOperationModules, kExtrusionModules, kFileModules});
  return all;
}

const std::unordered_map<std::string, FunctionHandler>& functions() {
  static const auto all = merge<FunctionEntry, FunctionHandler>({kMathFunctions, kListFunctions, kTypeFunctions, kDxfFunctions});
  return all;
}

}  // namespace

ModuleHandler find_builtin_module(const std::string& name) {
  auto it = modules().find(name);
  return it == modules().end() ? nullptr : it->second;
}

FunctionHandler find_builtin_function(const std::string& name) {
  auto it = functions().find(name);
  return it == functions().end() ? nullptr : it->second;
}

const char* deprecated_module_replacement(const std::string& name) {
  if (name == "dxf_linear_extrude") return "linear_extrude()";
  if (name == "dxf_rotate_extrude") return "rotate_extrude()";
  if (name == "import_stl" || name == "import_dxf" || name == "import_off") return "import()";
  if (name == "assign") return "a regular assignment";
  return nullptr;
}

std::optional<Node> Interpreter::instantiate_builtin(const Instantiation& inst, Context* call) {
  const std::string& name = symbols().name(inst.name);
  const ModuleHandler handler = find_builtin_module(name);
  if (!handler) {
    warn(call->location, builtin_root.get(), "Ignoring unknown module '" + name + "'");
    return std::nullopt;
  }
  if (const char* instead = deprecated_module_replacement(name))
    message(MessageGroup::kDeprecated, call->location, builtin_root.get(),
            "The " + name + "() module will be removed in future releases. Use " + instead + " instead.");
  const Frame frame(*this, kStackCostBuiltinModule);
  return handler(*this, inst, call);
}

Value Interpreter::call_builtin(Symbol name, Context* call, bool& found) {
  // By symbol, once the name has been looked up.
  if (name >= builtin_functions_.size()) builtin_functions_.resize(name + 1, nullptr), builtin_known_.resize(name + 1, 0);
  if (!builtin_known_[name]) {
    builtin_functions_[name] = find_builtin_function(symbols().name(name));
    builtin_known_[name] = 1;
  }
  const FunctionHandler handler = builtin_functions_[name];
  found = handler != nullptr;
  return found ? handler(*this, call) : Value();
}

}  // namespace csgeval::scad
