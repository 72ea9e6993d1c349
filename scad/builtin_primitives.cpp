// The primitives (primitives.cc): cube, sphere, cylinder, polyhedron, square, circle, polygon,
// with OpenSCAD's defaults, argument conversions and warnings.
#include <string>

#include "scad/builtin_functions.hpp"
#include "scad/builtin_names.hpp"
#include "scad/node_builder.hpp"

namespace csgeval::scad {

namespace {

using Scoped = Interpreter::Scoped;
constexpr double kMinimumAngleOrSize = 0.01;  // F_MINIMUM

struct Resolution {
  double fn, fs, fa;
};

Resolution resolution(Interpreter& in, const Instantiation& inst, Context* c) {
  Resolution r;
  r.fn = in.lookup(c, in.names().fn, false, Location{}).as_number();
  r.fs = in.lookup(c, in.names().fs, false, Location{}).as_number();
  r.fa = in.lookup(c, in.names().fa, false, Location{}).as_number();
  if (r.fs < kMinimumAngleOrSize) {
    in.warn(inst.location, in.builtin_root.get(), "$fs too small - clamping to " + format_fixed(kMinimumAngleOrSize));
    r.fs = kMinimumAngleOrSize;
  }
  if (r.fa < kMinimumAngleOrSize) {
    in.warn(inst.location, in.builtin_root.get(), "$fa too small - clamping to " + format_fixed(kMinimumAngleOrSize));
    r.fa = kMinimumAngleOrSize;
  }
  return r;
}

const Value& get(Interpreter& in, Context* c, const char* name, bool silent = false) {
  return in.lookup(c, in.names().get(name), silent, Location{});
}

// lookup_radius: the diameter wins over the radius (with a warning when both are numbers).
Value radius(Interpreter& in, const Instantiation& inst, Context* c, const char* d_name, const char* r_name) {
  const Value& d = get(in, c, d_name, true);
  const Value& r = get(in, c, r_name, true);
  if (d.is_number()) {
    if (r.is_number())
      in.warn(inst.location, in.builtin_root.get(),
              std::string("Ignoring radius variable '") + r_name + "' as diameter '" + d_name + "' is defined too.");
    return d.number() / 2.0;
  }
  return r.is_number() ? r : Value();
}

double convexity(Interpreter& in, Context* c) {
  const int v = int(get(in, c, "convexity", true).as_number());
  return double(v < 1 ? 1 : v);
}

// The setup every primitive shares: the child warning, the parameters, $fn/$fs/$fa.
struct Primitive {
  Primitive(Interpreter& in, const Instantiation& inst, Context* call, const char* name, const AssignmentList& parameters,
            const AssignmentList* optional)
      : c(in, ContextKind::kPlain, in.builtin_root.get()) {
    if (!inst.scope.empty())
      in.warn(inst.location, in.builtin_root.get(), std::string("module ") + name + "() does not support child modules");
    in.set_variables(c.get(), call, parameters, optional);
    res = resolution(in, inst, c.get());
  }
  Scoped c;
  Resolution res;
};

std::optional<Node> cube(Interpreter& in, const Instantiation& inst, Context* call) {
  Primitive p(in, inst, call, "cube", in.names().parameters("cube", {"size", "center"}), nullptr);
  double x = 1, y = 1, z = 1;
  bool center = false;
  const Value& size = get(in, p.c.get(), "size");
  if (!size.is_undef()) {
    bool converted = size.get_number(x);
    converted |= size.get_number(y);
    converted |= size.get_number(z);
    converted |= size.get_vec3(x, y, z);
    if (!converted)
      in.warn(inst.location, in.builtin_root.get(),
              "Unable to convert cube(size=" + size.to_echo_string() + ", ...) parameter to a number or a vec3 of numbers");
  }
  const Value& c = get(in, p.c.get(), "center");
  if (c.is_bool()) center = c.boolean();
  return NodeBuilder("cube", inst).arg("size", {x, y, z}).arg("center", center).build();
}

std::optional<Node> sphere(Interpreter& in, const Instantiation& inst, Context* call) {
  Primitive p(in, inst, call, "sphere", in.names().parameters("sphere", {"r"}),
              &in.names().parameters("sphere/optional", {"d"}));
  double r = 1;
  const Value v = radius(in, inst, p.c.get(), "d", "r");
  if (v.is_number()) r = v.number();
  return NodeBuilder("sphere", inst).resolution(p.res.fn, p.res.fa, p.res.fs).arg("r", r).build();
}

std::optional<Node> cylinder(Interpreter& in, const Instantiation& inst, Context* call) {
  Primitive p(in, inst, call, "cylinder", in.names().parameters("cylinder", {"h", "r1", "r2", "center"}),
              &in.names().parameters("cylinder/optional", {"r", "d", "d1", "d2"}));
  double h = 1, r1 = 1, r2 = 1;
  bool center = false;
  const Value& hv = get(in, p.c.get(), "h");
  if (hv.is_number()) h = hv.number();
  const Value r = radius(in, inst, p.c.get(), "d", "r");
  const Value v1 = radius(in, inst, p.c.get(), "d1", "r1");
  const Value v2 = radius(in, inst, p.c.get(), "d2", "r2");
  if (r.is_number() && (v1.is_number() || v2.is_number()))
    in.warn(inst.location, in.builtin_root.get(), "Cylinder parameters ambiguous");
  if (r.is_number()) r1 = r2 = r.number();
  if (v1.is_number()) r1 = v1.number();
  if (v2.is_number()) r2 = v2.number();
  const Value& c = get(in, p.c.get(), "center");
  if (c.is_bool()) center = c.boolean();
  return NodeBuilder("cylinder", inst)
      .resolution(p.res.fn, p.res.fa, p.res.fs)
      .arg("h", h)
      .arg("r1", r1)
      .arg("r2", r2)
      .arg("center", center)
      .build();
}

std::optional<Node> polyhedron(Interpreter& in, const Instantiation& inst, Context* call) {
  Primitive p(in, inst, call, "polyhedron", in.names().parameters("polyhedron", {"points", "faces", "convexity"}),
              &in.names().parameters("polyhedron/optional", {"triangles"}));
  const Value points = get(in, p.c.get(), "points");
  Value faces = get(in, p.c.get(), "faces");
  if (faces.is_undef()) {
    faces = get(in, p.c.get(), "triangles", true);
    if (!faces.is_undef())
      in.message(MessageGroup::kDeprecated, Location{}, nullptr,
                 "polyhedron(triangles=[]) will be removed in future releases. Use polyhedron(faces=[]) instead.");
  }
  return NodeBuilder("polyhedron", inst)
      .arg("points", points)
      .arg("faces", faces)
      .arg("convexity", convexity(in, p.c.get()))
      .build();
}

std::optional<Node> square(Interpreter& in, const Instantiation& inst, Context* call) {
  Primitive p(in, inst, call, "square", in.names().parameters("square", {"size", "center"}), nullptr);
  double x = 1, y = 1;
  bool center = false;
  const Value& size = get(in, p.c.get(), "size");
  if (!size.is_undef()) {
    bool converted = size.get_number(x);
    converted |= size.get_number(y);
    converted |= size.get_vec2(x, y);
    if (!converted)
      in.warn(inst.location, in.builtin_root.get(),
              "Unable to convert square(size=" + size.to_echo_string() + ", ...) parameter to a number or a vec2 of numbers");
  }
  const Value& c = get(in, p.c.get(), "center");
  if (c.is_bool()) center = c.boolean();
  return NodeBuilder("square", inst).arg("size", {x, y}).arg("center", center).build();
}

std::optional<Node> circle(Interpreter& in, const Instantiation& inst, Context* call) {
  Primitive p(in, inst, call, "circle", in.names().parameters("circle", {"r"}),
              &in.names().parameters("circle/optional", {"d"}));
  double r = 1;
  const Value v = radius(in, inst, p.c.get(), "d", "r");
  if (v.is_number()) r = v.number();
  return NodeBuilder("circle", inst).resolution(p.res.fn, p.res.fa, p.res.fs).arg("r", r).build();
}

std::optional<Node> polygon(Interpreter& in, const Instantiation& inst, Context* call) {
  Primitive p(in, inst, call, "polygon", in.names().parameters("polygon", {"points", "paths", "convexity"}), nullptr);
  const Value points = get(in, p.c.get(), "points");
  const Value paths = get(in, p.c.get(), "paths");
  return NodeBuilder("polygon", inst)
      .arg("points", points)
      .arg("paths", paths)
      .arg("convexity", convexity(in, p.c.get()))
      .build();
}

}  // namespace

extern const ModuleEntry kPrimitiveModules[] = {
    {"cube", cube},     {"sphere", sphere}, {"cylinder", cylinder}, {"polyhedron", polyhedron},
    {"square", square}, {"circle", circle}, {"polygon", polygon},   {nullptr, nullptr},
};

}  // namespace csgeval::scad
