// The syntax tree of an OpenSCAD `.csg` file: calls with arguments, children, modifiers and
// source locations. Node names are not interpreted here (that is engine/compile's job).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "base/source_location.hpp"

namespace csgeval::parser {

using SourceLocation = csgeval::SourceLocation;

// Numbers compare as literals: the same bits, except that every NaN of one sign is the same NaN
// (so an Ast holding `nan` equals itself, and `-0` differs from `0` as the text does).
inline bool same_number(double a, double b) {
  if (a != a && b != b) return std::signbit(a) == std::signbit(b);
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

// `[begin : step : end]`; a two-element range `[begin : end]` has step 1.
struct Range {
  double begin = 0, step = 1, end = 0;
  friend bool operator==(const Range& a, const Range& b) {
    return same_number(a.begin, b.begin) && same_number(a.step, b.step) && same_number(a.end, b.end);
  }
};

struct Undef {
  friend bool operator==(Undef, Undef) { return true; }
};

// A literal value. Numbers are doubles exactly as OpenSCAD reads them (`1e999` is inf).
class Value {
 public:
  using Vector = std::vector<Value>;

  Value() = default;
  explicit Value(bool b) : v_(b) {}
  explicit Value(double d) : v_(d) {}
  explicit Value(std::string s) : v_(std::move(s)) {}
  explicit Value(Vector v) : v_(std::move(v)) {}
  explicit Value(Range r) : v_(r) {}

  bool is_undef() const { return std::holds_alternative<Undef>(v_); }
  bool is_bool() const { return std::holds_alternative<bool>(v_); }
  bool is_number() const { return std::holds_alternative<double>(v_); }
  bool is_string() const { return std::holds_alternative<std::string>(v_); }
  bool is_vector() const { return std::holds_alternative<Vector>(v_); }
  bool is_range() const { return std::holds_alternative<Range>(v_); }

  // Accessors; precondition: the value holds that kind.
  bool boolean() const { return std::get<bool>(v_); }
  double number() const { return std::get<double>(v_); }
  const std::string& string() const { return std::get<std::string>(v_); }
  const Vector& vector() const { return std::get<Vector>(v_); }
  Vector& vector() { return std::get<Vector>(v_); }
  const Range& range() const { return std::get<Range>(v_); }

  friend bool operator==(const Value& a, const Value& b) {
    if (a.is_number() && b.is_number()) return same_number(a.number(), b.number());
    return a.v_ == b.v_;
  }

 private:
  std::variant<Undef, bool, double, std::string, Vector, Range> v_;
};

// `name = value` or a positional `value` (empty name).
struct Argument {
  std::string name;
  Value value;
  SourceLocation location;
  friend bool operator==(const Argument&, const Argument&) = default;
};

// OpenSCAD's modifier characters; several may prefix one call (`!#cube();`).
enum Modifier : uint8_t {
  kNoModifier = 0,
  kRoot = 1 << 0,        // !
  kHighlight = 1 << 1,   // #
  kBackground = 1 << 2,  // %
  kDisable = 1 << 3,     // *
};

struct Node {
  std::string name;
  std::vector<Argument> arguments;
  std::vector<Node> children;
  uint8_t modifiers = kNoModifier;
  SourceLocation location;

  // The named argument, or nullptr.
  const Argument* find(std::string_view argument_name) const {
    for (const Argument& a : arguments)
      if (a.name == argument_name) return &a;
    return nullptr;
  }
  friend bool operator==(const Node&, const Node&) = default;
};

struct Ast {
  std::string file;         // as given to the parser; used in messages
  std::vector<Node> roots;  // top-level statements, in order
  // The other files locations may point into (a .scad's included and used files), as messages
  // name them; a .csg has none.
  std::vector<std::string> other_files{};
  const std::string& file_of(SourceLocation where) const {
    return where.file == 0 || where.file > other_files.size() ? file : other_files[where.file - 1];
  }
  friend bool operator==(const Ast&, const Ast&) = default;
};

}  // namespace csgeval::parser
