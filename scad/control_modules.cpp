// The control modules (control.cc): children, child, echo, assert, let, assign, for,
// intersection_for, if.
#include <cmath>
#include <string>

#include "scad/builtin_modules.hpp"
#include "scad/echo_format.hpp"
#include "scad/interpreter.hpp"
#include "scad/utf8.hpp"

namespace csgeval::scad {

namespace {

using Scoped = Interpreter::Scoped;

Node group(const Instantiation& inst, const char* name = "group") { return Node{name, {}, {}, &inst}; }

// static_cast<int>(trunc(d)) as x86-64 code computes it (out of range: INT_MIN).
int to_int(double d) {
  const double t = std::trunc(d);
  return (t >= -2147483648.0 && t <= 2147483647.0) ? int(t) : int(0x80000000u);
}

// getLastModuleCtx: the call of the innermost user module around `call` (none in a file).
Context* last_module_call(Context* call) {
  for (Context* k = call; k->parent; k = k->parent.get()) {
    Context* p = k->parent.get();
    if (p->kind == ContextKind::kModule || p->kind == ContextKind::kFile) return p->call.get();
  }
  return nullptr;
}

std::size_t child_count(const Context* module_call) {
  return module_call->children ? module_call->children->children.size() : 0;
}

std::optional<Node> child_at(Interpreter& in, int n, Context* module_call) {
  if (n < 0) {
    in.warn(Location{}, nullptr, "Negative children index (" + std::to_string(n) + ") not allowed");
    return std::nullopt;
  }
  if (std::size_t(n) >= child_count(module_call)) {
    in.warn(Location{}, nullptr,
            "Children index (" + std::to_string(n) + ") out of bounds (" + std::to_string(child_count(module_call)) +
                " children)");
    return std::nullopt;
  }
  return in.instantiate(*module_call->children->children[std::size_t(n)], module_call);
}

std::optional<Node> child_by_value(Interpreter& in, const Value& v, Context* module_call) {
  if (!v.is_number()) {
    in.warn(Location{}, nullptr,
            "Bad parameter type (" + v.to_string() + ") for children, only accept: empty, number, vector, range.");
    return std::nullopt;
  }
  return child_at(in, to_int(v.number()), module_call);
}

std::optional<Node> children(Interpreter& in, const Instantiation& inst, Context* call) {
  Context* module_call = last_module_call(call);
  if (!module_call) return std::nullopt;
  Node node = group(inst);
  auto add = [&](std::optional<Node> child) {
    if (child) node.children.push_back(std::move(*child));
  };
  if (in.argument_count(call) == 0) {
    for (std::size_t n = 0; n < child_count(module_call); ++n)
      add(in.instantiate(*module_call->children->children[n], module_call));
    return node;
  }
  const Value v = in.argument(call, 0);
  if (v.is_number()) return child_by_value(in, v, module_call);
  if (v.is_vector()) {
    for (const Value& item : v.vector()) add(child_by_value(in, item, module_call));
    return node;
  }
  if (v.is_range()) {
    const RangeObject& r = v.range();
    const uint32_t steps = r.count();
    if (steps >= kMaxModuleRangeSteps) {
      in.warn(call->location, in.builtin_root.get(),
              "Bad range parameter for children: too many elements (" + std::to_string(steps) + ")");
      return std::nullopt;
    }
    for (uint32_t i = 0; i < steps; ++i) add(child_at(in, to_int(r.at(i)), module_call));
    return node;
  }
  in.warn(call->location, in.builtin_root.get(),
          "Bad parameter type (" + v.to_echo_string() + ") for children, only accept: empty, number, vector, range");
  return std::nullopt;
}

std::optional<Node> child(Interpreter& in, const Instantiation&, Context* call) {
  in.message(MessageGroup::kDeprecated, Location{}, nullptr, "child() will be removed in future releases. Use children() instead.");
  int n = 0;
  if (in.argument_count(call) > 0) {
    double v;
    if (in.argument(call, 0).get_number(v)) {
      n = to_int(v);
      if (n < 0) {
        in.warn(call->location, in.builtin_root.get(), "Negative child index (" + std::to_string(n) + ") not allowed");
        return std::nullopt;
      }
    }
  }
  Context* module_call = last_module_call(call);
  if (!module_call) return std::nullopt;
  if (std::size_t(n) < child_count(module_call))
    return in.instantiate(*module_call->children->children[std::size_t(n)], module_call);
  in.warn(call->location, in.builtin_root.get(),
          "Child index (" + std::to_string(n) + ") out of bounds (" + std::to_string(child_count(module_call)) +
              " children)");
  return std::nullopt;
}

std::optional<Node> echo(Interpreter& in, const Instantiation& inst, Context* call) {
  std::string text;
  for (std::size_t i = 0; i < in.argument_count(call); ++i) {
    if (i > 0) text += ", ";
    if (in.argument_name(call, i) != kNoSymbol) text += in.symbols().name(in.argument_name(call, i)) + " = ";
    text += in.argument(call, i).to_echo_string();
  }
  // The text is the message's format string here: a '%' and a digit start a directive.
  in.message(MessageGroup::kEcho, Location{}, nullptr, format_without_arguments(text));
  Node node = group(inst);
  Scoped c(in, ContextKind::kPlain, call);
  in.apply_scope(inst.scope, c.get());
  node.children = in.instantiate_children(inst.scope, c.get());
  if (node.children.empty()) return std::nullopt;
  return node;
}

std::optional<Node> assert_module(Interpreter& in, const Instantiation& inst, Context* call) {
  Node node = group(inst);
  Scoped c(in, ContextKind::kPlain, call);
  in.check_assertion(c.get(), call);
  in.apply_scope(inst.scope, c.get());
  node.children = in.instantiate_children(inst.scope, c.get());
  if (node.children.empty()) return std::nullopt;
  return node;
}

std::optional<Node> let(Interpreter& in, const Instantiation& inst, Context* call) {
  Node node = group(inst);
  Scoped c(in, ContextKind::kPlain, call);
  in.assign_sequentially(inst.arguments, c.get(), call->location);
  in.apply_scope(inst.scope, c.get());
  node.children = in.instantiate_children(inst.scope, c.get());
  return node;
}

std::optional<Node> assign(Interpreter& in, const Instantiation& inst, Context* call) {
  Node node = group(inst);
  Scoped c(in, ContextKind::kPlain, call);
  for (std::size_t i = 0; i < in.argument_count(call); ++i)
    if (in.argument_name(call, i) != kNoSymbol) in.set(c.get(), in.argument_name(call, i), in.argument(call, i));
  in.apply_scope(inst.scope, c.get());
  node.children = in.instantiate_children(inst.scope, c.get());
  return node;
}

// ControlModule::for_eval: one nesting level per loop variable, the body evaluated innermost.
void for_eval(Interpreter& in, Node& node, const Instantiation& inst, std::size_t level, Context* ctx, Context* call) {
  if (in.argument_count(call) > level) {
    const Symbol name = in.argument_name(call, level);
    const Value values = in.argument(call, level, ctx);
    Scoped c(in, ContextKind::kPlain, ctx);
    auto next = [&](Value v) {
      in.set(c.get(), name, std::move(v));
      for_eval(in, node, inst, level + 1, c.get(), call);
    };
    if (values.is_range()) {
      const RangeObject& r = values.range();
      const uint32_t steps = r.count();
      if (steps >= kMaxModuleRangeSteps) {
        in.warn(inst.location, ctx, "Bad range parameter in for statement: too many elements (" + std::to_string(steps) + ")");
      } else {
        for (uint32_t i = 0; i < steps; ++i) next(r.at(i));
      }
    } else if (values.is_vector()) {
      for (const Value& v : values.vector()) next(v);
    } else if (values.is_string()) {
      const std::string& s = values.string();
      for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = utf8_step((unsigned char)s[i]);
        next(Value(s.substr(i, n)));
        i += n;
      }
    } else if (!values.is_undef()) {
      next(values);
    }
  } else if (level > 0) {
    Scoped c(in, ContextKind::kPlain, ctx);
    for (const Assignment& a : inst.scope.assignments) in.set(c.get(), a.name, in.evaluate(*a.expr, c.get()));
    for (Node& n : in.instantiate_children(inst.scope, c.get())) node.children.push_back(std::move(n));
  }
}

std::optional<Node> for_module(Interpreter& in, const Instantiation& inst, Context* call) {
  Node node = group(inst);
  for_eval(in, node, inst, 0, call, call);
  return node;
}

std::optional<Node> intersection_for(Interpreter& in, const Instantiation& inst, Context* call) {
  Node node = group(inst, "intersection");  // AbstractIntersectionNode::name()
  for_eval(in, node, inst, 0, call, call);
  return node;
}

std::optional<Node> if_module(Interpreter& in, const Instantiation& inst, Context* call) {
  Node node = group(inst);
  if (in.argument_count(call) > 0 && in.argument(call, 0).truthy()) {
    in.apply_scope(inst.scope, call);
    node.children = in.instantiate_children(inst.scope, call);
  } else if (inst.else_scope) {
    in.apply_scope(*inst.else_scope, call);
    node.children = in.instantiate_children(*inst.else_scope, call);
  } else {
    return std::nullopt;
  }
  return node;
}

}  // namespace

extern const ModuleEntry kControlModules[] = {
    {"children", children}, {"child", child},   {"echo", echo},         {"assert", assert_module},
    {"let", let},           {"assign", assign}, {"for", for_module},    {"intersection_for", intersection_for},
    {"if", if_module},      {nullptr, nullptr},
};

}  // namespace csgeval::scad
