// Function calls (expr.cc: FunctionCall::evaluate, evaluate_function with its tail calls,
// prepareTailCallContext, evaluate_assert; modcontext.cc: where a named function is found).
#include <memory>
#include <string>
#include <vector>

#include "scad/builtin_names.hpp"
#include "scad/expression_text.hpp"
#include "scad/interpreter.hpp"

namespace csgeval::scad {

namespace {

// The recursion estimate's cost of one call (see Interpreter::stack_exhausted).
constexpr uint32_t kFunctionCallCost = kStackCostCall;

const FunctionDefinition* find_function(const Scope* scope, Symbol name) {
  if (!scope) return nullptr;
  auto it = scope->functions.find(name);
  return it == scope->functions.end() ? nullptr : it->second;
}

// prepareTailCallContext: the next call's parameters into `next`. Which arguments go where, and
// the defaults of those not given, are worked out at the call's first tail call and kept (OpenSCAD
// keeps them in the call's syntax node).
void prepare_tail_call(Interpreter& in, const CallExpr& call, Context* local, Context* next,
                       const AssignmentList& parameters) {
  Interpreter::TailCall& cache = in.tail_calls[&call];
  if (cache.resolved.empty() && !call.arguments.empty()) {
    Interpreter::Scoped eval(in, ContextKind::kEval, local);
    eval->arguments = &call.arguments;
    eval->location = call.location;
    cache.resolved = in.resolve_arguments(*eval.get(), parameters, nullptr, false);
  }
  if (cache.defaults.empty() && !parameters.empty()) {
    for (const Assignment& p : parameters) {
      bool given = false;
      for (const auto& r : cache.resolved) given |= r.first == p.name;
      if (!given) cache.defaults.emplace_back(p.name, p.expr ? in.evaluate(*p.expr, local) : Value());
    }
  }
  std::vector<std::pair<Symbol, Value>> values = cache.defaults;
  for (const auto& [name, expr] : cache.resolved) values.emplace_back(name, in.evaluate(*expr, local));
  for (auto& [name, value] : values) in.set(next, name, std::move(value));
  // apply_config_variables: the $-variables of `local` and its parents up to `next`, outermost first.
  std::vector<Context*> chain;
  for (Context* k = local; k && k != next; k = k->parent.get()) chain.push_back(k);
  for (std::size_t i = chain.size(); i-- > 0;)
    for (const auto& [name, value] : chain[i]->config.items()) next->config.set(name, value);
}

}  // namespace

Value Interpreter::call(const CallExpr& e, Context* c) {
  const std::string& name = e.display_name;
  if (stack_exhausted()) {
    message(MessageGroup::kError, e.location, c, "Recursion detected calling function '" + name + "'");
    throw EvaluationError{};
  }
  Frame frame(*this, kFunctionCallCost);
  try {
    const Value callee = e.callee_is_name ? lookup(c, e.name, true, e.location).plain() : evaluate(*e.callee, c);
    Scoped call(*this, ContextKind::kEval, c);
    call->arguments = &e.arguments;
    call->location = e.location;
    if (callee.is_function()) {
      if (!name.empty() && name[0] == '$') {
        warn(e.location, c, "Can't call function on dynamically scoped variable");
        return Value();
      }
      const FunctionObject& f = callee.function();
      return evaluate_function(name, f.body, *f.parameters, f.context, call.get(), e.location);
    }
    if (e.callee_is_name) return call_named_function(c, e.name, call.get());
    warn(e.location, c, std::string("Can't call function on ") + callee.type_name());
    return Value();
  } catch (EvaluationError& error) {
    if (error.trace_depth > 0) {
      message(MessageGroup::kTrace, e.location, c, "called by '" + name + "'");
      --error.trace_depth;
    }
    throw;
  }
}

Value Interpreter::call_named_function(Context* c, Symbol name, Context* call) {
  for (Context* k = c; k; k = k->parent.get()) {
    if (k->kind == ContextKind::kModule || k->kind == ContextKind::kFile) {
      if (const FunctionDefinition* f = find_function(k->definitions, name))
        return evaluate_function(symbols().name(name), f->body.get(), f->parameters, ContextRef(k), call, f->location);
      if (k->kind != ContextKind::kFile) continue;
      for (const std::string& path : k->file->used_libraries) {
        const FileModule* library = used_library(path);
        const FunctionDefinition* f = library ? find_function(&library->scope, name) : nullptr;
        if (!f) continue;
        const ContextRef file = library_context(*library);
        OnStack on(*this, file.get());
        return evaluate_function(symbols().name(name), f->body.get(), f->parameters, file, call, f->location);
      }
    } else if (k->kind == ContextKind::kBuiltin) {
      bool found = false;
      Value v = call_builtin(name, call, found);
      if (found) return v;
    }
  }
  warn(call->location, builtin_root.get(), "Ignoring unknown function '" + symbols().name(name) + "'");
  return Value();
}

Value Interpreter::evaluate_function(const std::string& name, const Expression* body, const AssignmentList& parameters,
                                     const ContextRef& closure, Context* call, Location where) {
  if (!body) return Value();
  Scoped next(*this, ContextKind::kPlain, closure.get());
  set_variables(next.get(), call, parameters);
  unsigned counter = 0;
  while (true) {
    std::vector<std::unique_ptr<Scoped>> locals;
    locals.push_back(std::make_unique<Scoped>(*this, ContextKind::kPlain, next.get()));
    Context* local = locals.back()->get();
    const Expression* sub = body;
    bool tail_call = false;
    while (!tail_call) {
      if (!sub) return Value();
      switch (sub->kind) {
        case ExprKind::kTernary: {
          const auto& t = as<TernaryExpr>(*sub);
          sub = evaluate(*t.condition, local).truthy() ? t.if_true.get() : t.if_false.get();
          break;
        }
        case ExprKind::kAssert: sub = assert_step(as<WithArgumentsExpr>(*sub), local); break;
        case ExprKind::kEcho: sub = echo_step(as<WithArgumentsExpr>(*sub), local); break;
        case ExprKind::kLet: {
          const auto& l = as<WithArgumentsExpr>(*sub);
          locals.push_back(std::make_unique<Scoped>(*this, ContextKind::kPlain, local));
          local = locals.back()->get();
          assign_sequentially(l.arguments, local, l.location);
          sub = l.body.get();
          break;
        }
        case ExprKind::kCall:
          if (as<CallExpr>(*sub).display_name == name) {
            prepare_tail_call(*this, as<CallExpr>(*sub), local, next.get(), parameters);
            tail_call = true;
            break;
          }
          return evaluate(*sub, local);
        default: return evaluate(*sub, local);
      }
    }
    while (!locals.empty()) locals.pop_back();
    if (counter++ == 1000000) {
      message(MessageGroup::kError, where, closure.get(), "Recursion detected calling function '" + name + "'");
      throw EvaluationError{};
    }
  }
}

// evaluate_assert: assert(condition, message).
void Interpreter::check_assertion(Context* c, Context* call) {
  Scoped inner(*this, ContextKind::kPlain, c);
  const Resolved resolved = resolve_arguments(*call, names().assert_parameters, nullptr, false);
  const Expression* condition_expr = nullptr;
  for (const Assignment& p : names().assert_parameters)
    for (const auto& [name, expr] : resolved)
      if (name == p.name) {
        if (name == names().condition) condition_expr = expr;
        set(inner.get(), name, evaluate(*expr, call));
      }
  const Value& condition = lookup(inner.get(), names().condition, false, call->location);
  if (condition.truthy()) return;
  const Value& text = lookup(inner.get(), names().message, true, call->location);
  const std::string what = condition_expr ? " '" + print_expression(symbols(), *condition_expr) + "'" : "";
  message(MessageGroup::kError, call->location, c,
          "Assertion" + what + " failed" + (text.is_undef() ? "" : ": " + text.to_echo_string()));
  throw EvaluationError{};
}

}  // namespace csgeval::scad
