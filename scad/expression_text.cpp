#include "scad/expression_text.hpp"

#include "scad/number_format.hpp"

namespace csgeval::scad {

namespace {

const char* operator_text(BinaryOp op) {
  switch (op) {
    case BinaryOp::kAnd: return "&&";
    case BinaryOp::kOr: return "||";
    case BinaryOp::kExponent: return "^";
    case BinaryOp::kMultiply: return "*";
    case BinaryOp::kDivide: return "/";
    case BinaryOp::kModulo: return "%";
    case BinaryOp::kPlus: return "+";
    case BinaryOp::kMinus: return "-";
    case BinaryOp::kLess: return "<";
    case BinaryOp::kLessEqual: return "<=";
    case BinaryOp::kGreater: return ">";
    case BinaryOp::kGreaterEqual: return ">=";
    case BinaryOp::kEqual: return "==";
    case BinaryOp::kNotEqual: return "!=";
  }
  return "?";
}

class Printer {
 public:
  explicit Printer(const Symbols& symbols) : symbols_(symbols) {}

  void print(const Expression& e) {
    switch (e.kind) {
      case ExprKind::kLiteral: return literal(as<LiteralExpr>(e));
      case ExprKind::kLookup: out += symbols_.name(as<LookupExpr>(e).name); return;
      case ExprKind::kNot: out += '!'; return print(*as<UnaryExpr>(e).operand);
      case ExprKind::kNegate: out += '-'; return print(*as<UnaryExpr>(e).operand);
      case ExprKind::kBinary: {
        const auto& b = as<BinaryExpr>(e);
        out += '(';
        print(*b.left);
        out += ' ';
        out += operator_text(b.op);
        out += ' ';
        print(*b.right);
        out += ')';
        return;
      }
      case ExprKind::kTernary: {
        const auto& t = as<TernaryExpr>(e);
        out += '(';
        print(*t.condition);
        out += " ? ";
        print(*t.if_true);
        out += " : ";
        print(*t.if_false);
        out += ')';
        return;
      }
      case ExprKind::kIndex:
        print(*as<IndexExpr>(e).array);
        out += '[';
        print(*as<IndexExpr>(e).index);
        out += ']';
        return;
      case ExprKind::kMember:
        print(*as<MemberExpr>(e).object);
        out += '.';
        out += as<MemberExpr>(e).member;
        return;
      case ExprKind::kCall:
        out += as<CallExpr>(e).display_name;
        out += '(';
        arguments(as<CallExpr>(e).arguments);
        out += ')';
        return;
      case ExprKind::kFunctionLiteral:
        out += "function(";
        parameters(as<FunctionLiteralExpr>(e).parameters);
        out += ") ";
        print(*as<FunctionLiteralExpr>(e).body);
        return;
      case ExprKind::kLet: return with_arguments("let(", as<WithArgumentsExpr>(e), false);
      case ExprKind::kAssert: return with_arguments("assert(", as<WithArgumentsExpr>(e), false);
      case ExprKind::kEcho: return with_arguments("echo(", as<WithArgumentsExpr>(e), false);
      case ExprKind::kLcLet: return with_arguments("let(", as<WithArgumentsExpr>(e), true);
      case ExprKind::kRange: {
        const auto& r = as<RangeExpr>(e);
        out += '[';
        print(*r.begin);
        if (r.step) {
          out += " : ";
          print(*r.step);
        }
        out += " : ";
        print(*r.end);
        out += ']';
        return;
      }
      case ExprKind::kVector: {
        out += '[';
        const char* separator = "";
        for (const auto& element : as<VectorExpr>(e).elements) {
          out += separator;
          print(*element);
          separator = ", ";
        }
        out += ']';
        return;
      }
      case ExprKind::kLcFor: {
        const auto& f = as<LcForExpr>(e);
        out += "for(";
        argument(f.variable);
        out += ") (";
        print(*f.body);
        out += ')';
        return;
      }
      case ExprKind::kLcForC: {
        const auto& f = as<LcForCExpr>(e);
        out += "for(";
        arguments(f.init);
        out += ';';
        print(*f.condition);
        out += ';';
        arguments(f.update);
        out += ") ";
        print(*f.body);
        return;
      }
      case ExprKind::kLcIf: {
        const auto& i = as<LcIfExpr>(e);
        out += "if(";
        print(*i.condition);
        out += ") (";
        print(*i.if_true);
        out += ')';
        if (i.if_false) {
          out += " else (";
          print(*i.if_false);
          out += ')';
        }
        return;
      }
      case ExprKind::kLcEach:
        out += "each (";
        print(*as<UnaryExpr>(e).operand);
        out += ')';
        return;
    }
  }

  void literal(const LiteralExpr& l) { out += l.value.to_quoted_string(); }

  void with_arguments(const char* head, const WithArgumentsExpr& w, bool body_in_parentheses) {
    out += head;
    arguments(w.arguments);
    out += ')';
    if (!w.body) return;
    out += body_in_parentheses ? " (" : " ";
    print(*w.body);
    if (body_in_parentheses) out += ')';
  }

  void argument(const Assignment& a) {
    if (a.name != kNoSymbol) {
      out += symbols_.name(a.name);
      out += " = ";
    }
    if (a.expr) print(*a.expr);
  }

  void arguments(const AssignmentList& list) {
    const char* separator = "";
    for (const Assignment& a : list) {
      out += separator;
      argument(a);
      separator = ", ";
    }
  }

  void parameters(const AssignmentList& list) {
    const char* separator = "";
    for (const Assignment& a : list) {
      out += separator;
      out += symbols_.name(a.name);
      if (a.expr) {
        out += " = ";
        print(*a.expr);
      }
      separator = ", ";
    }
  }

  std::string out;

 private:
  const Symbols& symbols_;
};

}  // namespace

std::string print_expression(const Symbols& symbols, const Expression& e) {
  Printer p(symbols);
  p.print(e);
  return p.out;
}

std::string print_arguments(const Symbols& symbols, const AssignmentList& arguments) {
  Printer p(symbols);
  p.arguments(arguments);
  return p.out;
}

std::string print_parameters(const Symbols& symbols, const AssignmentList& parameters) {
  Printer p(symbols);
  p.parameters(parameters);
  return p.out;
}

bool is_literal(const Expression& e) {
  switch (e.kind) {
    case ExprKind::kLiteral: return true;
    case ExprKind::kNot:
    case ExprKind::kNegate: return is_literal(*as<UnaryExpr>(e).operand);
    case ExprKind::kRange: {
      const auto& r = as<RangeExpr>(e);
      return is_literal(*r.begin) && is_literal(*r.end) && (!r.step || is_literal(*r.step));
    }
    case ExprKind::kVector:
      for (const auto& element : as<VectorExpr>(e).elements)
        if (!is_literal(*element)) return false;
      return true;
    default: return false;
  }
}

}  // namespace csgeval::scad
