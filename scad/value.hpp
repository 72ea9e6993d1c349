// OpenSCAD 2021.01's values (value.h): undef, bool, number, string, vector, range, function.
//
// A Value is 16 bytes: a type tag and a number, a bool or a pointer to an immutable, reference
// counted object (strings, vectors, ranges, functions; counts are not atomic: one evaluation runs
// on one thread). An undef may carry the reasons an operation gave none ("undefined operation
// (number + string)"), which the evaluator prints as OpenSCAD's warning and drops.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace csgeval::scad {

enum class ValueType : uint8_t { kUndef, kBool, kNumber, kString, kVector, kRange, kFunction };

struct HeapObject {
  uint32_t references = 1;
  virtual ~HeapObject() = default;
};

class Value;
struct StringObject;
struct VectorObject;
struct RangeObject;
struct FunctionObject;
struct UndefReasons;

class Value {
 public:
  Value() : type_(ValueType::kUndef), object_(nullptr) {}
  Value(bool b) : type_(ValueType::kBool), bits_(0) { boolean_ = b; }
  Value(double d) : type_(ValueType::kNumber), number_(d) {}
  Value(int) = delete;  // say double(...) explicitly
  Value(std::string s);
  Value(const char* s) : Value(std::string(s)) {}
  Value(std::vector<Value> items);
  static Value range(double begin, double step, double end);
  static Value function(FunctionObject* f);  // takes the reference
  // An undef that says why (OpenSCAD's Value::undef).
  static Value undef(std::string why);

  Value(const Value& o) : type_(o.type_), bits_(o.bits_) { retain(); }
  Value(Value&& o) noexcept : type_(o.type_), bits_(o.bits_) { o.type_ = ValueType::kUndef, o.object_ = nullptr; }
  Value& operator=(const Value& o) {
    if (this != &o) {
      Value copy(o);
      swap(copy);
    }
    return *this;
  }
  Value& operator=(Value&& o) noexcept {
    if (this != &o) {
      release();
      type_ = o.type_, bits_ = o.bits_;
      o.type_ = ValueType::kUndef, o.object_ = nullptr;
    }
    return *this;
  }
  ~Value() { release(); }
  void swap(Value& o) noexcept {
    std::swap(type_, o.type_);
    std::swap(bits_, o.bits_);
  }

  ValueType type() const { return type_; }
  bool is_undef() const { return type_ == ValueType::kUndef; }
  bool is_bool() const { return type_ == ValueType::kBool; }
  bool is_number() const { return type_ == ValueType::kNumber; }
  bool is_string() const { return type_ == ValueType::kString; }
  bool is_vector() const { return type_ == ValueType::kVector; }
  bool is_range() const { return type_ == ValueType::kRange; }
  bool is_function() const { return type_ == ValueType::kFunction; }

  bool boolean() const { return boolean_; }
  double number() const { return number_; }
  const std::string& string() const;
  const std::vector<Value>& vector() const;  // empty for a value that is no vector (toVector)
  const RangeObject& range() const;
  const FunctionObject& function() const;
  const StringObject& string_object() const;

  // The same value without an undef's reasons (OpenSCAD's clone()).
  Value plain() const { return type_ == ValueType::kUndef ? Value() : *this; }
  bool has_reasons() const { return type_ == ValueType::kUndef && object_ != nullptr; }
  // The reasons joined by "\n\t" (UndefType::toString), or "".
  std::string reasons() const;
  void add_reason(const std::string& why);

  // Value::toBool, toDouble (0 for a non-number), getDouble.
  bool truthy() const;
  double as_number() const { return type_ == ValueType::kNumber ? number_ : 0.0; }
  bool get_number(double& out) const {
    if (type_ != ValueType::kNumber) return false;
    out = number_;
    return true;
  }
  bool get_finite(double& out) const;
  bool get_vec2(double& x, double& y, bool ignore_infinite = false) const;
  bool get_vec3(double& x, double& y, double& z) const;
  bool get_vec3(double& x, double& y, double& z, double default_z) const;

  // typeName(): "undefined", "bool", "number", "string", "vector", "range", "function".
  const char* type_name() const;
  // toString (strings bare) and toEchoString (strings quoted, unescaped).
  std::string to_string() const;
  std::string to_echo_string() const;
  // toStream into `out`: strings in vectors are quoted.
  void append_to(std::string& out) const;
  // operator<< of a Value: strings quoted and escaped.
  std::string to_quoted_string() const;

  const void* identity() const { return object_; }

 private:
  void retain() const {
    if (type_ >= ValueType::kString || (type_ == ValueType::kUndef && object_)) ++object_->references;
  }
  void release() {
    if ((type_ >= ValueType::kString || type_ == ValueType::kUndef) && object_ && --object_->references == 0)
      destroy();
  }
  void destroy();

  ValueType type_;
  union {
    bool boolean_;
    double number_;
    HeapObject* object_;
    uint64_t bits_;
  };
};

// A string in OpenSCAD's quotes and escapes (value.cc: QuotedString): only \t \n \r " \\.
std::string quote_string(const std::string& s);

struct StringObject : HeapObject {
  explicit StringObject(std::string s) : text(std::move(s)) {}
  std::string text;
  mutable int64_t characters = -1;  // cached UTF-8 length
  std::size_t length() const;
};

struct VectorObject : HeapObject {
  std::vector<Value> items;
  ~VectorObject() override;
};

struct RangeObject : HeapObject {
  double begin = 0, step = 1, end = 0;
  // RangeType::numValues: how many values a loop takes (uint32 max for an endless range).
  uint32_t count() const;
  // The i-th value (begin + step * i, as RangeType's iterator computes it).
  double at(uint32_t i) const { return i == 0 ? begin : begin + step * double(i); }
};

struct UndefReasons : HeapObject {
  std::vector<std::string> reasons;
};

// More vector elements alive at once than this (16 bytes each: 2 GiB) stop the evaluation
// (OpenSCAD would exhaust the memory): Value throws TooManyValues when it would exceed it.
inline constexpr std::size_t kMaxLiveVectorElements = std::size_t(1) << 27;
struct TooManyValues {};

// OpenSCAD's MAX_RANGE_STEPS for module for loops and children(), and the list comprehension's.
inline constexpr uint32_t kMaxModuleRangeSteps = 10000;
inline constexpr uint32_t kMaxComprehensionRangeSteps = 1000000;

}  // namespace csgeval::scad
