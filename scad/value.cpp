#include "scad/value.hpp"

#include <cmath>
#include <limits>

#include "scad/context.hpp"
#include "scad/function_value.hpp"
#include "scad/number_format.hpp"
#include "scad/utf8.hpp"

namespace csgeval::scad {

Value::Value(std::string s) : type_(ValueType::kString), object_(new StringObject(std::move(s))) {}

namespace {
thread_local std::size_t live_vector_elements = 0;
}  // namespace

Value::Value(std::vector<Value> items) : type_(ValueType::kVector) {
  if (live_vector_elements + items.size() > kMaxLiveVectorElements) {
    type_ = ValueType::kUndef;
    object_ = nullptr;
    throw TooManyValues{};
  }
  auto* v = new VectorObject;
  live_vector_elements += items.size();
  v->items = std::move(items);
  object_ = v;
}

VectorObject::~VectorObject() { live_vector_elements -= items.size(); }

Value Value::range(double begin, double step, double end) {
  auto* r = new RangeObject;
  r->begin = begin, r->step = step, r->end = end;
  Value v;
  v.type_ = ValueType::kRange;
  v.object_ = r;
  return v;
}

Value Value::function(FunctionObject* f) {
  Value v;
  v.type_ = ValueType::kFunction;
  v.object_ = f;
  return v;
}

Value Value::undef(std::string why) {
  auto* u = new UndefReasons;
  u->reasons.push_back(std::move(why));
  Value v;
  v.object_ = u;
  return v;
}

void Value::destroy() {
  // Long vectors of vectors are freed without deep recursion: children whose last reference we
  // hold are moved to a work list first.
  if (type_ == ValueType::kVector) {
    std::vector<HeapObject*> work{object_};
    while (!work.empty()) {
      HeapObject* o = work.back();
      work.pop_back();
      if (auto* v = static_cast<VectorObject*>(o)) {
        for (Value& item : v->items)
          if (item.type_ == ValueType::kVector && item.object_->references == 1) {
            work.push_back(item.object_);
            item.type_ = ValueType::kUndef, item.object_ = nullptr;
          }
      }
      delete o;
    }
    return;
  }
  delete object_;
}

namespace {
const std::vector<Value> kNoItems;
const std::string kNoText;
}  // namespace

const std::string& Value::string() const { return is_string() ? static_cast<StringObject*>(object_)->text : kNoText; }
const StringObject& Value::string_object() const { return *static_cast<StringObject*>(object_); }
const std::vector<Value>& Value::vector() const {
  return is_vector() ? static_cast<VectorObject*>(object_)->items : kNoItems;
}
const RangeObject& Value::range() const { return *static_cast<RangeObject*>(object_); }
const FunctionObject& Value::function() const { return *static_cast<FunctionObject*>(object_); }

std::size_t StringObject::length() const {
  if (characters < 0) characters = int64_t(utf8_length(text));
  return std::size_t(characters);
}

std::string Value::reasons() const {
  if (!has_reasons()) return "";
  std::string out;
  for (const std::string& r : static_cast<UndefReasons*>(object_)->reasons) {
    if (!out.empty()) out += "\n\t";
    out += r;
  }
  return out;
}

void Value::add_reason(const std::string& why) {
  if (has_reasons()) static_cast<UndefReasons*>(object_)->reasons.push_back(why);
}

bool Value::truthy() const {
  switch (type_) {
    case ValueType::kUndef: return false;
    case ValueType::kBool: return boolean_;
    case ValueType::kNumber: return number_ != 0;
    case ValueType::kString: return !string().empty();
    case ValueType::kVector: return !vector().empty();
    case ValueType::kRange:
    case ValueType::kFunction: return true;
  }
  return false;
}

bool Value::get_finite(double& out) const {
  if (!is_number() || !std::isfinite(number_)) return false;
  out = number_;
  return true;
}

bool Value::get_vec2(double& x, double& y, bool ignore_infinite) const {
  if (!is_vector() || vector().size() != 2) return false;
  double rx, ry;
  const auto& v = vector();
  const bool ok = ignore_infinite ? (v[0].get_finite(rx) && v[1].get_finite(ry)) : (v[0].get_number(rx) && v[1].get_number(ry));
  if (ok) x = rx, y = ry;
  return ok;
}

bool Value::get_vec3(double& x, double& y, double& z) const {
  if (!is_vector() || vector().size() != 3) return false;
  const auto& v = vector();
  return v[0].get_number(x) && v[1].get_number(y) && v[2].get_number(z);
}

bool Value::get_vec3(double& x, double& y, double& z, double default_z) const {
  if (!is_vector()) return false;
  const auto& v = vector();
  if (v.size() == 2) {
    get_vec2(x, y);
    z = default_z;
    return true;
  }
  if (v.size() != 3) return false;
  return v[0].get_number(x) && v[1].get_number(y) && v[2].get_number(z);
}

const char* Value::type_name() const {
  switch (type_) {
    case ValueType::kUndef: return "undefined";
    case ValueType::kBool: return "bool";
    case ValueType::kNumber: return "number";
    case ValueType::kString: return "string";
    case ValueType::kVector: return "vector";
    case ValueType::kRange: return "range";
    case ValueType::kFunction: return "function";
  }
  return "?";
}

void Value::append_to(std::string& out) const {
  switch (type_) {
    case ValueType::kUndef: out += "undef"; return;
    case ValueType::kBool: out += boolean_ ? "true" : "false"; return;
    case ValueType::kNumber: append_number(out, number_); return;
    case ValueType::kString:
      out += '"';
      out += string();
      out += '"';
      return;
    case ValueType::kVector: {
      out += '[';
      const char* separator = "";
      for (const Value& item : vector()) {
        out += separator;
        item.append_to(out);
        separator = ", ";
      }
      out += ']';
      return;
    }
    case ValueType::kRange:
      out += '[';
      append_number(out, range().begin);
      out += " : ";
      append_number(out, range().step);
      out += " : ";
      append_number(out, range().end);
      out += ']';
      return;
    case ValueType::kFunction: out += function_text(function()); return;
  }
}

std::string Value::to_string() const {
  if (is_string()) return string();
  std::string out;
  append_to(out);
  return out;
}

std::string Value::to_echo_string() const {
  std::string out;
  append_to(out);
  return out;
}

std::string Value::to_quoted_string() const { return is_string() ? quote_string(string()) : to_string(); }

std::string quote_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      default: out += c;
    }
  }
  return out + '"';
}

uint32_t RangeObject::count() const {
  constexpr uint32_t kMax = std::numeric_limits<uint32_t>::max();
  if (std::isnan(begin) || std::isnan(end) || std::isnan(step)) return 0;
  if (step < 0 ? begin < end : begin > end) return 0;
  if (begin == end || std::isinf(step)) return 1;
  if (std::isinf(begin) || std::isinf(end) || step == 0) return kMax;
  const double steps = std::nextafter((end - begin) / step, double(kMax));
  // The conversion as x86-64 code does it (through a 64-bit integer): large counts wrap.
  const uint32_t n = steps < 9.2e18 ? uint32_t(uint64_t(int64_t(steps))) : 0;
  return n == kMax ? kMax : n + 1;
}

}  // namespace csgeval::scad
