// List comprehensions (expr.cc: LcFor, LcForC, LcIf, LcEach, LcLet). OpenSCAD returns an
// "embedded vector" from each element, flattened into the enclosing vector; here each element
// appends its values to the enclosing vector directly, which gives the same vector.
#include <string>

#include "scad/interpreter.hpp"
#include "scad/utf8.hpp"

namespace csgeval::scad {

namespace {

void emit(Interpreter& in, const Expression& body, Context* c, std::vector<Value>& out) {
  if (is_list_comprehension(body.kind)) in.comprehension(body, c, out);
  else out.push_back(in.evaluate(body, c));
}

// The characters of a string, each a string (str_utf8_wrapper's iterator).
template <class F>
void for_each_character(const std::string& s, F&& f) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_step((unsigned char)s[i]);
    f(Value(s.substr(i, n)));
    i += n;
  }
}

bool too_many(Interpreter& in, uint32_t steps, Location where, const Context* c) {
  if (steps < kMaxComprehensionRangeSteps) return false;
  in.warn(where, c, "Bad range parameter in for statement: too many elements (" + std::to_string(steps) + ")");
  return true;
}

// What `each` makes of one value.
void each_value(Interpreter& in, const Value& v, Location where, const Context* c, std::vector<Value>& out) {
  if (v.is_range()) {
    const RangeObject& r = v.range();
    const uint32_t steps = r.count();
    if (too_many(in, steps, where, c)) return;
    for (uint32_t i = 0; i < steps; ++i) out.push_back(r.at(i));
  } else if (v.is_vector()) {
    out.insert(out.end(), v.vector().begin(), v.vector().end());
  } else if (v.is_string()) {
    for_each_character(v.string(), [&](Value ch) { out.push_back(std::move(ch)); });
  } else if (!v.is_undef()) {
    out.push_back(v);
  }
}

void lc_for(Interpreter& in, const LcForExpr& f, Context* c, std::vector<Value>& out) {
  Interpreter::Scoped call(in, ContextKind::kEval, c);  // OpenSCAD's for_context
  call->location = f.location;
  Interpreter::Scoped assign(in, ContextKind::kPlain, c);
  Interpreter::Scoped body(in, ContextKind::kPlain, c);
  const Symbol name = f.variable.name;
  const Value values = f.variable.expr ? in.evaluate(*f.variable.expr, assign.get()) : Value();
  if (values.is_range()) {
    const RangeObject& r = values.range();
    const uint32_t steps = r.count();
    if (too_many(in, steps, f.location, c)) return;
    for (uint32_t i = 0; i < steps; ++i) {
      in.set(body.get(), name, r.at(i));
      emit(in, *f.body, body.get(), out);
    }
  } else if (values.is_vector()) {
    for (const Value& v : values.vector()) {
      in.set(body.get(), name, v);
      emit(in, *f.body, body.get(), out);
    }
  } else if (values.is_string()) {
    for_each_character(values.string(), [&](Value ch) {
      in.set(body.get(), name, std::move(ch));
      emit(in, *f.body, body.get(), out);
    });
  } else if (!values.is_undef()) {
    in.set(body.get(), name, values);
    emit(in, *f.body, body.get(), out);
  }
}

void lc_for_c(Interpreter& in, const LcForCExpr& f, Context* c, std::vector<Value>& out) {
  Interpreter::Scoped loop(in, ContextKind::kPlain, c);
  in.assign_sequentially(f.init, loop.get(), f.location);
  unsigned counter = 0;
  while (in.evaluate(*f.condition, loop.get()).truthy()) {
    emit(in, *f.body, loop.get(), out);
    if (counter++ == 1000000) {
      in.message(MessageGroup::kError, f.location, c, "For loop counter exceeded limit");
      throw EvaluationError{};
    }
    Interpreter::Scoped next(in, ContextKind::kPlain, loop.get());
    in.assign_sequentially(f.update, next.get(), f.location);
    for (const auto& [name, value] : next->variables.items()) loop->variables.set(name, value);
  }
}

}  // namespace

void Interpreter::comprehension(const Expression& e, Context* c, std::vector<Value>& out) {
  switch (e.kind) {
    case ExprKind::kLcFor: return lc_for(*this, as<LcForExpr>(e), c, out);
    case ExprKind::kLcForC: return lc_for_c(*this, as<LcForCExpr>(e), c, out);
    case ExprKind::kLcIf: {
      const auto& i = as<LcIfExpr>(e);
      const Expression* branch = evaluate(*i.condition, c).truthy() ? i.if_true.get() : i.if_false.get();
      if (branch) emit(*this, *branch, c, out);
      return;
    }
    case ExprKind::kLcEach: {
      const Expression& operand = *as<UnaryExpr>(e).operand;
      if (is_list_comprehension(operand.kind)) {
        std::vector<Value> items;
        comprehension(operand, c, items);
        for (const Value& item : items) each_value(*this, item, e.location, c, out);
      } else {
        each_value(*this, evaluate(operand, c), e.location, c, out);
      }
      return;
    }
    case ExprKind::kLcLet: {
      const auto& l = as<WithArgumentsExpr>(e);
      Scoped let(*this, ContextKind::kPlain, c);
      assign_sequentially(l.arguments, let.get(), l.location);
      emit(*this, *l.body, let.get(), out);
      return;
    }
    default: out.push_back(evaluate(e, c));
  }
}

}  // namespace csgeval::scad
