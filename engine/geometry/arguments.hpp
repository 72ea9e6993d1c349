// Binding a call's arguments to a module's parameters as OpenSCAD does: positional arguments
// take the parameters in signature order, named ones their own; then typed reads with
// OpenSCAD 2021.01's conversions (Value::toDouble, getVec2/3, toBool).
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/geometry/context.hpp"
#include "engine/geometry/fragments.hpp"
#include "parser/ast.hpp"

namespace csgeval::geometry {

class Arguments {
 public:
  // `positional` lists the parameters that positional arguments fill, in order; named arguments
  // may name any parameter (unknown names are ignored, as OpenSCAD does with `timestamp`).
  Arguments(const parser::Node& node, const Context& ctx, std::initializer_list<std::string_view> positional);

  const parser::Node& node() const { return node_; }
  // The value bound to `name`, or nullptr when absent.
  const parser::Value* get(std::string_view name) const;
  parser::SourceLocation where(std::string_view name) const;
  // True when present and not undef.
  bool defined(std::string_view name) const;

  // Value::toDouble: a number, else `fallback` (OpenSCAD's 0 for $fn and friends).
  double number(std::string_view name, double fallback) const;
  // A number, or nullopt for absent/undef/other types.
  std::optional<double> maybe_number(std::string_view name) const;
  // A boolean (Value::type() == BOOL), or `fallback`.
  bool boolean(std::string_view name, bool fallback) const;
  std::optional<std::string> maybe_string(std::string_view name) const;
  // $fn, $fa, $fs (defaults 0, 12, 2), with OpenSCAD's clamping of $fa and $fs to 0.01 (warned).
  Resolution resolution() const;

  // An Error "name(): message" at the argument's location (or the node's when absent).
  Error error(std::string_view name, const std::string& message) const;
  void warn(const std::string& message) const { ctx_.warn(node_, message); }
  void deprecated(const std::string& message) const { ctx_.warnings.add_deprecated(message); }
  // Context::soft_failure at the argument's location.
  void soft_failure(std::string_view name, const std::string& message, bool error_group = false) const {
    ctx_.soft_failure(where(name), message, error_group);
  }

 private:
  struct Bound {
    std::string_view name;
    const parser::Argument* argument;
  };
  const parser::Node& node_;
  const Context& ctx_;
  std::vector<Bound> bound_;
};

// OpenSCAD's echo form of a value, for messages ("[1, 2]", "undef", "\"a\"").
std::string to_echo_string(const parser::Value& v);

// getVec2/getVec3 on a value: exactly 2 (or 3) numbers; for getVec3 with a default z, 2 numbers
// are accepted as well.
bool get_vec2(const parser::Value& v, double& x, double& y, bool finite_only = false);
bool get_vec3(const parser::Value& v, double& x, double& y, double& z);
bool get_vec3_default_z(const parser::Value& v, double& x, double& y, double& z, double z_default);

}  // namespace csgeval::geometry
