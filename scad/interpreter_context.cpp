// Contexts on the dynamic stack and variable lookup (context.cc: lookup_variable, set_variable,
// has_local_variable).
#include "scad/builtin_names.hpp"
#include "scad/interpreter.hpp"

namespace csgeval::scad {

Interpreter::Scoped::Scoped(Interpreter& in, ContextKind kind, Context* parent) : in_(in), ref_(new_context()) {
  ref_->kind = kind;
  if (parent) {
    ref_->parent = ContextRef(parent);
    ref_->document_folder = parent->document_folder;
  }
  in.stack.push_back(ref_.get());
}

Interpreter::Scoped::~Scoped() { in_.stack.pop_back(); }

const Value& Interpreter::lookup(const Context* c, Symbol name, bool silent, Location where) {
  static const Value kUndef;
  if (symbols().is_dynamic(name)) {
    for (std::size_t i = stack.size(); i-- > 0;)
      if (const Value* v = stack[i]->config.find(name)) {
        if (i < dynamic_floor) ++impure_events;
        return *v;
      }
    ++impure_events;
    if (!silent) warn(where, c, "Ignoring unknown variable '" + symbols().name(name) + "'");
    return kUndef;
  }
  for (const Context* k = c; k; k = k->parent.get()) {
    if (!k->parent && k->kind == ContextKind::kBuiltin)
      if (name == names().pi) return names().pi_value;
    if (const Value* v = k->variables.find(name)) return *v;
  }
  if (!silent) warn(where, c, "Ignoring unknown variable '" + symbols().name(name) + "'");
  return kUndef;
}

void Interpreter::set(Context* c, Symbol name, Value v) {
  if (symbols().is_dynamic(name)) c->config.set(name, std::move(v));
  else c->variables.set(name, std::move(v));
}

bool Interpreter::has_local(const Context* c, Symbol name) const {
  if (symbols().is_dynamic(name)) return c->config.find(name) != nullptr;
  if (!c->parent && c->kind == ContextKind::kBuiltin && name == names().pi) return true;
  return c->variables.find(name) != nullptr;
}

void Interpreter::message(MessageGroup group, Location where, const Context* c, const std::string& text) {
  ++impure_events;
  try {
    session.messages.log(group, where, c ? folder(c) : session.main_folder, text);
  } catch (const HardWarning&) {
    throw EvaluationError{};  // OpenSCAD's HardWarningException is an EvaluationException
  }
}

void Interpreter::warn(Location where, const Context* c, const std::string& text) {
  message(MessageGroup::kWarning, where, c, text);
}

}  // namespace csgeval::scad
