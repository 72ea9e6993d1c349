// linear_extrude and rotate_extrude (linearextrude.cc, rotateextrude.cc), with their deprecated
// dxf_ names and file parameters.
#include <cmath>
#include <string>

#include "scad/builtin_functions.hpp"
#include "scad/builtin_names.hpp"
#include "scad/file_reference.hpp"
#include "scad/node_builder.hpp"

namespace csgeval::scad {

namespace {

using Scoped = Interpreter::Scoped;

const Value& get(Interpreter& in, Context* c, const char* name, bool silent) {
  return in.lookup(c, in.names().get(name), silent, Location{});
}

struct Extrusion {
  Extrusion(Interpreter& in, const Instantiation& inst, Context* call, const AssignmentList& parameters,
            const AssignmentList& optional)
      : c(in, ContextKind::kPlain, in.builtin_root.get()) {
    in.set_variables(c.get(), call, parameters, &optional);
    in.apply_scope(inst.scope, call);
    fn = get(in, c.get(), "$fn", false).as_number();
    fs = get(in, c.get(), "$fs", false).as_number();
    fa = get(in, c.get(), "$fa", false).as_number();
  }
  // The deprecated file parameter: the file's reference, and its layer and origin.
  void add_file(Interpreter& in, NodeBuilder& b, const std::string& file, const std::string& layer) const {
    b.arg("file", document_relative(in, file)).arg("layer", layer).arg("origin", {origin_x, origin_y});
  }
  Scoped c;
  double fn, fs, fa;
  double origin_x = 0, origin_y = 0;
};

void check_origin(Interpreter& in, Extrusion& e, Context* call, const Value& origin, const char* module) {
  bool ok = origin.get_vec2(e.origin_x, e.origin_y);
  ok &= std::isfinite(e.origin_x) && std::isfinite(e.origin_y);
  if (!origin.is_undef() && !ok)
    in.warn(call->location, in.builtin_root.get(),
            std::string(module) + "(..., origin=" + origin.to_echo_string() + ") could not be converted");
}

std::optional<Node> linear_extrude(Interpreter& in, const Instantiation& inst, Context* call) {
  Extrusion e(in, inst, call,
              in.names().parameters("linear_extrude", {"file", "layer", "height", "origin", "scale", "center", "twist", "slices"}),
              in.names().parameters("linear_extrude/optional", {"convexity"}));
  Context* c = e.c.get();
  const Value& file = get(in, c, "file", false);
  const Value& layer = get(in, c, "layer", true);
  const Value& height_value = get(in, c, "height", true);
  const Value& convexity_value = get(in, c, "convexity", true);
  const Value& origin = get(in, c, "origin", true);
  const Value& scale = get(in, c, "scale", true);
  const Value& center = get(in, c, "center", true);
  const Value& twist_value = get(in, c, "twist", true);
  const Value& slices_value = get(in, c, "slices", true);
  std::string filename;
  if (file.is_string()) {
    in.message(MessageGroup::kDeprecated, Location{}, nullptr,
               "Support for reading files in linear_extrude will be removed in future releases. Use a child import() instead.");
    filename = lookup_file(in, file.string(), *inst.folder);
    in.session.depend(filename);
  }
  double height = 100;
  if (!height_value.is_undef()) {
    height_value.get_finite(height);
  } else if (in.argument_count(call) > 0 && in.argument_name(call, 0) == kNoSymbol) {
    const Value first = in.argument(call, 0);  // evaluated again, as OpenSCAD does
    if (first.is_number()) first.get_finite(height);
  }
  const std::string layername = layer.is_undef() ? "" : layer.to_string();
  double convexity_number = 0.0;
  convexity_value.get_finite(convexity_number);
  int convexity = int(convexity_number);
  check_origin(in, e, call, origin, "linear_extrude");
  double sx = 1, sy = 1;
  bool scale_ok = scale.get_finite(sx);
  scale_ok &= scale.get_finite(sy);
  scale_ok |= scale.get_vec2(sx, sy, true);
  if (!origin.is_undef() && (!scale_ok || !std::isfinite(sx) || !std::isfinite(sy)))  // sic: origin
    in.warn(call->location, in.builtin_root.get(), "linear_extrude(..., scale=" + scale.to_echo_string() + ") could not be converted");
  const bool centered = center.is_bool() && center.boolean();
  if (height <= 0) height = 0;
  if (convexity <= 0) convexity = 1;
  if (sx < 0) sx = 0;
  if (sy < 0) sy = 0;
  double slices_number = 0;
  slices_value.get_finite(slices_number);
  const int slices = int(slices_number);
  double twist = 0.0;
  twist_value.get_finite(twist);

  NodeBuilder b("linear_extrude", inst);
  if (!filename.empty()) {
    e.add_file(in, b, filename, layername);
    b.arg("timestamp", file_timestamp(filename));
  }
  b.arg("height", height).arg("center", centered).arg("convexity", double(convexity));
  if (twist != 0.0) b.arg("twist", twist);
  if (slices > 0) b.arg("slices", double(slices));
  b.arg("scale", {sx, sy});
  if (slices <= 0) b.resolution(e.fn, e.fa, e.fs);
  if (filename.empty()) b.children(in.instantiate_children(inst.scope, call));
  return b.build();
}

std::optional<Node> rotate_extrude(Interpreter& in, const Instantiation& inst, Context* call) {
  Extrusion e(in, inst, call, in.names().parameters("rotate_extrude", {"file", "layer", "origin", "scale"}),
              in.names().parameters("rotate_extrude/optional", {"convexity", "angle"}));
  Context* c = e.c.get();
  const Value& file = get(in, c, "file", false);
  const Value& layer = get(in, c, "layer", true);
  const Value& convexity_value = get(in, c, "convexity", true);
  const Value& origin = get(in, c, "origin", true);
  const Value& scale_value = get(in, c, "scale", true);
  const Value& angle_value = get(in, c, "angle", true);
  std::string filename;
  if (!file.is_undef()) {
    in.message(MessageGroup::kDeprecated, Location{}, nullptr,
               "Support for reading files in rotate_extrude will be removed in future releases. Use a child import() instead.");
    filename = lookup_file(in, file.to_string(), *inst.folder);
    in.session.depend(filename);
  }
  const std::string layername = layer.is_undef() ? "" : layer.to_string();
  int convexity = int(convexity_value.as_number());
  check_origin(in, e, call, origin, "rotate_extrude");
  double scale = scale_value.as_number();
  double angle = 360;
  angle_value.get_finite(angle);
  if (convexity <= 0) convexity = 2;
  if (scale <= 0) scale = 1;
  if (angle <= -360 || angle > 360) angle = 360;

  NodeBuilder b("rotate_extrude", inst);
  if (!filename.empty()) {
    e.add_file(in, b, filename, layername);
    b.arg("scale", scale).arg("timestamp", file_timestamp(filename));
  }
  b.arg("angle", angle).arg("convexity", double(convexity)).resolution(e.fn, e.fa, e.fs);
  if (filename.empty()) b.children(in.instantiate_children(inst.scope, call));
  return b.build();
}

}  // namespace

extern const ModuleEntry kExtrusionModules[] = {
    {"linear_extrude", linear_extrude},     {"dxf_linear_extrude", linear_extrude},
    {"rotate_extrude", rotate_extrude},     {"dxf_rotate_extrude", rotate_extrude},
    {nullptr, nullptr},
};

}  // namespace csgeval::scad
