// Multiplication (value.cc: multiply_visitor, multvecnum, multmatvec, multvecmat, multvecvec):
// number and vector scaling, dot products, matrix-vector and matrix-matrix products.
#include <string>

#include "scad/value_operators.hpp"

namespace csgeval::scad {

namespace {

std::string s(std::size_t n) { return std::to_string(n); }

Value scale(const std::vector<Value>& v, const Value& number, OperatorWarnings& warnings) {
  std::vector<Value> out;
  out.reserve(v.size());
  for (const Value& x : v) out.push_back(multiply(x, number, warnings));
  return out;
}

Value matrix_times_vector(const std::vector<Value>& m, const std::vector<Value>& v) {
  std::vector<Value> out;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (!m[i].is_vector() || m[i].vector().size() != v.size())
      return Value::undef("Matrix must be rectangular. Problem at row " + s(i));
    double sum = 0.0;
    const auto& row = m[i].vector();
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (!row[j].is_number())
        return Value::undef("Matrix must contain only numbers. Problem at row " + s(i) + ", col " + s(j));
      if (!v[j].is_number()) return Value::undef("Vector must contain only numbers. Problem at index " + s(j));
      sum += row[j].number() * v[j].number();
    }
    out.push_back(sum);
  }
  return out;
}

Value vector_times_matrix(const std::vector<Value>& v, const std::vector<Value>& m, OperatorWarnings& warnings) {
  std::vector<Value> out;
  const std::size_t columns = m[0].vector().size();
  for (std::size_t i = 0; i < columns; ++i) {
    double sum = 0.0;
    for (std::size_t j = 0; j < v.size(); ++j) {
      if (!m[j].is_vector() || m[j].vector().size() != columns) {
        warnings.push_back("Matrix must be rectangular. Problem at row " + s(j));
        return Value::undef("Matrix must be rectangular. Problem at row " + s(j));
      }
      if (!v[j].is_number()) {
        warnings.push_back("Vector must contain only numbers. Problem at index " + s(j));
        return Value::undef("Vector must contain only numbers. Problem at index " + s(j));
      }
      if (!m[j].vector()[i].is_number()) {
        warnings.push_back("Matrix must contain only numbers. Problem at row " + s(j) + ", col " + s(i));
        return Value::undef("Matrix must contain only numbers. Problem at row " + s(j) + ", col " + s(i));
      }
      sum += v[j].number() * m[j].vector()[i].number();
    }
    out.push_back(sum);
  }
  return out;
}

Value dot(const std::vector<Value>& a, const std::vector<Value>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_number() || !b[i].is_number())
      return Value::undef(std::string("undefined operation (") + a[i].type_name() + " * " + b[i].type_name() + ")");
    sum += a[i].number() * b[i].number();
  }
  return sum;
}

Value vectors(const std::vector<Value>& a, const std::vector<Value>& b, OperatorWarnings& warnings) {
  if (a.empty() || b.empty()) return Value::undef("Multiplication is undefined on empty vectors");
  const Value& a0 = a[0];
  const Value& b0 = b[0];
  if (a0.is_number()) {
    if (b0.is_number()) {
      if (a.size() == b.size()) return dot(a, b);
      return Value::undef("vector*vector requires matching lengths (" + s(a.size()) + " != " + s(b.size()) + ")");
    }
    if (b0.is_vector()) {
      if (a.size() == b.size()) return vector_times_matrix(a, b, warnings);
      return Value::undef("vector*matrix requires vector length to match matrix row count (" + s(a.size()) +
                          " != " + s(b.size()) + ")");
    }
  } else if (a0.is_vector()) {
    if (b0.is_number()) {
      if (a0.vector().size() == b.size()) return matrix_times_vector(a, b);
      return Value::undef("matrix*vector requires matrix column count to match vector length (" +
                          s(a0.vector().size()) + " != " + s(b.size()) + ")");
    }
    if (b0.is_vector()) {
      if (a0.vector().size() != b.size())
        return Value::undef("matrix*matrix requires left operand column count to match right operand row count (" +
                            s(a0.vector().size()) + " != " + s(b.size()) + ")");
      std::vector<Value> out;
      for (std::size_t i = 0; i < a.size(); ++i) {
        const auto& row = a[i].vector();
        if (row.size() != b.size())
          return Value::undef("matrix*matrix left operand row length does not match right operand row count (" +
                              s(row.size()) + " != " + s(b.size()) + ") at row " + s(i));
        Value r = vector_times_matrix(row, b, warnings);
        if (r.is_undef()) {
          r.add_reason("while processing left operand at row " + s(i));
          return r;
        }
        out.push_back(std::move(r));
      }
      return out;
    }
  }
  return Value::undef(std::string("undefined vector*vector multiplication where first elements are types ") +
                      a0.type_name() + " and " + b0.type_name());
}

}  // namespace

Value multiply(const Value& a, const Value& b, OperatorWarnings& warnings) {
  if (a.is_number() && b.is_number()) return a.number() * b.number();
  if (a.is_number() && b.is_vector()) return scale(b.vector(), a, warnings);
  if (a.is_vector() && b.is_number()) return scale(a.vector(), b, warnings);
  if (a.is_vector() && b.is_vector()) return vectors(a.vector(), b.vector(), warnings);
  return Value::undef(std::string("undefined operation (") + a.type_name() + " * " + b.type_name() + ")");
}

}  // namespace csgeval::scad
