// The transformations (transform.cc): scale, rotate, mirror, translate, multmatrix, each a
// multmatrix node. The matrices are built with Eigen, with the operations OpenSCAD uses, so that
// every entry is the same double as in OpenSCAD 2021.01 (before its .csg export rounds them).
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "engine/geometry/degree_trig.hpp"
#include "scad/builtin_functions.hpp"
#include "scad/builtin_names.hpp"
#include "scad/node_builder.hpp"

namespace csgeval::scad {

namespace {

using Scoped = Interpreter::Scoped;
using geometry::cos_degrees;
using geometry::sin_degrees;

// degree_trig.cc: angle_axis_degrees.
Eigen::Matrix3d angle_axis_degrees(double a, const Eigen::Vector3d& v) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  const double s = sin_degrees(a), c = cos_degrees(a);
  const double n = v.squaredNorm();
  if (n > 0) {
    const Eigen::Vector3d cv = v * ((1 - c) / n);
    const Eigen::Vector3d us = v.normalized() * s;
    m << cv[0] * v[0] + c, cv[1] * v[0] - us[2], cv[2] * v[0] + us[1],  //
        cv[0] * v[1] + us[2], cv[1] * v[1] + c, cv[2] * v[1] - us[0],    //
        cv[0] * v[2] - us[1], cv[1] * v[2] + us[0], cv[2] * v[2] + c;
  }
  return m;
}

void warn(Interpreter& in, const Instantiation& inst, const std::string& text) {
  in.warn(inst.location, in.builtin_root.get(), text);
}

Eigen::Matrix4d scale(Interpreter& in, const Instantiation& inst, const Value& v) {
  Eigen::Vector3d s(1, 1, 1);
  if (!v.get_vec3(s[0], s[1], s[2], 1.0)) {
    double d;
    if (v.get_number(d)) s.setConstant(d);
    else warn(in, inst, "Unable to convert scale(" + v.to_echo_string() + ") parameter to a number, a vec3 or vec2 of numbers or a number");
  }
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.scale(s);
  return t.matrix();
}

// rotate(a = [x, y, z]): about x, then y, then z. A component that is no number leaves the angle
// read before it in place, as OpenSCAD's fall-through switch does.
Eigen::Matrix3d rotation_by_angles(const std::vector<Value>& angles, bool& ok) {
  double sx = 0, sy = 0, sz = 0, cx = 1, cy = 1, cz = 1, a = 0.0;
  ok = true;
  const std::size_t n = angles.size();
  if (n > 3) ok = false;
  auto read = [&](std::size_t i, double& s, double& c) {
    ok &= angles[i].get_number(a);
    ok &= !std::isinf(a) && !std::isnan(a);
    s = sin_degrees(a);
    c = cos_degrees(a);
  };
  if (n >= 3) read(2, sz, cz);
  if (n >= 2) read(1, sy, cy);
  if (n >= 1) read(0, sx, cx);
  Eigen::Matrix3d m;
  m << cy * cz, cz * sx * sy - cx * sz, cx * cz * sy + sx * sz,  //
      cy * sz, cx * cz + sx * sy * sz, -cz * sx + cx * sy * sz,   //
      -sy, cy * sx, cx * cy;
  return m;
}

Eigen::Matrix4d rotate(Interpreter& in, const Instantiation& inst, const Value& a, const Value& v) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (a.is_vector()) {
    bool ok;
    const Eigen::Matrix3d m = rotation_by_angles(a.vector(), ok);
    if (ok) {
      if (!v.is_undef())
        warn(in, inst, "When parameter a is supplied as vector, v is ignored rotate(a=" + a.to_echo_string() +
                           ", v=" + v.to_echo_string() + ")");
    } else if (!v.is_undef()) {
      warn(in, inst, "Problem converting rotate(a=" + a.to_echo_string() + ", v=" + v.to_echo_string() + ") parameter");
    } else {
      warn(in, inst, "Problem converting rotate(a=" + a.to_echo_string() + ") parameter");
    }
    t.rotate(m);
    return t.matrix();
  }
  double angle = 0.0;
  bool angle_ok = a.get_number(angle);
  angle_ok &= !std::isinf(angle) && !std::isnan(angle);
  Eigen::Vector3d axis(0, 0, 1);
  const bool axis_ok = v.get_vec3(axis[0], axis[1], axis[2], 0.0);
  t.rotate(angle_axis_degrees(angle_ok ? angle : 0, axis));
  if (!v.is_undef() && !axis_ok) {
    if (angle_ok) warn(in, inst, "Problem converting rotate(..., v=" + v.to_echo_string() + ") parameter");
    else warn(in, inst, "Problem converting rotate(a=" + a.to_echo_string() + ", v=" + v.to_echo_string() + ") parameter");
  } else if (!angle_ok) {
    warn(in, inst, "Problem converting rotate(a=" + a.to_echo_string() + ") parameter");
  }
  return t.matrix();
}

