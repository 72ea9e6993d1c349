// The string, vector and reflection builtin functions (func.cc): str, chr, ord, concat, lookup,
// version, version_num, norm, cross, parent_module, and the is_* tests. search() has its own file.
#include <cmath>
#include <string>

#include "parser/string_literal.hpp"
#include "scad/builtin_functions.hpp"
#include "scad/utf8.hpp"

namespace csgeval::scad {

namespace {

Value str(Interpreter& in, Context* call) {
  std::string out;
  for (std::size_t i = 0; i < in.argument_count(call); ++i) out += in.argument(call, i).to_string();
  return out;
}

// Value::chrString.
std::string chr_text(Interpreter& in, const Value& v) {
  if (v.is_number()) {
    const double d = v.number();
    if (!(d > 0)) return "";
    const uint32_t c = d < 9.2e18 ? uint32_t(uint64_t(int64_t(d))) : 0;
    std::string out;
    if (unichar_valid(c) && c != 0) parser::append_code_point(out, long(c));
    return out;
  }
  if (v.is_vector()) {
    std::string out;
    for (const Value& item : v.vector()) out += chr_text(in, item);
    return out;
  }
  if (v.is_range()) {
    const uint32_t steps = v.range().count();
    if (steps >= kMaxModuleRangeSteps) {
      in.warn(Location{}, nullptr, "Bad range parameter in for statement: too many elements (" + std::to_string(steps) + ").");
      return "";
    }
    std::string out;
    for (uint32_t i = 0; i < steps; ++i) out += chr_text(in, v.range().at(i));
    return out;
  }
  return "";
}

Value chr(Interpreter& in, Context* call) {
  std::string out;
  for (std::size_t i = 0; i < in.argument_count(call); ++i) out += chr_text(in, in.argument(call, i));
  return out;
}

Value ord(Interpreter& in, Context* call) {
  const std::size_t n = in.argument_count(call);
  if (n == 0) return Value();
  if (n > 1) {
    in.warn(call->location, in.builtin_root.get(),
            "ord() called with " + std::to_string(n) + " arguments, only 1 argument expected");
    return Value();
  }
  const Value arg = in.argument(call, 0);
  if (!arg.is_string()) {
    in.warn(call->location, in.builtin_root.get(), "ord() argument " + arg.to_echo_string() + " is not of type string");
    return Value();
  }
  const std::string& s = arg.string();
  if (!utf8_valid(s)) {
    in.warn(call->location, in.builtin_root.get(), "ord() argument '" + s + "' is not a valid utf8 string");
    return Value();
  }
  if (arg.string_object().length() == 0) return Value();
  return double(utf8_decode(s, 0));
}

Value concat(Interpreter& in, Context* call) {
  std::vector<Value> out;
  for (std::size_t i = 0; i < in.argument_count(call); ++i) {
    Value v = in.argument(call, i);
    if (v.is_vector()) out.insert(out.end(), v.vector().begin(), v.vector().end());
    else out.push_back(std::move(v));
    if (out.size() > kMaxVectorSize) throw_too_large(in, call, "concat()");
  }
  return out;
}

Value lookup(Interpreter& in, Context* call) {
  if (in.argument_count(call) != 2) {
    warn_argument_count(in, call, "lookup");
    return Value();
  }
  double p;
  if (!in.argument(call, 0).get_number(p) || !std::isfinite(p)) {
    in.warn(call->location, in.builtin_root.get(),
            "lookup(" + in.argument(call, 0).to_echo_string() + ", ...) first argument is not a number");
    return Value();
  }
  const Value table = in.argument(call, 1);
  const auto& rows = table.vector();
  double low_p, low_v;
  if (rows.empty() || rows[0].vector().size() < 2 || !rows[0].get_vec2(low_p, low_v)) return Value();
  double high_p = low_p, high_v = low_v;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    double x, y;
    if (!rows[i].get_vec2(x, y)) continue;
    if (x <= p && (x > low_p || low_p > p)) low_p = x, low_v = y;
    if (x >= p && (x < high_p || high_p < p)) high_p = x, high_v = y;
  }
  if (p <= low_p) return high_v;
  if (p >= high_p) return low_v;
  const double f = (p - low_p) / (high_p - low_p);
  return high_v * f + low_v * (1 - f);
}

Value version(Interpreter&, Context*) { return std::vector<Value>{2021.0, 1.0, 0.0}; }

Value version_num(Interpreter& in, Context* call) {
  const Value v = in.argument_count(call) == 0 ? version(in, call) : in.argument(call, 0);
  double y, m, d;
  if (!v.get_vec3(y, m, d, 0)) return Value();
  return y * 10000 + m * 100 + d;
}

Value norm(Interpreter& in, Context* call) {
  if (in.argument_count(call) != 1) {
    warn_argument_count(in, call, "norm");
    return Value();
  }
  const Value v = in.argument(call, 0);
  if (!v.is_vector()) return Value();
  double sum = 0;
  for (const Value& x : v.vector()) {
    if (!x.is_number()) {
      in.warn(call->location, in.builtin_root.get(), "Incorrect arguments to norm()");
      return Value();
    }
    sum += x.number() * x.number();
  }
  return std::sqrt(sum);
}

Value cross(Interpreter& in, Context* call) {
  auto fail = [&](const char* why) {
    in.warn(call->location, in.builtin_root.get(), why);
    return Value();
  };
  if (in.argument_count(call) != 2) return fail("Invalid number of parameters for cross()");
  const Value a = in.argument(call, 0), b = in.argument(call, 1);
  if (!a.is_vector() || !b.is_vector()) return fail("Invalid type of parameters for cross()");
  const auto& u = a.vector();
  const auto& v = b.vector();
  if (u.size() == 2 && v.size() == 2)
    return u[0].as_number() * v[1].as_number() - u[1].as_number() * v[0].as_number();
  if (u.size() != 3 || v.size() != 3) return fail("Invalid vector size of parameter for cross()");
  for (int i = 0; i < 3; ++i) {
    if (!u[i].is_number() || !v[i].is_number()) return fail("Invalid value in parameter vector for cross()");
    if (std::isnan(u[i].number()) || std::isnan(v[i].number()))
      return fail("Invalid value (NaN) in parameter vector for cross()");
    if (std::isinf(u[i].number()) || std::isinf(v[i].number()))
      return fail("Invalid value (INF) in parameter vector for cross()");
  }
  const double u0 = u[0].number(), u1 = u[1].number(), u2 = u[2].number();
  const double v0 = v[0].number(), v1 = v[1].number(), v2 = v[2].number();
  return std::vector<Value>{u1 * v2 - u2 * v1, u2 * v0 - u0 * v2, u0 * v1 - u1 * v0};
}

Value parent_module(Interpreter& in, Context* call) {
  ++in.impure_events;
  const int size = int(in.module_names.size());
  double d = 1;
  if (in.argument_count(call) == 1) {
    const Value v = in.argument(call, 0);
    if (!v.is_number()) return Value();
    d = v.number();
  } else if (in.argument_count(call) > 1) {
    warn_argument_count(in, call, "parent_module");
    return Value();
  }
  const double t = std::trunc(d);
  const int n = (t >= -2147483648.0 && t <= 2147483647.0) ? int(t) : int(0x80000000u);
  if (n < 0) {
    in.warn(call->location, in.builtin_root.get(), "Negative parent module index (" + std::to_string(n) + ") not allowed");
    return Value();
  }
  if (n >= size) {
    in.warn(call->location, in.builtin_root.get(),
            "Parent module index (" + std::to_string(n) + ") greater than the number of modules on the stack");
    return Value();
  }
  return in.symbols().name(in.module_names[std::size_t(size - 1 - n)]);
}

}  // namespace

extern const FunctionEntry kListFunctions[] = {
    {"str", str},         {"chr", chr},       {"ord", ord},
    {"concat", concat},   {"lookup", lookup}, {"version", version},
    {"version_num", version_num}, {"norm", norm}, {"cross", cross},
    {"parent_module", parent_module}, {nullptr, nullptr},
};

}  // namespace csgeval::scad
