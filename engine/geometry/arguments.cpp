#include "engine/geometry/arguments.hpp"

#include <cmath>
#include <cstdio>

namespace csgeval::geometry {

using parser::Value;

Arguments::Arguments(const parser::Node& node, const Context& ctx,
                     std::initializer_list<std::string_view> positional)
    : node_(node), ctx_(ctx) {
  size_t next = 0;
  const std::vector<std::string_view> order(positional);
  for (const parser::Argument& a : node.arguments) {
    if (!a.name.empty()) {
      // A named argument replaces an earlier binding of the same parameter.
      bool replaced = false;
      for (Bound& b : bound_)
        if (b.name == a.name) b.argument = &a, replaced = true;
      if (!replaced) bound_.push_back({a.name, &a});
    } else if (next < order.size()) {
      bound_.push_back({order[next++], &a});
    }
  }
}

const Value* Arguments::get(std::string_view name) const {
  // Named arguments win over positional ones (OpenSCAD assigns positional first).
  const Value* found = nullptr;
  for (const Bound& b : bound_)
    if (b.name == name) {
      found = &b.argument->value;
      if (!b.argument->name.empty()) return found;
    }
  return found;
}

parser::SourceLocation Arguments::where(std::string_view name) const {
  for (const Bound& b : bound_)
    if (b.name == name) return b.argument->location.line ? b.argument->location : node_.location;
  return node_.location;
}

bool Arguments::defined(std::string_view name) const {
  const Value* v = get(name);
  return v && !v->is_undef();
}

double Arguments::number(std::string_view name, double fallback) const {
  const Value* v = get(name);
  return v && v->is_number() ? v->number() : fallback;
}

std::optional<double> Arguments::maybe_number(std::string_view name) const {
  const Value* v = get(name);
  if (v && v->is_number()) return v->number();
  return std::nullopt;
}

bool Arguments::boolean(std::string_view name, bool fallback) const {
  const Value* v = get(name);
  return v && v->is_bool() ? v->boolean() : fallback;
}

std::optional<std::string> Arguments::maybe_string(std::string_view name) const {
  const Value* v = get(name);
  if (v && v->is_string()) return v->string();
  return std::nullopt;
}

Resolution Arguments::resolution() const {
  // Absent $-variables take OpenSCAD's defaults; a non-number reads as 0 (Value::toDouble).
  Resolution r;
  if (const Value* v = get("$fn")) r.fn = v->is_number() ? v->number() : 0;
  if (const Value* v = get("$fa")) r.fa = v->is_number() ? v->number() : 0;
  if (const Value* v = get("$fs")) r.fs = v->is_number() ? v->number() : 0;
  constexpr double kMinimum = 0.01;  // OpenSCAD's F_MINIMUM
  if (r.fs < kMinimum) {
    warn("$fs too small - clamping to 0.010000");
    r.fs = kMinimum;
  }
  if (r.fa < kMinimum) {
    warn("$fa too small - clamping to 0.010000");
    r.fa = kMinimum;
  }
  return r;
}

Error Arguments::error(std::string_view name, const std::string& message) const {
  return ctx_.error(where(name), node_.name + "(): " + message);
}

std::string to_echo_string(const Value& v) {
  if (v.is_undef()) return "undef";
  if (v.is_bool()) return v.boolean() ? "true" : "false";
  if (v.is_number()) {
    const double d = v.number();
    if (std::isnan(d)) return "nan";
    if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", d);
    return buf;
  }
  if (v.is_string()) {
    std::string quoted(1, '"');
    quoted += v.string();
    quoted += '"';
    return quoted;
  }
  if (v.is_range()) {
    const auto& r = v.range();
    std::string out(1, '[');  // appended piecewise: GCC 12 warns -Wrestrict on "[" + s
    out += to_echo_string(Value(r.begin));
    out += " : ";
    out += to_echo_string(Value(r.step));
    out += " : ";
    out += to_echo_string(Value(r.end));
    out += ']';
    return out;
  }
  std::string s = "[";
  for (size_t i = 0; i < v.vector().size(); ++i) {
    if (i) s += ", ";
    s += to_echo_string(v.vector()[i]);
  }
  s += ']';
  return s;
}

bool get_vec2(const Value& v, double& x, double& y, bool finite_only) {
  if (!v.is_vector() || v.vector().size() != 2) return false;
  const Value& a = v.vector()[0];
  const Value& b = v.vector()[1];
  if (!a.is_number() || !b.is_number()) return false;
  if (finite_only && (!std::isfinite(a.number()) || !std::isfinite(b.number()))) return false;
  x = a.number(), y = b.number();
  return true;
}

bool get_vec3(const Value& v, double& x, double& y, double& z) {
  if (!v.is_vector() || v.vector().size() != 3) return false;
  for (const Value& e : v.vector())
    if (!e.is_number()) return false;
  x = v.vector()[0].number(), y = v.vector()[1].number(), z = v.vector()[2].number();
  return true;
}

bool get_vec3_default_z(const Value& v, double& x, double& y, double& z, double z_default) {
  if (v.is_vector() && v.vector().size() == 2) {
    z = z_default;
    return get_vec2(v, x, y);
  }
  return get_vec3(v, x, y, z);
}

}  // namespace csgeval::geometry
