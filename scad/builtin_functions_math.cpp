// The numeric builtin functions (func.cc): abs, sign, rands, min, max, the degree trigonometry,
// round, ceil, floor, pow, sqrt, exp, log, ln. Arguments are positional whatever their names, and
// are evaluated when and as often as OpenSCAD evaluates them.
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "engine/geometry/degree_trig.hpp"
#include "scad/builtin_functions.hpp"
#include "scad/value_operators.hpp"

namespace csgeval::scad {

namespace {

namespace g = csgeval::geometry;

// One number in, one number out, with OpenSCAD's two warnings.
template <double (*F)(double)>
Value unary(Interpreter& in, Context* call, const char* name) {
  if (in.argument_count(call) != 1) {
    warn_argument_count(in, call, name);
    return Value();
  }
  const Value v = in.argument(call, 0);
  if (v.is_number()) return F(v.number());
  warn_argument_conversion(in, call, name);
  return Value();
}

double sign_of(double x) { return x < 0 ? -1.0 : (x > 0 ? 1.0 : 0.0); }

#define CSGEVAL_UNARY(NAME, F) \
  Value NAME(Interpreter& in, Context* call) { return unary<F>(in, call, #NAME); }
CSGEVAL_UNARY(abs, std::fabs)
CSGEVAL_UNARY(sign, sign_of)
CSGEVAL_UNARY(sin, g::sin_degrees)
CSGEVAL_UNARY(cos, g::cos_degrees)
CSGEVAL_UNARY(tan, g::tan_degrees)
CSGEVAL_UNARY(asin, g::asin_degrees)
CSGEVAL_UNARY(acos, g::acos_degrees)
CSGEVAL_UNARY(atan, g::atan_degrees)
CSGEVAL_UNARY(round, std::round)
CSGEVAL_UNARY(ceil, std::ceil)
CSGEVAL_UNARY(floor, std::floor)
CSGEVAL_UNARY(sqrt, std::sqrt)
CSGEVAL_UNARY(exp, std::exp)
CSGEVAL_UNARY(ln, std::log)
#undef CSGEVAL_UNARY

template <double (*F)(double, double)>
Value binary(Interpreter& in, Context* call, const char* name) {
  if (in.argument_count(call) != 2) {
    warn_argument_count(in, call, name);
    return Value();
  }
  const Value a = in.argument(call, 0), b = in.argument(call, 1);
  if (a.is_number() && b.is_number()) return F(a.number(), b.number());
  warn_argument_conversion(in, call, name);
  return Value();
}

double power_of(double a, double b) { return std::pow(a, b); }
Value atan2(Interpreter& in, Context* call) { return binary<g::atan2_degrees>(in, call, "atan2"); }
Value pow(Interpreter& in, Context* call) { return binary<power_of>(in, call, "pow"); }

Value log(Interpreter& in, Context* call) {
  const std::size_t n = in.argument_count(call);
  if (n != 1 && n != 2) {
    warn_argument_count(in, call, "log");
    return Value();
  }
  const Value v0 = in.argument(call, 0);
  if (v0.is_number()) {
    double base = 10.0, x = v0.number();
    if (n == 1) return std::log(x) / std::log(base);
    const Value v1 = in.argument(call, 1);
    if (v1.is_number()) return std::log(v1.number()) / std::log(x);
  }
  warn_argument_conversion(in, call, "log");
  return Value();
}

// min and max: of a non-empty vector, or of numbers (any other argument gives undef).
Value extremum(Interpreter& in, Context* call, const char* name, bool maximum) {
  const std::size_t n = in.argument_count(call);
  if (n == 0) {
    warn_argument_count(in, call, name);
    return Value();
  }
  const Value v0 = in.argument(call, 0);
  if (n == 1 && v0.is_vector() && !v0.vector().empty()) {
    const auto& items = v0.vector();
    std::size_t best = 0;
    for (std::size_t i = 1; i < items.size(); ++i)
      if (maximum ? less_than(items[best], items[i]) : less_than(items[i], items[best])) best = i;
    return items[best];
  }
  if (v0.is_number()) {
    double value = v0.number();
    for (std::size_t i = 1; i < n; ++i) {
      const Value v = in.argument(call, i);
      if (!v.is_number()) {
        warn_argument_conversion(in, call, name);
        return Value();
      }
      if (maximum ? v.number() > value : v.number() < value) value = v.number();
    }
    return value;
  }
  warn_argument_conversion(in, call, name);
  return Value();
}

Value len(Interpreter& in, Context* call) {
  if (in.argument_count(call) != 1) {
    warn_argument_count(in, call, "len");
    return Value();
  }
  const Value v = in.argument(call, 0);
  if (v.is_vector()) return double(v.vector().size());
  if (v.is_string()) return double(v.string_object().length());
  warn_argument_conversion(in, call, "len");
  return Value();
}

Value min(Interpreter& in, Context* call) { return extremum(in, call, "min", false); }
Value max(Interpreter& in, Context* call) { return extremum(in, call, "max", true); }

// hash_floating_point (linalg.cc): Python's numeric hash of a double, to seed rands().
uint32_t seed_of(double v) {
  constexpr int kBits = 31;
  constexpr uint32_t kModulus = (uint32_t(1) << kBits) - 1;
  if (!std::isfinite(v)) return std::isinf(v) ? uint32_t(v > 0 ? 314159 : -314159) : 0;
  int e;
  double m = std::frexp(v, &e);
  int sign = 1;
  if (m < 0) sign = -1, m = -m;
  uint32_t x = 0;
  while (m != 0) {
    x = ((x << 28) & kModulus) | x >> (kBits - 28);
    m *= 268435456.0;
    e -= 28;
    const uint32_t y = uint32_t(m);
    m -= y;
    x += y;
    if (x >= kModulus) x -= kModulus;
  }
  e = e >= 0 ? e % kBits : kBits - 1 - ((-1 - e) % kBits);
  x = ((x << e) & kModulus) | x >> (kBits - e);
  return x * uint32_t(sign);
}

// boost_numeric_cast<size_t>(d) for a non-negative count (above size_t: its maximum).
std::size_t to_count(double d) {
  if (d >= 18446744073709551616.0) return std::numeric_limits<std::size_t>::max();
  return std::size_t(d);
}

Value rands(Interpreter& in, Context* call) {
  ++in.impure_events;
  const std::size_t n = in.argument_count(call);
  if (n != 3 && n != 4) {
    warn_argument_count(in, call, "rands");
    return Value();
  }
  const Value v0 = in.argument(call, 0);
  if (!v0.is_number()) return Value();
  double low = v0.number();
  if (std::isinf(low) || std::isnan(low)) {
    in.warn(call->location, in.builtin_root.get(), "rands() range min cannot be infinite");
    low = -std::numeric_limits<double>::max() / 2;
    in.warn(Location{}, nullptr, "resetting to " + format_fixed(low));
  }
  const Value v1 = in.argument(call, 1);
  if (!v1.is_number()) return Value();
  double high = v1.number();
  if (std::isinf(high) || std::isnan(high)) {
    in.warn(call->location, in.builtin_root.get(), "rands() range max cannot be infinite");
    high = std::numeric_limits<double>::max() / 2;
    in.warn(Location{}, nullptr, "resetting to " + format_fixed(high));
  }
  if (high < low) std::swap(low, high);
  const Value v2 = in.argument(call, 2);
  if (!v2.is_number()) return Value();
  double count = std::abs(v2.number());
  if (std::isinf(count) || std::isnan(count)) {
    in.warn(call->location, in.builtin_root.get(), "rands() cannot create an infinite number of results");
    in.warn(Location{}, nullptr, "resetting number of results to 1");
    count = 1;
  }
  const std::size_t results = to_count(count);
  if (results > kMaxVectorSize) throw_too_large(in, call, "rands()");
  if (n > 3) {
    const Value v3 = in.argument(call, 3);
    if (!v3.is_number()) return Value();
    in.random.seed(seed_of(v3.number()));
  }
  std::vector<Value> out;
  out.reserve(results);
  if (low >= high) {
    for (std::size_t i = 0; i < results; ++i) out.push_back(low);
  } else {
    std::uniform_real_distribution<> distribution(low, high);
    for (std::size_t i = 0; i < results; ++i) out.push_back(distribution(in.random));
  }
  return out;
}

}  // namespace

extern const FunctionEntry kMathFunctions[] = {
    {"abs", abs},     {"sign", sign},   {"rands", rands}, {"min", min},     {"max", max},     {"sin", sin},
    {"cos", cos},     {"asin", asin},   {"acos", acos},   {"tan", tan},     {"atan", atan},   {"atan2", atan2},
    {"round", round}, {"ceil", ceil},   {"floor", floor}, {"pow", pow},     {"sqrt", sqrt},   {"exp", exp},
    {"log", log},     {"ln", ln},       {"len", len},     {nullptr, nullptr},
};

}  // namespace csgeval::scad
