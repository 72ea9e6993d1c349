// The operations on children (csgops.cc, GroupModule.cc, render.cc, color.cc, cgaladv.cc,
// projection.cc, offset.cc): union, difference, intersection, group, render, color, hull,
// minkowski, resize, projection, offset.
#include <cstdio>
#include <string>

#include "scad/builtin_functions.hpp"
#include "scad/builtin_names.hpp"
#include "scad/color_names.hpp"
#include "scad/node_builder.hpp"

namespace csgeval::scad {

namespace {

using Scoped = Interpreter::Scoped;

const Value& get(Interpreter& in, Context* c, const char* name, bool silent) {
  return in.lookup(c, in.names().get(name), silent, Location{});
}

// A node whose only parameters are its children (CsgModule, GroupModule).
std::optional<Node> plain(Interpreter& in, const Instantiation& inst, Context* call, const char* name) {
  in.apply_scope(inst.scope, call);
  Node node{name, {}, {}, &inst};
  node.children = in.instantiate_children(inst.scope, call);
  return node;
}

std::optional<Node> union_module(Interpreter& in, const Instantiation& i, Context* c) { return plain(in, i, c, "union"); }
std::optional<Node> difference(Interpreter& in, const Instantiation& i, Context* c) { return plain(in, i, c, "difference"); }
std::optional<Node> intersection(Interpreter& in, const Instantiation& i, Context* c) { return plain(in, i, c, "intersection"); }
std::optional<Node> group(Interpreter& in, const Instantiation& inst, Context* call) {
  Node node{"group", {}, {}, &inst};
  in.apply_scope(inst.scope, call);
  node.children = in.instantiate_children(inst.scope, call);
  return node;
}

// The pattern of most modules with parameters: a context for them, then the child scope's
// assignments, then the node's values, then the children.
struct WithParameters {
  WithParameters(Interpreter& in, const Instantiation& inst, Context* call, const AssignmentList& parameters,
                 const AssignmentList* optional = nullptr)
      : c(in, ContextKind::kPlain, in.builtin_root.get()) {
    in.set_variables(c.get(), call, parameters, optional);
    in.apply_scope(inst.scope, call);
  }
  Scoped c;
};

std::optional<Node> render(Interpreter& in, const Instantiation& inst, Context* call) {
  WithParameters p(in, inst, call, in.names().parameters("render", {"convexity"}));
  int convexity = 1;
  const Value& v = get(in, p.c.get(), "convexity", false);
  if (v.is_number()) convexity = int(v.number());
  return NodeBuilder("render", inst).arg("convexity", double(convexity)).children(in.instantiate_children(inst.scope, call)).build();
}

std::optional<Node> color(Interpreter& in, const Instantiation& inst, Context* call) {
  WithParameters p(in, inst, call, in.names().parameters("color", {"c", "alpha"}));
  float rgba[4] = {-1.0f, -1.0f, -1.0f, 1.0f};
  const Value& v = get(in, p.c.get(), "c", false);
  if (v.is_vector()) {
    for (std::size_t i = 0; i < 4; ++i) {
      rgba[i] = i < v.vector().size() ? float(v.vector()[i].as_number()) : 1.0f;
      if (rgba[i] > 1 || rgba[i] < 0) {
        char text[128];
        std::snprintf(text, sizeof text, "color() expects numbers between 0.0 and 1.0. Value of %.1f is out of range",
                      double(rgba[i]));
        in.warn(inst.location, in.builtin_root.get(), text);
      }
    }
  } else if (v.is_string()) {
    std::string name = v.string();
    for (char& ch : name) ch = char(std::tolower((unsigned char)ch));
    if (!named_color(name, rgba) && !hex_color(name, rgba)) {
      in.warn(inst.location, in.builtin_root.get(), "Unable to parse color \"" + name + "\"");
      in.message(MessageGroup::kPlain, Location{}, nullptr, "Please see https://en.wikipedia.org/wiki/Web_colors");
    }
  }
  const Value& alpha = get(in, p.c.get(), "alpha", false);
  if (alpha.is_number()) rgba[3] = float(alpha.number());
  Node node{"color", {}, {}, &inst};
  parser::Value::Vector channels;
  for (float f : rgba) channels.push_back(parser::Value(double(f)));
  node.arguments.push_back(parser::Argument{"", parser::Value(std::move(channels)), {}});
  node.children = in.instantiate_children(inst.scope, call);
  return node;
}

std::optional<Node> hull(Interpreter& in, const Instantiation& inst, Context* call) {
  WithParameters p(in, inst, call, in.names().parameters("hull", {}));
  return NodeBuilder("hull", inst).children(in.instantiate_children(inst.scope, call)).build();
}

// CgaladvNode's convexity is unsigned: a negative value wraps.
double unsigned_convexity(const Value& v) { return double(unsigned(int(v.as_number()))); }

std::optional<Node> minkowski(Interpreter& in, const Instantiation& inst, Context* call) {
  WithParameters p(in, inst, call, in.names().parameters("minkowski", {"convexity"}));
  const double convexity = unsigned_convexity(get(in, p.c.get(), "convexity", true));
  return NodeBuilder("minkowski", inst).arg("convexity", convexity).children(in.instantiate_children(inst.scope, call)).build();
}

std::optional<Node> resize(Interpreter& in, const Instantiation& inst, Context* call) {
  WithParameters p(in, inst, call, in.names().parameters("resize", {"newsize", "auto", "convexity"}));
  const double convexity = unsigned_convexity(get(in, p.c.get(), "convexity", true));
  double size[3] = {0, 0, 0};
  const Value& ns = get(in, p.c.get(), "newsize", false);
  if (ns.is_vector())
    for (std::size_t i = 0; i < 3 && i < ns.vector().size(); ++i) size[i] = ns.vector()[i].as_number();
  double automatic[3] = {0, 0, 0};  // booleans, written as 0 and 1
  const Value& a = get(in, p.c.get(), "auto", false);
  if (a.is_vector()) {
    for (std::size_t i = 0; i < 3 && i < a.vector().size(); ++i) automatic[i] = a.vector()[i].truthy() ? 1 : 0;
  } else if (a.is_bool()) {
    automatic[0] = automatic[1] = automatic[2] = a.boolean() ? 1 : 0;
  }
  return NodeBuilder("resize", inst)
      .arg("newsize", {size[0], size[1], size[2]})
      .arg("auto", {automatic[0], automatic[1], automatic[2]})
      .arg("convexity", convexity)
      .children(in.instantiate_children(inst.scope, call))
      .build();
}

std::optional<Node> projection(Interpreter& in, const Instantiation& inst, Context* call) {
  WithParameters p(in, inst, call, in.names().parameters("projection", {"cut"}),
                   &in.names().parameters("projection/optional", {"convexity"}));
  const int convexity = int(get(in, p.c.get(), "convexity", true).as_number());
  const Value& cut = get(in, p.c.get(), "cut", true);
  return NodeBuilder("projection", inst)
      .arg("cut", cut.is_bool() && cut.boolean())
      .arg("convexity", double(convexity))
      .children(in.instantiate_children(inst.scope, call))
      .build();
}

std::optional<Node> offset(Interpreter& in, const Instantiation& inst, Context* call) {
  WithParameters p(in, inst, call, in.names().parameters("offset", {"r"}),
                   &in.names().parameters("offset/optional", {"delta", "chamfer"}));
  const double fn = get(in, p.c.get(), "$fn", false).as_number();
  const double fs = get(in, p.c.get(), "$fs", false).as_number();
  const double fa = get(in, p.c.get(), "$fa", false).as_number();
  double delta = 1;
  bool chamfer = false, round = true;
  const Value& r = get(in, p.c.get(), "r", true);
  const Value& d = get(in, p.c.get(), "delta", true);
  const Value& ch = get(in, p.c.get(), "chamfer", true);
  if (r.is_number()) {
    delta = r.number();
  } else if (d.is_number()) {
    delta = d.number();
    round = false;
    chamfer = ch.is_bool() && ch.boolean();
  }
  NodeBuilder b("offset", inst);
  if (round) b.arg("r", delta);
  else b.arg("delta", delta).arg("chamfer", chamfer);
  return b.resolution(fn, fa, fs).children(in.instantiate_children(inst.scope, call)).build();
}

}  // namespace

extern const ModuleEntry kOperationModules[] = {
    {"union", union_module}, {"difference", difference}, {"intersection", intersection},
    {"group", group},        {"render", render},         {"color", color},
    {"hull", hull},          {"minkowski", minkowski},   {"resize", resize},
    {"projection", projection}, {"offset", offset},      {nullptr, nullptr},
};

}  // namespace csgeval::scad