Eigen::Matrix4d mirror(Interpreter& in, const Instantiation& inst, const Value& v) {
  double x = 1.0, y = 0.0, z = 0.0;
  if (!v.get_vec3(x, y, z, 0.0))
    warn(in, inst, "Unable to convert mirror(" + v.to_echo_string() + ") parameter to a vec3 or vec2 of numbers");
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (x != 0.0 || y != 0.0 || z != 0.0) {
    const double a = x * x + y * y + z * z;
    m << 1 - 2 * x * x / a, -2 * y * x / a, -2 * z * x / a, 0,  //
        -2 * x * y / a, 1 - 2 * y * y / a, -2 * z * y / a, 0,   //
        -2 * x * z / a, -2 * y * z / a, 1 - 2 * z * z / a, 0,   //
        0, 0, 0, 1;
  }
  return m;
}

Eigen::Matrix4d translate(Interpreter& in, const Instantiation& inst, const Value& v) {
  Eigen::Vector3d d(0, 0, 0);
  bool ok = v.get_vec3(d[0], d[1], d[2], 0.0);
  ok &= std::isfinite(d[0]) && std::isfinite(d[1]) && std::isfinite(d[2]);
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (ok) t.translate(d);
  else warn(in, inst, "Unable to convert translate(" + v.to_echo_string() + ") parameter to a vec3 or vec2 of numbers");
  return t.matrix();
}

Eigen::Matrix4d multmatrix(const Value& v) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (!v.is_vector()) return m;
  const auto& rows = v.vector();
  for (std::size_t i = 0; i < std::min<std::size_t>(rows.size(), 4); ++i) {
    const auto& row = rows[i].vector();
    for (std::size_t j = 0; j < std::min<std::size_t>(row.size(), 4); ++j) row[j].get_number(m(long(i), long(j)));
  }
  const double w = m(3, 3);
  if (w != 1.0) m = m / w;
  return m;
}

enum class Kind { kScale, kRotate, kMirror, kTranslate, kMultmatrix };

std::optional<Node> transform(Interpreter& in, const Instantiation& inst, Context* call, Kind kind) {
  const AssignmentList& parameters =
      kind == Kind::kRotate ? in.names().parameters("rotate", {"a", "v"})
      : kind == Kind::kMultmatrix ? in.names().parameters("multmatrix", {"m"})
                                  : in.names().parameters("v", {"v"});
  Scoped c(in, ContextKind::kPlain, in.builtin_root.get());
  in.set_variables(c.get(), call, parameters);
  in.apply_scope(inst.scope, call);
  auto get = [&](const char* name) -> const Value& { return in.lookup(c.get(), in.names().get(name), false, Location{}); };
  Eigen::Matrix4d m;
  switch (kind) {
    case Kind::kScale: m = scale(in, inst, get("v")); break;
    case Kind::kRotate: m = rotate(in, inst, get("a"), get("v")); break;
    case Kind::kMirror: m = mirror(in, inst, get("v")); break;
    case Kind::kTranslate: m = translate(in, inst, get("v")); break;
    case Kind::kMultmatrix: m = multmatrix(get("m")); break;
  }
  parser::Value::Vector rows;
  for (int i = 0; i < 4; ++i) {
    parser::Value::Vector row;
    for (int j = 0; j < 4; ++j) row.push_back(parser::Value(m(i, j)));
    rows.push_back(parser::Value(std::move(row)));
  }
  Node node{"multmatrix", {}, {}, &inst};
  node.arguments.push_back(parser::Argument{"", parser::Value(std::move(rows)), {}});
  node.children = in.instantiate_children(inst.scope, call);
  return node;
}

std::optional<Node> scale_module(Interpreter& in, const Instantiation& i, Context* c) { return transform(in, i, c, Kind::kScale); }
std::optional<Node> rotate_module(Interpreter& in, const Instantiation& i, Context* c) { return transform(in, i, c, Kind::kRotate); }
std::optional<Node> mirror_module(Interpreter& in, const Instantiation& i, Context* c) { return transform(in, i, c, Kind::kMirror); }
std::optional<Node> translate_module(Interpreter& in, const Instantiation& i, Context* c) {
  return transform(in, i, c, Kind::kTranslate);
}
std::optional<Node> multmatrix_module(Interpreter& in, const Instantiation& i, Context* c) {
  return transform(in, i, c, Kind::kMultmatrix);
}

}  // namespace

extern const ModuleEntry kTransformModules[] = {
    {"scale", scale_module},         {"rotate", rotate_module},         {"mirror", mirror_module},
    {"translate", translate_module}, {"multmatrix", multmatrix_module}, {nullptr, nullptr},
};

}  // namespace csgeval::scad
