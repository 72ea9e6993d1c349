// The modules that read files or fonts (import.cc, surface.cc, text.cc): import and its
// deprecated import_stl, import_off, import_dxf; surface; text with its detected script and
// direction.
#include <hb.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cctype>
#include <filesystem>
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

enum class ImportType { kUnknown, kStl, kOff, kDxf, kSvg, kOther };

ImportType type_of(const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  if (ext == ".stl") return ImportType::kStl;
  if (ext == ".off") return ImportType::kOff;
  if (ext == ".dxf") return ImportType::kDxf;
  if (ext == ".svg") return ImportType::kSvg;
  return ImportType::kOther;
}

std::optional<Node> import_file(Interpreter& in, const Instantiation& inst, Context* call, ImportType type) {
  Scoped c(in, ContextKind::kPlain, in.builtin_root.get());
  in.set_variables(c.get(), call, in.names().parameters("import", {"file", "layer", "convexity", "origin", "scale"}),
                   &in.names().parameters("import/optional", {"width", "height", "filename", "layername", "center", "dpi"}));
  std::string filename;
  const Value& file = get(in, c.get(), "file", true);
  if (!file.is_undef()) {
    filename = lookup_file(in, file.to_string(), *inst.folder);
  } else {
    const Value& old = get(in, c.get(), "filename", true);
    if (!old.is_undef()) in.message(MessageGroup::kDeprecated, Location{}, nullptr, "filename= is deprecated. Please use file=");
    filename = lookup_file(in, old.is_undef() ? "" : old.to_string(), *inst.folder);
  }
  if (!filename.empty()) in.session.depend(filename);
  if (type == ImportType::kUnknown) type = type_of(filename);
  const double fn = get(in, c.get(), "$fn", false).as_number();
  const double fs = get(in, c.get(), "$fs", false).as_number();
  const double fa = get(in, c.get(), "$fa", false).as_number();
  std::string layer;
  const Value& layer_value = get(in, c.get(), "layer", true);
  if (!layer_value.is_undef()) {
    layer = layer_value.to_string();
  } else {
    const Value& old = get(in, c.get(), "layername", true);
    if (!old.is_undef()) {
      in.message(MessageGroup::kDeprecated, Location{}, nullptr, "layername= is deprecated. Please use layer=");
      layer = old.to_string();
    }
  }
  int convexity = int(get(in, c.get(), "convexity", true).as_number());
  if (convexity <= 0) convexity = 1;
  const Value& origin = get(in, c.get(), "origin", true);
  double ox = 0, oy = 0;
  bool origin_ok = origin.get_vec2(ox, oy);
  origin_ok &= std::isfinite(ox) && std::isfinite(oy);
  if (!origin.is_undef() && !origin_ok)  // sic: OpenSCAD's text names linear_extrude
    in.warn(call->location, in.builtin_root.get(), "linear_extrude(..., origin=" + origin.to_echo_string() + ") could not be converted");
  const Value& center = get(in, c.get(), "center", true);
  double scale = get(in, c.get(), "scale", true).as_number();
  if (scale <= 0) scale = 1;
  double dpi = 72.0;
  const Value& dpi_value = get(in, c.get(), "dpi", true);
  if (dpi_value.is_number()) {
    if (dpi_value.number() < 0.001) {
      const std::string path = SourceFiles::relative(in.session.files.path(inst.location.file), in.session.main_folder);
      // The format's arguments as OpenSCAD passes them (the origin where the dpi is meant).
      in.warn(Location{}, nullptr,
              "Invalid dpi value giving, using default of " + origin.to_echo_string() +
                  " dpi. Value must be positive and >= 0.001, file " + path + ", import() at line " + path);
    } else {
      dpi = dpi_value.number();
    }
  }
  NodeBuilder b("import", inst);
  b.arg("file", document_relative(in, filename)).arg("layer", layer).arg("origin", {ox, oy});
  if (type == ImportType::kSvg) b.arg("center", center.is_bool() && center.boolean()).arg("dpi", dpi);
  return b.arg("scale", scale)
      .arg("convexity", double(convexity))
      .resolution(fn, fa, fs)
      .arg("timestamp", file_timestamp(filename))
      .build();
}

std::optional<Node> import(Interpreter& in, const Instantiation& i, Context* c) { return import_file(in, i, c, ImportType::kUnknown); }
std::optional<Node> import_stl(Interpreter& in, const Instantiation& i, Context* c) { return import_file(in, i, c, ImportType::kStl); }
std::optional<Node> import_off(Interpreter& in, const Instantiation& i, Context* c) { return import_file(in, i, c, ImportType::kOff); }
std::optional<Node> import_dxf(Interpreter& in, const Instantiation& i, Context* c) { return import_file(in, i, c, ImportType::kDxf); }

