// The text() node: TextModule::instantiate's parameters, then font, layout and the union of the
// glyphs (GeometryEvaluator's TextNode visit: ClipperUtils::apply with a non-zero union).
#include "engine/geometry/text.hpp"

#include <climits>
#include <cmath>
#include <exception>

#include "engine/geometry/arguments.hpp"
#include "engine/geometry/fragments.hpp"
#include "engine/geometry/size_estimate.hpp"
#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {
namespace {

// A special variable: absent takes OpenSCAD's default, present but not a number reads as 0
// (Value::toDouble).
double special(const Arguments& a, std::string_view name, double absent) {
  const parser::Value* v = a.get(name);
  if (!v) return absent;
  return v->is_number() ? v->number() : 0;
}

std::string string_or(const Arguments& a, std::string_view name, const std::string& fallback) {
  return a.maybe_string(name).value_or(fallback);
}

// Calc::get_fragments_from_r as OpenSCAD's x86-64 build computes it for any input: where the
// float-to-int conversion overflows, the processor gives INT_MIN.
int fragments_or_int_min(double r, const Resolution& res) {
  constexpr double kIntLimit = 2147483648.0;  // 2^31
  if (!(r < kGridFine) && std::isfinite(res.fn)) {
    if (res.fn > 0.0 && res.fn >= kIntLimit) return INT_MIN;
    if (res.fn <= 0.0 && !(std::ceil(std::fmax(std::fmin(360.0 / res.fa, r * 2 * M_PI / res.fs), 5)) < kIntLimit))
      return INT_MIN;
  }
  return get_fragments_from_r(r, res);
}

}  // namespace

unsigned long text_segments(double size, double fn, double fa, double fs) {
  const int fragments = fragments_or_int_min(size, Resolution{fn, fa, fs});
  // "The curved segments of most fonts are relatively short": an eighth of a circle's fragments
  // (integer division), plus one, at least two.
  return static_cast<unsigned long>(std::max(std::floor(fragments / 8) + 1, 2.0));
}

TextParams text_params(const Arguments& a) {
  TextParams p;
  p.fn = special(a, "$fn", 0);
  p.fa = special(a, "$fa", 12);
  p.fs = special(a, "$fs", 2);
  p.size = a.number("size", 10.0);
  p.segments = text_segments(p.size, p.fn, p.fa, p.fs);
  p.text = string_or(a, "text", "");
  p.spacing = a.number("spacing", 1.0);
  p.font = string_or(a, "font", "");
  p.direction = string_or(a, "direction", "");
  p.language = string_or(a, "language", "en");
  p.script = string_or(a, "script", "");
  p.halign = string_or(a, "halign", "left");
  p.valign = string_or(a, "valign", "baseline");
  return p;
}

Polygon2d evaluate_text(const parser::Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"text", "size", "font"});
  TextParams params = text_params(a);
  if (!std::isfinite(params.size) || !std::isfinite(params.spacing))
    throw a.error(std::isfinite(params.size) ? "spacing" : "size",
                  "size and spacing must be finite numbers (OpenSCAD 2021.01 aborts on such a text)");
  detect_properties(params);
  check_budget(ctx, node.location, describe_resolution(a, {"size"}), text_size(params.text, double(params.segments)));
  const FontMatch font = match_font(params.font);
  if (!font.found) {
    a.warn("text(): no font matches \"" + font.requested + "\" (fontconfig); the text is empty");
    return {};
  }
  if (font.substituted)
    a.warn("text(): font \"" + font.requested + "\" is not installed; fontconfig chose \"" + font.family +
           ":style=" + font.style + "\" (" + font.file + "), as OpenSCAD does");
  std::vector<std::string> messages;
  const std::vector<Polygon2d> glyphs = layout_text(params, font, messages);
  for (const std::string& m : messages) a.warn("text(): " + m);
  if (glyphs.empty()) return {};
  std::vector<const Polygon2d*> ptrs;
  for (const Polygon2d& g : glyphs) ptrs.push_back(&g);
  try {
    return clip(ptrs, ClipOp::kUnion);
  } catch (const std::exception& e) {  // Clipper's range check: OpenSCAD 2021.01 aborts
    throw a.error("size", std::string("the text's coordinates are out of Clipper's range (") + e.what() + ")");
  }
}

}  // namespace csgeval::geometry
