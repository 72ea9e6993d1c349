#include "scad/value_operators.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "scad/utf8.hpp"

namespace csgeval::scad {

namespace {

Value undefined_operation(const Value& a, const char* op, const Value& b) {
  return Value::undef(std::string("undefined operation (") + a.type_name() + " " + op + " " + b.type_name() + ")");
}

// RangeType's comparisons (value.h): by begin, then step, then the number of values.
bool range_equal(const RangeObject& a, const RangeObject& b) {
  const uint32_t n1 = a.count(), n2 = b.count();
  if (n1 == 0) return n2 == 0;
  if (n2 == 0) return false;
  return &a == &b || (a.begin == b.begin && a.step == b.step && n1 == n2);
}

bool range_less(const RangeObject& a, const RangeObject& b, bool or_equal) {
  const uint32_t n1 = a.count(), n2 = b.count();
  if (n1 == 0) return or_equal ? true : 0 < n2;
  if (n2 == 0) return false;
  return a.begin < b.begin ||
         (a.begin == b.begin && (a.step < b.step || (a.step == b.step && (or_equal ? n1 <= n2 : n1 < n2))));
}

bool range_greater(const RangeObject& a, const RangeObject& b, bool or_equal) {
  const uint32_t n1 = a.count(), n2 = b.count();
  if (n2 == 0) return or_equal ? true : n1 > 0;
  if (n1 == 0) return false;
  return a.begin > b.begin ||
         (a.begin == b.begin && (a.step > b.step || (a.step == b.step && (or_equal ? n1 >= n2 : n1 > n2))));
}

// VectorType::operator<: lexicographic; an element pair without an order makes it undef.
Value vector_less(const std::vector<Value>& a, const std::vector<Value>& b) {
  std::size_t i = 0;
  for (; i < a.size() && i < b.size(); ++i) {
    Value t = less(a[i], b[i]);
    if (t.is_undef()) {
      t.add_reason("in vector comparison at index " + std::to_string(i));
      return t;
    }
    if (t.truthy()) return true;
    if (less(b[i], a[i]).truthy()) return false;
  }
  return i == a.size() && i != b.size();
}

enum class Order { kLess, kGreater, kLessEqual, kGreaterEqual };

Value compare(const Value& a, const Value& b, Order order) {
  static const char* kText[] = {"<", ">", "<=", ">="};
  const char* op = kText[int(order)];
  if (a.type() != b.type()) return undefined_operation(a, op, b);
  auto scalar = [&](auto x, auto y) -> Value {
    switch (order) {
      case Order::kLess: return x < y;
      case Order::kGreater: return x > y;
      case Order::kLessEqual: return x <= y;
      case Order::kGreaterEqual: return x >= y;
    }
    return false;
  };
  switch (a.type()) {
    case ValueType::kUndef: return Value::undef(std::string("operation undefined (undefined ") + op + " undefined)");
    case ValueType::kFunction: return Value::undef(std::string("operation undefined (function ") + op + " function)");
    case ValueType::kBool: return scalar(a.boolean(), b.boolean());
    case ValueType::kNumber: return scalar(a.number(), b.number());
    case ValueType::kString: return scalar(a.string(), b.string());
    case ValueType::kRange:
      switch (order) {
        case Order::kLess: return range_less(a.range(), b.range(), false);
        case Order::kGreater: return range_greater(a.range(), b.range(), false);
        case Order::kLessEqual: return range_less(a.range(), b.range(), true);
        case Order::kGreaterEqual: return range_greater(a.range(), b.range(), true);
      }
      return false;
    case ValueType::kVector: {
      const bool swap = order == Order::kGreater || order == Order::kLessEqual;
      Value t = swap ? vector_less(b.vector(), a.vector()) : vector_less(a.vector(), b.vector());
      if (order == Order::kLess || order == Order::kGreater || t.is_undef()) return t;
      return !t.truthy();
    }
  }
  return false;
}

}  // namespace

Value equal(const Value& a, const Value& b) {
  if (a.type() != b.type()) return false;
  switch (a.type()) {
    case ValueType::kUndef: return true;
    case ValueType::kBool: return a.boolean() == b.boolean();
    case ValueType::kNumber: return a.number() == b.number();
    case ValueType::kString: return a.string() == b.string();
    case ValueType::kRange: return range_equal(a.range(), b.range());
    case ValueType::kFunction: return a.identity() == b.identity();
    case ValueType::kVector: {
      const auto& x = a.vector();
      const auto& y = b.vector();
      for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
        if (!equal(x[i], y[i]).truthy()) return false;
      return x.size() == y.size();
    }
  }
  return false;
}

Value not_equal(const Value& a, const Value& b) {
  if (a.type() != b.type()) return true;
  if (a.is_number()) return a.number() != b.number();
  return !equal(a, b).truthy();
}

Value less(const Value& a, const Value& b) { return compare(a, b, Order::kLess); }
Value greater(const Value& a, const Value& b) { return compare(a, b, Order::kGreater); }
Value less_equal(const Value& a, const Value& b) { return compare(a, b, Order::kLessEqual); }
Value greater_equal(const Value& a, const Value& b) { return compare(a, b, Order::kGreaterEqual); }

Value plus(const Value& a, const Value& b) {
  if (a.is_number() && b.is_number()) return a.number() + b.number();
  if (a.is_vector() && b.is_vector()) {
    const auto& x = a.vector();
    const auto& y = b.vector();
    std::vector<Value> sum;
    sum.reserve(std::min(x.size(), y.size()));
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) sum.push_back(plus(x[i], y[i]));
    return sum;
  }
  return undefined_operation(a, "+", b);
}

