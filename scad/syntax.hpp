// The syntax tree of an OpenSCAD 2021.01 program (parser.y's AST: expressions, module
// instantiations, local scopes, module and function definitions), as scad/parser builds it.
//
// Names are interned Symbols (scad/symbols.hpp). Every node keeps the location OpenSCAD's parser
// gives it (the line its messages print), plus a byte column for csgeval's own diagnostics.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "scad/symbols.hpp"
#include "scad/value.hpp"

namespace csgeval::scad {

struct Location {
  uint32_t file = 0;    // index into the session's SourceFiles; kNoFile for "location unknown"
  uint32_t line = 0;    // as OpenSCAD numbers it (bison's line count: '\r' outside strings counts)
  uint32_t column = 0;  // 1-based byte column
  bool none() const { return line == 0; }
};

enum class ExprKind : uint8_t {
  kLiteral, kLookup, kNot, kNegate, kBinary, kTernary, kIndex, kMember, kCall, kFunctionLiteral,
  kLet, kAssert, kEcho, kRange, kVector,
  // List comprehension elements (only inside vectors and other elements).
  kLcFor, kLcForC, kLcIf, kLcEach, kLcLet,
};

inline bool is_list_comprehension(ExprKind k) { return k >= ExprKind::kLcFor; }

enum class BinaryOp : uint8_t {
  kAnd, kOr, kExponent, kMultiply, kDivide, kModulo, kPlus, kMinus,
  kLess, kLessEqual, kGreater, kGreaterEqual, kEqual, kNotEqual,
};

struct Expression;
using ExpressionPtr = std::unique_ptr<Expression>;

// `name = expr` in a call, a definition's parameter list, a let, or a scope; an unnamed argument
// has name kNoSymbol, a parameter without default has no expr.
struct Assignment {
  Symbol name = kNoSymbol;
  ExpressionPtr expr;
  Location location;
};
using AssignmentList = std::vector<Assignment>;

struct Expression {
  explicit Expression(ExprKind k, Location l) : kind(k), location(l) {}
  virtual ~Expression() = default;
  ExprKind kind;
  Location location;
};

// true, false, undef, a number, a string or [].
struct LiteralExpr : Expression {
  LiteralExpr(Value v, Location l) : Expression(ExprKind::kLiteral, l), value(std::move(v)) {}
  Value value;
};

struct LookupExpr : Expression {
  LookupExpr(Symbol n, Location l) : Expression(ExprKind::kLookup, l), name(n) {}
  Symbol name;
};

struct UnaryExpr : Expression {
  UnaryExpr(ExprKind k, ExpressionPtr e, Location l) : Expression(k, l), operand(std::move(e)) {}
  ExpressionPtr operand;
};

struct BinaryExpr : Expression {
  BinaryExpr(BinaryOp o, ExpressionPtr a, ExpressionPtr b, Location l)
      : Expression(ExprKind::kBinary, l), op(o), left(std::move(a)), right(std::move(b)) {}
  BinaryOp op;
  ExpressionPtr left, right;
};

struct TernaryExpr : Expression {
  TernaryExpr(ExpressionPtr c, ExpressionPtr a, ExpressionPtr b, Location l)
      : Expression(ExprKind::kTernary, l), condition(std::move(c)), if_true(std::move(a)), if_false(std::move(b)) {}
  ExpressionPtr condition, if_true, if_false;
};

struct IndexExpr : Expression {
  IndexExpr(ExpressionPtr a, ExpressionPtr i, Location l)
      : Expression(ExprKind::kIndex, l), array(std::move(a)), index(std::move(i)) {}
  ExpressionPtr array, index;
};

struct MemberExpr : Expression {
  MemberExpr(ExpressionPtr e, std::string m, Location l)
      : Expression(ExprKind::kMember, l), object(std::move(e)), member(std::move(m)) {}
  ExpressionPtr object;
  std::string member;
};

// `callee(args)`. When the callee is a plain name, `name` is it (functions are looked up by name);
// otherwise `name` is the callee printed in parentheses, as OpenSCAD names it in traces.
struct CallExpr : Expression {
  CallExpr(ExpressionPtr c, AssignmentList a, Location l)
      : Expression(ExprKind::kCall, l), callee(std::move(c)), arguments(std::move(a)) {}
  ExpressionPtr callee;
  AssignmentList arguments;
  bool callee_is_name = false;
  Symbol name = kNoSymbol;  // when callee_is_name
  std::string display_name;
};

struct FunctionLiteralExpr : Expression {
  FunctionLiteralExpr(AssignmentList p, ExpressionPtr b, Location l)
      : Expression(ExprKind::kFunctionLiteral, l), parameters(std::move(p)), body(std::move(b)) {}
  AssignmentList parameters;
  ExpressionPtr body;
};

// let(...) body, assert(...) [body], echo(...) [body]; also the list comprehension's let.
struct WithArgumentsExpr : Expression {
  WithArgumentsExpr(ExprKind k, AssignmentList a, ExpressionPtr b, Location l)
      : Expression(k, l), arguments(std::move(a)), body(std::move(b)) {}
  AssignmentList arguments;
  ExpressionPtr body;  // may be null for assert and echo
};

struct RangeExpr : Expression {
  RangeExpr(ExpressionPtr b, ExpressionPtr s, ExpressionPtr e, Location l)
      : Expression(ExprKind::kRange, l), begin(std::move(b)), step(std::move(s)), end(std::move(e)) {}
  ExpressionPtr begin, step, end;  // step null for [begin : end]
  bool is_literal = false;         // all parts are literals (OpenSCAD's warnings need it)
};

struct VectorExpr : Expression {
  explicit VectorExpr(Location l) : Expression(ExprKind::kVector, l) {}
  std::vector<ExpressionPtr> elements;
};

// for (name = values) body: the parser splits for (a = .., b = ..) into nested ones.
struct LcForExpr : Expression {
  LcForExpr(Assignment v, ExpressionPtr b, Location l)
      : Expression(ExprKind::kLcFor, l), variable(std::move(v)), body(std::move(b)) {}
  Assignment variable;
  ExpressionPtr body;
};

struct LcForCExpr : Expression {
  LcForCExpr(AssignmentList i, ExpressionPtr c, AssignmentList u, ExpressionPtr b, Location l)
      : Expression(ExprKind::kLcForC, l), init(std::move(i)), condition(std::move(c)), update(std::move(u)),
        body(std::move(b)) {}
  AssignmentList init;
  ExpressionPtr condition;
  AssignmentList update;
  ExpressionPtr body;
};

struct LcIfExpr : Expression {
  LcIfExpr(ExpressionPtr c, ExpressionPtr a, ExpressionPtr b, Location l)
      : Expression(ExprKind::kLcIf, l), condition(std::move(c)), if_true(std::move(a)), if_false(std::move(b)) {}
  ExpressionPtr condition, if_true, if_false;  // if_false may be null
};

template <class T>
const T& as(const Expression& e) {
  return static_cast<const T&>(e);
}

struct Instantiation;
struct ModuleDefinition;
struct FunctionDefinition;

// A block's definitions and statements (parser.y's LocalScope). Assignments are hoisted: a name
// assigned twice keeps its first place and its last expression, as OpenSCAD's parser does.
struct Scope {
  AssignmentList assignments;
  std::vector<std::unique_ptr<Instantiation>> children;
  std::unordered_map<Symbol, const FunctionDefinition*> functions;  // the last definition wins
  std::unordered_map<Symbol, const ModuleDefinition*> modules;
  std::vector<std::unique_ptr<FunctionDefinition>> function_storage;
  std::vector<std::unique_ptr<ModuleDefinition>> module_storage;
  bool empty() const { return assignments.empty() && children.empty(); }
};

enum InstantiationTag : uint8_t { kTagRoot = 1, kTagHighlight = 2, kTagBackground = 4 };

struct Instantiation {
  Symbol name = kNoSymbol;
  const std::string* folder = nullptr;  // the parsed file's folder (an included file's includer's)
  AssignmentList arguments;
  Scope scope;                        // the child statements
  std::unique_ptr<Scope> else_scope;  // `if` only
  bool is_if = false;
  uint8_t tags = 0;
  Location location;
};

struct ModuleDefinition {
  Symbol name = kNoSymbol;
  AssignmentList parameters;
  Scope body;
  Location location;
};

struct FunctionDefinition {
  Symbol name = kNoSymbol;
  AssignmentList parameters;
  ExpressionPtr body;
  Location location;
};

// One parsed file: its scope and the libraries it uses (`use <...>`, the latest first, as
// absolute paths; a library that was not found keeps the name it was given).
struct FileModule {
  Scope scope;
  std::vector<std::string> used_libraries;
  std::string folder;  // absolute folder of the file
  uint32_t file = 0;
};

}  // namespace csgeval::scad
