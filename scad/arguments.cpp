// Calls' arguments (evalcontext.cc: resolveArguments, getArgValue, assignTo; context.cc:
// setVariables).
//
// OpenSCAD collects a call's arguments in a std::unordered_map<std::string, ...> and evaluates
// them in its iteration order, which shows when they warn, echo or read $-variables the call sets.
// That order is libstdc++'s, a function of the names and their insertion order only: it is
// computed with the same container, once per list of names.
#include <functional>
#include <string>
#include <unordered_map>

#include "scad/interpreter.hpp"

namespace csgeval::scad {

namespace {

// The order std::unordered_map<std::string, T> iterates keys inserted in this order.
std::vector<uint32_t> unordered_map_order(const std::vector<std::string>& keys) {
  std::unordered_map<std::string, uint32_t> map;
  for (uint32_t i = 0; i < keys.size(); ++i) map.emplace(keys[i], i);
  std::vector<uint32_t> order;
  for (const auto& [key, index] : map) order.push_back(index);
  return order;
}

bool declares(const AssignmentList* list, Symbol name) {
  if (list)
    for (const Assignment& a : *list)
      if (a.name == name) return true;
  return false;
}

}  // namespace

Interpreter::Resolved Interpreter::resolve_arguments(const Context& call, const AssignmentList& parameters,
                                                     const AssignmentList* optional, bool silent) {
  // Keyed by the names in insertion order, which alone decide the order.
  static thread_local std::unordered_map<std::string, std::vector<uint32_t>> orders;
  Resolved inserted;  // distinct names, in first-insertion order, with the last expression given
  auto put = [&](Symbol name, const Expression* e) {
    for (auto& [n, expr] : inserted)
      if (n == name) {
        expr = e;
        return;
      }
    inserted.emplace_back(name, e);
  };
  std::size_t positional = 0;
  bool warned_too_many = false;
  if (call.arguments) {
    for (const Assignment& a : *call.arguments) {
      if (a.name != kNoSymbol) {
        const std::string& name = symbols().name(a.name);
        if (name[0] != '$' && !silent && !declares(&parameters, a.name) && !declares(optional, a.name))
          warn(call.location, &call, "variable " + name + " not specified as parameter");
        bool seen = false;
        for (const auto& r : inserted) seen |= r.first == a.name;
        if (seen) warn(call.location, &call, "argument " + name + " supplied more than once");
        put(a.name, a.expr.get());
      } else if (positional < parameters.size()) {
        put(parameters[positional++].name, a.expr.get());
      } else if (!silent && !warned_too_many) {
        warn(call.location, &call, "Too many unnamed arguments supplied");
        warned_too_many = true;
      }
    }
  }
  if (inserted.size() < 2) return inserted;
  std::string key;
  for (const auto& r : inserted) {
    key += symbols().name(r.first);
    key += '\0';
  }
  auto [it, fresh] = orders.try_emplace(std::move(key));
  if (fresh) {
    std::vector<std::string> keys;
    for (const auto& r : inserted) keys.push_back(symbols().name(r.first));
    it->second = unordered_map_order(keys);
  }
  Resolved ordered;
  ordered.reserve(inserted.size());
  for (uint32_t i : it->second) ordered.push_back(inserted[i]);
  return ordered;
}

void Interpreter::set_variables(Context* c, Context* call, const AssignmentList& parameters,
                                const AssignmentList* optional, bool user_module) {
  for (const Assignment& p : parameters)
    set(c, p.name, p.expr ? evaluate(*p.expr, c->parent.get()) : Value());
  if (!call) return;
  // Context::setVariables: a user module's unknown arguments are silent without
  // OpenSCAD::parameterCheck (--check-parameters=false).
  const bool silent = user_module && !session.options.parameter_check;
  for (const auto& [name, expr] : resolve_arguments(*call, parameters, optional, silent))
    set(c, name, evaluate(*expr, call));
}

Value Interpreter::argument(Context* call, std::size_t i, Context* in) {
  const Assignment& a = (*call->arguments)[i];
  return a.expr ? evaluate(*a.expr, in ? in : call) : Value();
}

void Interpreter::assign_sequentially(const AssignmentList& list, Context* target, Location where) {
  Scoped eval(*this, ContextKind::kEval, target);
  eval->arguments = &list;
  eval->location = where;
  for (const Assignment& a : list) {
    Value v = a.expr ? evaluate(*a.expr, target) : Value();
    if (a.name == kNoSymbol)
      warn(where, target, "Assignment without variable name " + v.to_echo_string());
    else if (has_local(target, a.name))
      warn(where, target,
           "Ignoring duplicate variable assignment " + symbols().name(a.name) + " = " + v.to_echo_string());
    else
      set(target, a.name, std::move(v));
  }
}

void Interpreter::apply_scope(const Scope& scope, Context* c) {
  for (const Assignment& a : scope.assignments) set(c, a.name, evaluate(*a.expr, c));
}

}  // namespace csgeval::scad