Value minus(const Value& a, const Value& b) {
  if (a.is_number() && b.is_number()) return a.number() - b.number();
  if (a.is_vector() && b.is_vector()) {
    const auto& x = a.vector();
    const auto& y = b.vector();
    std::vector<Value> difference;
    difference.reserve(std::min(x.size(), y.size()));
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) difference.push_back(minus(x[i], y[i]));
    return difference;
  }
  return undefined_operation(a, "-", b);
}

Value divide(const Value& a, const Value& b) {
  if (a.is_number() && b.is_number()) return a.number() / b.number();
  if (a.is_vector() && b.is_number()) {
    std::vector<Value> out;
    for (const Value& x : a.vector()) out.push_back(divide(x, b));
    return out;
  }
  if (a.is_number() && b.is_vector()) {
    std::vector<Value> out;
    for (const Value& x : b.vector()) out.push_back(divide(a, x));
    return out;
  }
  return undefined_operation(a, "/", b);
}

Value modulo(const Value& a, const Value& b) {
  if (a.is_number() && b.is_number()) return std::fmod(a.number(), b.number());
  return undefined_operation(a, "%", b);
}

Value power(const Value& a, const Value& b) {
  if (a.is_number() && b.is_number()) return std::pow(a.number(), b.number());
  return undefined_operation(a, "^", b);
}

Value negate(const Value& a) {
  if (a.is_number()) return -a.number();
  if (a.is_vector()) {
    std::vector<Value> out;
    out.reserve(a.vector().size());
    for (const Value& x : a.vector()) out.push_back(negate(x));
    return out;
  }
  return Value::undef(std::string("undefined operation (-") + a.type_name() + ")");
}

namespace {

// convert_to_uint32: an index as OpenSCAD reads it (out of range or not finite: uint32 max).
uint32_t to_index(double d) {
  if (!std::isfinite(d) || d <= -1.0 || d >= 4294967296.0) return std::numeric_limits<uint32_t>::max();
  return uint32_t(d);
}

}  // namespace

Value subscript(const Value& a, const Value& i) {
  if (i.is_number()) {
    const uint32_t k = to_index(i.number());
    if (a.is_string()) {
      const std::string& s = a.string();
      if (k < s.size() && k < a.string_object().length()) return utf8_char_at(s, utf8_offset(s, k));
      return Value();
    }
    if (a.is_vector()) {
      if (k < a.vector().size()) return a.vector()[k];
      return Value::undef("index " + std::to_string(k) + " out of bounds for vector of size " +
                          std::to_string(a.vector().size()));
    }
    if (a.is_range()) {
      if (k == 0) return a.range().begin;
      if (k == 1) return a.range().step;
      if (k == 2) return a.range().end;
      return Value::undef("subscript operator only defined for indices 0-2 on range (begin,step,end)");
    }
  }
  return Value::undef(std::string("undefined operation ") + a.type_name() + "[" + i.type_name() + "]");
}

}  // namespace csgeval::scad
