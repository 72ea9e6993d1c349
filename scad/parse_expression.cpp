// Expressions and list comprehensions (parser.y: expr ... primary, vector_expr,
// list_comprehension_elements). A node's location is its first token's, as bison's @$.
#include <utility>

#include "scad/parser_state.hpp"
#include "scad/expression_text.hpp"
#include "scad/session.hpp"

namespace csgeval::scad {

namespace {

ExpressionPtr binary(BinaryOp op, ExpressionPtr a, ExpressionPtr b) {
  const Location where = a->location;
  return std::make_unique<BinaryExpr>(op, std::move(a), std::move(b), where);
}

}  // namespace

bool ProgramParser::starts_expression(int t) const {
  switch (t) {
    case kFunction: case kLet: case kAssert: case kEcho: case '+': case '-': case '!': case kTrue:
    case kFalse: case kUndef: case kNumber: case kString: case kIdentifier: case '(': case '[':
      return true;
    default:
      return false;
  }
}

ExpressionPtr ProgramParser::expression(ExpressionPtr first) {
  const Nesting nesting(*this, 1);  // about one bison state per nested expression
  if (!first) {
    const Location where = look().location;
    if (at(kFunction)) {
      take();
      expect('(');
      AssignmentList parameters = declared_parameters();
      expect(')');
      ExpressionPtr body = expression();
      return std::make_unique<FunctionLiteralExpr>(std::move(parameters), std::move(body), where);
    }
    if (at(kLet)) return with_arguments(ExprKind::kLet, false);
    if (at(kAssert)) return with_arguments(ExprKind::kAssert, true);
    if (at(kEcho)) return with_arguments(ExprKind::kEcho, true);
  }
  ExpressionPtr condition = logic_or(std::move(first));
  if (!at('?')) return condition;
  take();
  ExpressionPtr if_true = expression();
  expect(':');
  ExpressionPtr if_false = expression();
  const Location where = condition->location;
  return std::make_unique<TernaryExpr>(std::move(condition), std::move(if_true), std::move(if_false), where);
}

// let(...) expr, assert(...) expr_or_empty, echo(...) expr_or_empty.
ExpressionPtr ProgramParser::with_arguments(ExprKind kind, bool body_optional) {
  const Location where = take().location;
  expect('(');
  AssignmentList arguments = call_arguments();
  expect(')');
  ExpressionPtr body = body_optional ? expression_or_empty() : expression();
  return std::make_unique<WithArgumentsExpr>(kind, std::move(arguments), std::move(body), where);
}

ExpressionPtr ProgramParser::expression_or_empty() {
  return starts_expression(look().token) ? expression() : nullptr;
}

ExpressionPtr ProgramParser::logic_or(ExpressionPtr first) {
  ExpressionPtr e = logic_and(std::move(first));
  while (at(kOrOr)) {
    take();
    e = binary(BinaryOp::kOr, std::move(e), logic_and(nullptr));
  }
  return e;
}

ExpressionPtr ProgramParser::logic_and(ExpressionPtr first) {
  ExpressionPtr e = equality(std::move(first));
  while (at(kAndAnd)) {
    take();
    e = binary(BinaryOp::kAnd, std::move(e), equality(nullptr));
  }
  return e;
}

ExpressionPtr ProgramParser::equality(ExpressionPtr first) {
  ExpressionPtr e = comparison(std::move(first));
  while (at(kEqualEqual) || at(kNotEqual)) {
    const BinaryOp op = take().token == kEqualEqual ? BinaryOp::kEqual : BinaryOp::kNotEqual;
    e = binary(op, std::move(e), comparison(nullptr));
  }
  return e;
}

ExpressionPtr ProgramParser::comparison(ExpressionPtr first) {
  ExpressionPtr e = addition(std::move(first));
  while (at('>') || at(kGreaterEqual) || at('<') || at(kLessEqual)) {
    const int t = take().token;
    const BinaryOp op = t == '>' ? BinaryOp::kGreater : t == kGreaterEqual ? BinaryOp::kGreaterEqual
                        : t == '<' ? BinaryOp::kLess : BinaryOp::kLessEqual;
    e = binary(op, std::move(e), addition(nullptr));
  }
  return e;
}

ExpressionPtr ProgramParser::addition(ExpressionPtr first) {
  ExpressionPtr e = multiplication(std::move(first));
  while (at('+') || at('-')) {
    const BinaryOp op = take().token == '+' ? BinaryOp::kPlus : BinaryOp::kMinus;
    e = binary(op, std::move(e), multiplication(nullptr));
  }
  return e;
}

ExpressionPtr ProgramParser::multiplication(ExpressionPtr first) {
  ExpressionPtr e = unary(std::move(first));
  while (at('*') || at('/') || at('%')) {
    const int t = take().token;
    const BinaryOp op = t == '*' ? BinaryOp::kMultiply : t == '/' ? BinaryOp::kDivide : BinaryOp::kModulo;
    e = binary(op, std::move(e), unary(nullptr));
  }
  return e;
}

ExpressionPtr ProgramParser::unary(ExpressionPtr first) {
  if (!first) {
    if (at('+')) {  // unary plus is no node at all
      const Nesting nesting(*this, 1);
      take();
      return unary(nullptr);
    }
    if (at('-') || at('!')) {
      const Nesting nesting(*this, 1);
      const Lexeme op = take();
      ExpressionPtr operand = unary(nullptr);
      return std::make_unique<UnaryExpr>(op.token == '-' ? ExprKind::kNegate : ExprKind::kNot, std::move(operand),
                                         op.location);
    }
  }
  return exponent(std::move(first));
}

ExpressionPtr ProgramParser::exponent(ExpressionPtr first) {
  ExpressionPtr base = call(std::move(first));
  if (!at('^')) return base;
  take();
  return binary(BinaryOp::kExponent, std::move(base), unary(nullptr));
}

ExpressionPtr ProgramParser::call(ExpressionPtr first) {
  ExpressionPtr e = first ? std::move(first) : primary();
  while (true) {
    const Location where = e->location;
    if (at('(')) {
      take();
      AssignmentList arguments = call_arguments();
      expect(')');
      auto c = std::make_unique<CallExpr>(std::move(e), std::move(arguments), where);
      if (c->callee->kind == ExprKind::kLookup) {
        c->callee_is_name = true;
        c->name = as<LookupExpr>(*c->callee).name;
        c->display_name = session_.symbols.name(c->name);
      } else {
        c->display_name = '(';
        c->display_name += print_expression(session_.symbols, *c->callee);
        c->display_name += ')';
      }
      e = std::move(c);
    } else if (at('[')) {
      take();
      ExpressionPtr index = expression();
      expect(']');
      e = std::make_unique<IndexExpr>(std::move(e), std::move(index), where);
    } else if (at('.')) {
      take();
      if (!at(kIdentifier)) syntax_error();
      e = std::make_unique<MemberExpr>(std::move(e), take().text, where);
    } else {
      return e;
    }
  }
}

ExpressionPtr ProgramParser::primary() {
  const Lexeme& t = look();
  const Location where = t.location;
  auto literal = [&](Value v) {
    take();
    return std::make_unique<LiteralExpr>(std::move(v), where);
  };
  switch (t.token) {
    case kTrue: return literal(Value(true));
    case kFalse: return literal(Value(false));
    case kUndef: return literal(Value());
    case kNumber: return literal(Value(t.number));
    case kString: return literal(Value(t.text));
    case kIdentifier: return std::make_unique<LookupExpr>(session_.symbols.intern(take().text), where);
    case '(': {
      take();
      ExpressionPtr inner = expression();
      expect(')');
      return inner;
    }
    case '[': return vector_or_range();
    default: syntax_error();
  }
}

// '[' ... ']': an empty vector, a range, or a vector whose elements may be list comprehensions.
ExpressionPtr ProgramParser::vector_or_range() {
  const Location where = take().location;
  if (at(',') || at(']')) {
    while (at(',')) take();
    expect(']');
    return std::make_unique<LiteralExpr>(Value(std::vector<Value>{}), where);
  }
  bool comprehension = false;
  ExpressionPtr first = element(false, comprehension);
  if (!comprehension && at(':')) {
    take();
    ExpressionPtr second = expression();
    ExpressionPtr third;
    if (at(':')) {
      take();
      third = expression();
    }
    expect(']');
    auto range = third ? std::make_unique<RangeExpr>(std::move(first), std::move(second), std::move(third), where)
                       : std::make_unique<RangeExpr>(std::move(first), nullptr, std::move(second), where);
    range->is_literal = is_literal(*range);
    return range;
  }
  auto vector = std::make_unique<VectorExpr>(where);
  vector->elements.push_back(std::move(first));
  while (at(',')) {
    while (at(',')) take();
    if (at(']')) break;
    vector->elements.push_back(element(true, comprehension));
  }
  expect(']');
  return vector;
}

// list_comprehension_elements_or_expr (or, for a vector's first element, without the
// parenthesized form). Sets `is_comprehension` when the element is a comprehension.
ExpressionPtr ProgramParser::element(bool parenthesized_allowed, bool& is_comprehension) {
  is_comprehension = false;
  const int t = look().token;
  if (t == kFor || t == kEach || t == kIf || t == kLet) return comprehension_element(is_comprehension);
  if (t == '(' && parenthesized_allowed) {
    const int inside = look(1).token;
    if (inside == kFor || inside == kEach || inside == kIf || inside == kLet) {
      take();
      ExpressionPtr inner = comprehension_element(is_comprehension);
      expect(')');
      if (is_comprehension) return inner;
      return expression(std::move(inner));  // `(let (...) x) + 1`: a parenthesized primary
    }
  }
  return expression();
}

// A comprehension starting at for/each/if/let; `let (...) x` turns out to be a plain expression
// (is_comprehension false) when what follows the let is not a comprehension.
ExpressionPtr ProgramParser::comprehension_element(bool& is_comprehension) {
  const Lexeme head = take();
  const Location where = head.location;
  bool inner_is_comprehension = false;
  if (head.token == kEach) {
    is_comprehension = true;
    return std::make_unique<UnaryExpr>(ExprKind::kLcEach, element(true, inner_is_comprehension), where);
  }
  expect('(');
  if (head.token == kIf) {
    is_comprehension = true;
    ExpressionPtr condition = expression();
    expect(')');
    ExpressionPtr if_true = element(true, inner_is_comprehension);
    ExpressionPtr if_false;
    if (at(kElse)) {
      take();
      if_false = element(true, inner_is_comprehension);
    }
    return std::make_unique<LcIfExpr>(std::move(condition), std::move(if_true), std::move(if_false), where);
  }
  AssignmentList arguments = call_arguments();
  if (head.token == kLet) {
    expect(')');
    ExpressionPtr body = element(true, inner_is_comprehension);
    is_comprehension = inner_is_comprehension;
    return std::make_unique<WithArgumentsExpr>(is_comprehension ? ExprKind::kLcLet : ExprKind::kLet,
                                               std::move(arguments), std::move(body), where);
  }
  is_comprehension = true;
  if (at(';')) {  // for (init ; condition ; update)
    take();
    ExpressionPtr condition = expression();
    expect(';');
    AssignmentList update = call_arguments();
    expect(')');
    ExpressionPtr body = element(true, inner_is_comprehension);
    return std::make_unique<LcForCExpr>(std::move(arguments), std::move(condition), std::move(update),
                                        std::move(body), where);
  }
  expect(')');
  ExpressionPtr body = element(true, inner_is_comprehension);
  // for (a = .., b = ..) x is for (a = ..) for (b = ..) x.
  for (std::size_t i = arguments.size(); i-- > 0;)
    body = std::make_unique<LcForExpr>(std::move(arguments[i]), std::move(body), where);
  return body;
}

AssignmentList ProgramParser::call_arguments() {
  AssignmentList list;
  // arguments_call may be empty and then go on with ',' optional_commas argument_call: leading
  // commas are allowed when an argument follows them.
  if (at(',')) {
    while (at(',')) take();
    if (!starts_expression(look().token)) syntax_error();
  }
  if (!(starts_expression(look().token))) return list;
  while (true) {
    Assignment a;
    a.location = look().location;
    if (at(kIdentifier) && look(1).token == '=') {
      a.name = session_.symbols.intern(take().text);
      take();
    }
    a.expr = expression();
    list.push_back(std::move(a));
    if (!at(',')) return list;
    // ',' optional_commas argument_call: commas must be followed by another argument.
    while (at(',')) take();
    if (!starts_expression(look().token)) syntax_error();
  }
}

AssignmentList ProgramParser::declared_parameters() {
  AssignmentList list;
  while (at(kIdentifier)) {
    Assignment a;
    a.location = look().location;
    a.name = session_.symbols.intern(take().text);
    if (at('=')) {
      take();
      a.expr = expression();
    }
    list.push_back(std::move(a));
    if (!at(',')) return list;
    while (at(',')) take();  // ',' optional_commas: a trailing run of commas is allowed
  }
  while (at(',')) take();  // an empty list and optional_commas
  return list;
}

}  // namespace csgeval::scad
