// OpenSCAD 2021.01's operators on values (value.cc's visitors): what each pair of types gives, and
// the undef (with its reason) for the pairs that have no meaning.
#pragma once

#include <string>
#include <vector>

#include "scad/value.hpp"

namespace csgeval::scad {

// Warnings an operator prints itself (vector * matrix), besides the undef it returns.
using OperatorWarnings = std::vector<std::string>;

Value equal(const Value& a, const Value& b);      // never undef
Value not_equal(const Value& a, const Value& b);  // never undef
Value less(const Value& a, const Value& b);
Value greater(const Value& a, const Value& b);
Value less_equal(const Value& a, const Value& b);
Value greater_equal(const Value& a, const Value& b);

Value plus(const Value& a, const Value& b);
Value minus(const Value& a, const Value& b);
Value multiply(const Value& a, const Value& b, OperatorWarnings& warnings);
Value divide(const Value& a, const Value& b);
Value modulo(const Value& a, const Value& b);
Value power(const Value& a, const Value& b);
Value negate(const Value& a);
// a[i]: a string's character, a vector's element, a range's begin/step/end.
Value subscript(const Value& a, const Value& i);

// Value::cmp_less (min/max of a vector).
inline bool less_than(const Value& a, const Value& b) { return less(a, b).truthy(); }

}  // namespace csgeval::scad
