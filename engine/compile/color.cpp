#include "engine/compile/color.hpp"

#include <cctype>

namespace csgeval::compile {

namespace {

std::optional<Rgba> from_vector(const parser::Value::Vector& v) {
  if (v.size() < 3 || v.size() > 4) return std::nullopt;
  Rgba c{0, 0, 0, 1};
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number()) return std::nullopt;
    c[i] = float(v[i].number());
  }
  return c;
}

// OpenSCAD's color("#...") forms.
std::optional<Rgba> from_hex(const std::string& s) {
  if (s.empty() || s[0] != '#') return std::nullopt;
  const std::string h = s.substr(1);
  for (char ch : h)
    if (!std::isxdigit(static_cast<unsigned char>(ch))) return std::nullopt;
  const size_t digits = (h.size() == 3 || h.size() == 4) ? 1 : (h.size() == 6 || h.size() == 8) ? 2 : 0;
  if (digits == 0) return std::nullopt;
  Rgba c{0, 0, 0, 1};
  for (size_t i = 0; i * digits < h.size(); ++i) {
    const int value = std::stoi(h.substr(i * digits, digits), nullptr, 16);
    c[i] = float(digits == 1 ? value * 17 : value) / 255.0f;
  }
  return c;
}

}  // namespace

std::optional<Rgba> color_of(const parser::Node& node) {
  const parser::Argument* c = node.find("c");
  if (!c && !node.arguments.empty() && node.arguments[0].name.empty()) c = &node.arguments[0];
  std::optional<Rgba> color;
  if (c && c->value.is_vector()) color = from_vector(c->value.vector());
  else if (c && c->value.is_string()) color = from_hex(c->value.string());
  if (const parser::Argument* a = node.find("alpha"); color && a && a->value.is_number())
    (*color)[3] = float(a->value.number());
  return color;
}

}  // namespace csgeval::compile