std::optional<Node> surface(Interpreter& in, const Instantiation& inst, Context* call) {
  Scoped c(in, ContextKind::kPlain, in.builtin_root.get());
  in.set_variables(c.get(), call, in.names().parameters("surface", {"file", "center", "convexity"}),
                   &in.names().parameters("surface/optional", {"center", "invert"}));
  const Value& file = get(in, c.get(), "file", false);
  const std::string filename = lookup_file(in, file.is_undef() ? "" : file.to_string(), *inst.folder);
  in.session.depend(filename);  // surface.cc: even an empty name
  const Value& center = get(in, c.get(), "center", true);
  const Value& invert = get(in, c.get(), "invert", true);
  return NodeBuilder("surface", inst)
      .arg("file", document_relative(in, filename))
      .arg("center", center.is_bool() && center.boolean())
      .arg("invert", invert.is_bool() && invert.boolean())
      .arg("timestamp", file_timestamp(filename))
      .build();
}

// FreetypeRenderer::detect_properties: the script of the text's characters when none (valid) is
// given, and the direction from the script when none is given.
void detect_script_and_direction(const std::string& text, std::string& script, std::string& direction) {
  hb_script_t chosen = hb_script_from_string(script.c_str(), -1);
  if (chosen == HB_SCRIPT_INVALID) {
    hb_buffer_t* buffer = hb_buffer_create();
    hb_buffer_add_utf8(buffer, text.c_str(), int(std::strlen(text.c_str())), 0, int(std::strlen(text.c_str())));
    unsigned count = 0;
    const hb_glyph_info_t* glyphs = hb_buffer_get_glyph_infos(buffer, &count);
    for (unsigned i = 0; i < count; ++i) {
      const hb_script_t s = hb_unicode_script(hb_unicode_funcs_get_default(), glyphs[i].codepoint);
      if (s == HB_SCRIPT_COMMON || s == HB_SCRIPT_INHERITED || s == HB_SCRIPT_UNKNOWN || s == HB_SCRIPT_INVALID) continue;
      if (chosen == HB_SCRIPT_INVALID) chosen = s;
      else if (chosen != s && chosen != HB_SCRIPT_UNKNOWN) chosen = HB_SCRIPT_UNKNOWN;
    }
    hb_buffer_destroy(buffer);
  }
  if (!(chosen == HB_SCRIPT_COMMON || chosen == HB_SCRIPT_INHERITED || chosen == HB_SCRIPT_UNKNOWN ||
        chosen == HB_SCRIPT_INVALID)) {
    char tag[5] = {0, 0, 0, 0, 0};
    hb_tag_to_string(hb_script_to_iso15924_tag(chosen), tag);
    script = tag;
  }
  hb_direction_t d = hb_direction_from_string(direction.c_str(), -1);
  if (d == HB_DIRECTION_INVALID) d = hb_script_get_horizontal_direction(chosen);
  direction = hb_direction_to_string(d);
}

std::optional<Node> text(Interpreter& in, const Instantiation& inst, Context* call) {
  Scoped c(in, ContextKind::kPlain, in.builtin_root.get());
  in.set_variables(c.get(), call, in.names().parameters("text", {"text", "size", "font"}),
                   &in.names().parameters("text/optional", {"direction", "language", "script", "halign", "valign", "spacing"}));
  const double fn = get(in, c.get(), "$fn", false).as_number();
  const double fa = get(in, c.get(), "$fa", false).as_number();
  const double fs = get(in, c.get(), "$fs", false).as_number();
  auto number = [&](const char* name, double fallback) {
    const Value& v = get(in, c.get(), name, true);
    return v.is_number() ? v.number() : fallback;
  };
  auto string = [&](const char* name, const char* fallback) {
    const Value& v = get(in, c.get(), name, true);
    return v.is_string() ? v.string() : std::string(fallback);
  };
  const double size = number("size", 10.0);
  const std::string content = string("text", "");
  const double spacing = number("spacing", 1.0);
  const std::string font = string("font", "");
  std::string direction = string("direction", "");
  const std::string language = string("language", "en");
  std::string script = string("script", "");
  const std::string halign = string("halign", "left"), valign = string("valign", "baseline");
  detect_script_and_direction(content, script, direction);
  NodeBuilder b("text", inst);
  b.arg("text", content).arg("size", size).arg("spacing", spacing).arg("font", font).arg("direction", direction);
  b.arg("language", language);
  if (!script.empty()) b.arg("script", script);
  return b.arg("halign", halign).arg("valign", valign).resolution(fn, fa, fs).build();
}

}  // namespace

extern const ModuleEntry kFileModules[] = {
    {"import", import},   {"import_stl", import_stl}, {"import_off", import_off}, {"import_dxf", import_dxf},
    {"surface", surface}, {"text", text},             {nullptr, nullptr},
};

}  // namespace csgeval::scad
