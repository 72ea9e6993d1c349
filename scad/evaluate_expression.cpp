// Expressions (expr.cc's evaluate methods). Where operands have side effects (messages, echo,
// rands) their order is OpenSCAD's as compiled: a binary operator's right operand first, an
// index before the indexed value.
#include <cmath>
#include <utility>

#include "scad/builtin_names.hpp"
#include "scad/interpreter.hpp"
#include "scad/value_operators.hpp"

namespace csgeval::scad {

namespace {

// Expression::checkUndef: an undef that says why is a warning where it arises.
Value checked(Interpreter& in, Value v, Location where, const Context* c) {
  if (v.has_reasons()) {
    in.warn(where, c, v.reasons());
    return Value();
  }
  return v;
}

Value evaluate_range(Interpreter& in, const RangeExpr& r, Context* c) {
  Value begin = in.evaluate(*r.begin, c);
  if (!begin.is_number()) return Value();
  Value end = in.evaluate(*r.end, c);
  if (!end.is_number()) return Value();
  double b = begin.number(), e = end.number();
  if (!r.step) {
    if (e < b) {
      std::swap(b, e);
      in.message(MessageGroup::kDeprecated, r.location, c,
                 "Using ranges of the form [begin:end] with begin value greater than the end value is deprecated");
    }
    return Value::range(b, 1.0, e);
  }
  Value step = in.evaluate(*r.step, c);
  if (!step.is_number()) return Value();
  const double s = step.number();
  if (r.is_literal) {
    if (s > 0 && e < b) in.warn(r.location, c, "begin is greater than the end, but step is positive");
    else if (s < 0 && e > b) in.warn(r.location, c, "begin is smaller than the end, but step is negative");
  }
  return Value::range(b, s, e);
}

Value evaluate_member(Interpreter& in, const MemberExpr& m, Context* c) {
  const Value v = in.evaluate(*m.object, c);
  if (v.is_vector()) {
    if (m.member == "x") return subscript(v, 0.0);
    if (m.member == "y") return subscript(v, 1.0);
    if (m.member == "z") return subscript(v, 2.0);
  } else if (v.is_range()) {
    if (m.member == "begin") return v.range().begin;
    if (m.member == "step") return v.range().step;
    if (m.member == "end") return v.range().end;
  }
  return Value();
}

}  // namespace

Value Interpreter::binary(const BinaryExpr& e, Context* c) {
  const Frame frame(*this, kStackCostBinary);
  if (e.op == BinaryOp::kAnd) return evaluate(*e.left, c).truthy() && evaluate(*e.right, c).truthy();
  if (e.op == BinaryOp::kOr) return evaluate(*e.left, c).truthy() || evaluate(*e.right, c).truthy();
  const Value right = evaluate(*e.right, c);
  const Value left = evaluate(*e.left, c);
  OperatorWarnings warnings;
  Value result;
  switch (e.op) {
    case BinaryOp::kExponent: result = power(left, right); break;
    case BinaryOp::kMultiply: result = multiply(left, right, warnings); break;
    case BinaryOp::kDivide: result = divide(left, right); break;
    case BinaryOp::kModulo: result = modulo(left, right); break;
    case BinaryOp::kPlus: result = plus(left, right); break;
    case BinaryOp::kMinus: result = minus(left, right); break;
    case BinaryOp::kLess: result = less(left, right); break;
    case BinaryOp::kLessEqual: result = less_equal(left, right); break;
    case BinaryOp::kGreater: result = greater(left, right); break;
    case BinaryOp::kGreaterEqual: result = greater_equal(left, right); break;
    case BinaryOp::kEqual: result = equal(left, right); break;
    case BinaryOp::kNotEqual: result = not_equal(left, right); break;
    default: break;
  }
  for (const std::string& w : warnings) warn(Location{}, nullptr, w);
  return checked(*this, std::move(result), e.location, c);
}

Value Interpreter::evaluate(const Expression& e, Context* c) {
  switch (e.kind) {
    case ExprKind::kLiteral: return as<LiteralExpr>(e).value;
    case ExprKind::kLookup: return lookup(c, as<LookupExpr>(e).name, false, e.location).plain();
    case ExprKind::kNot: return !evaluate(*as<UnaryExpr>(e).operand, c).truthy();
    case ExprKind::kNegate: return checked(*this, negate(evaluate(*as<UnaryExpr>(e).operand, c)), e.location, c);
    case ExprKind::kBinary: return binary(as<BinaryExpr>(e), c);
    case ExprKind::kTernary: {
      const auto& t = as<TernaryExpr>(e);
      return evaluate(evaluate(*t.condition, c).truthy() ? *t.if_true : *t.if_false, c);
    }
    case ExprKind::kIndex: {
      const auto& i = as<IndexExpr>(e);
      const Value index = evaluate(*i.index, c);
      return subscript(evaluate(*i.array, c), index);
    }
    case ExprKind::kMember: return evaluate_member(*this, as<MemberExpr>(e), c);
    case ExprKind::kCall: return call(as<CallExpr>(e), c);
    case ExprKind::kFunctionLiteral: {
      const auto& f = as<FunctionLiteralExpr>(e);
      auto* object = new FunctionObject;
      object->context = ContextRef(c);
      object->parameters = &f.parameters;
      object->body = f.body.get();
      object->symbols = &symbols();
      return Value::function(object);
    }
    case ExprKind::kLet: {
      const auto& l = as<WithArgumentsExpr>(e);
      Scoped let(*this, ContextKind::kPlain, c);
      assign_sequentially(l.arguments, let.get(), l.location);
      return evaluate(*l.body, let.get());
    }
    case ExprKind::kAssert:
    case ExprKind::kEcho: {
      const auto& w = as<WithArgumentsExpr>(e);
      const Expression* next = e.kind == ExprKind::kAssert ? assert_step(w, c) : echo_step(w, c);
      return next ? evaluate(*next, c) : Value();
    }
    case ExprKind::kRange: return evaluate_range(*this, as<RangeExpr>(e), c);
    case ExprKind::kVector: {
      const Frame frame(*this, kStackCostVector);
      const auto& v = as<VectorExpr>(e);
      std::vector<Value> items;
      items.reserve(v.elements.size());
      for (const auto& element : v.elements) {
        if (is_list_comprehension(element->kind)) comprehension(*element, c, items);
        else items.push_back(evaluate(*element, c));
      }
      return Value(std::move(items));
    }
    case ExprKind::kLcFor:
    case ExprKind::kLcForC:
    case ExprKind::kLcIf:
    case ExprKind::kLcEach:
    case ExprKind::kLcLet: {
      // Only vectors hold comprehensions; one reached here is a vector of its elements.
      std::vector<Value> items;
      comprehension(e, c, items);
      return Value(std::move(items));
    }
  }
  return Value();
}

// Assert::evaluateStep.
const Expression* Interpreter::assert_step(const WithArgumentsExpr& e, Context* c) {
  Scoped call(*this, ContextKind::kEval, c);
  call->arguments = &e.arguments;
  call->location = e.location;
  Scoped inner(*this, ContextKind::kPlain, call.get());
  check_assertion(inner.get(), call.get());
  return e.body.get();
}

// Echo::evaluateStep.
const Expression* Interpreter::echo_step(const WithArgumentsExpr& e, Context* c) {
  Scoped call(*this, ContextKind::kEval, c);
  call->arguments = &e.arguments;
  call->location = e.location;
  std::string text;
  for (std::size_t i = 0; i < e.arguments.size(); ++i) {
    if (i > 0) text += ", ";
    if (e.arguments[i].name != kNoSymbol) text += symbols().name(e.arguments[i].name) + " = ";
    text += argument(call.get(), i).to_echo_string();
  }
  message(MessageGroup::kEcho, Location{}, nullptr, text);
  return e.body.get();
}

}  // namespace csgeval::scad
