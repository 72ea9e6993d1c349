// text() against the real OpenSCAD 2021.01: strings in several fonts, sizes, curve resolutions,
// alignments, spacings, directions, scripts and fallbacks, extruded with linear_extrude and
// compared vertex for vertex with OpenSCAD's exact .nef3 (after the 2^-20 snapping on both sides).
#include <gtest/gtest.h>

#include "engine/geometry/text.hpp"
#include "tests/geometry/harness.hpp"

namespace csgeval::geometry::test {
namespace {

// text() with every argument as OpenSCAD's .csg export writes it; `extra` replaces or adds.
Node text(const std::string& s, std::vector<Argument> extra = {}) {
  std::vector<Argument> args{arg("text", str(s)),          arg("size", num(10)),          arg("spacing", num(1)),
                             arg("font", str("")),         arg("direction", str("ltr")),  arg("language", str("en")),
                             arg("script", str("Latn")),   arg("halign", str("left")),    arg("valign", str("baseline")),
                             arg("$fn", num(0)),           arg("$fa", num(12)),           arg("$fs", num(2))};
  for (Argument& e : extra) {
    bool replaced = false;
    for (Argument& a : args)
      if (a.name == e.name) a.value = e.value, replaced = true;
    if (!replaced) args.push_back(std::move(e));
  }
  return call("text", std::move(args));
}

Node extrude(Node child) {
  return call("linear_extrude", {arg("height", num(1)), arg("center", boolean(false)), arg("convexity", num(4))},
              {std::move(child)});
}

TEST(TextVsOpenscad, FontsAndStyles) {
  Harness h;
  EXPECT_SAME_VERTICES(h, extrude(text("Hello")));  // "" is Liberation Sans (fonts-liberation2)
  EXPECT_SAME_VERTICES(h, extrude(text("Bold 42", {arg("font", str("Liberation Sans:style=Bold"))})));
  EXPECT_SAME_VERTICES(h, extrude(text("Serif &", {arg("font", str("Liberation Serif:style=Italic"))})));
  EXPECT_SAME_VERTICES(h, extrude(text("Mono{}", {arg("font", str("Liberation Mono"))})));
  EXPECT_SAME_VERTICES(h, extrude(text("Narrow", {arg("font", str("LiberationSansNarrow"))})));  // fonts-liberation
  EXPECT_SAME_VERTICES(h, extrude(text("12345", {arg("font", str("DejaVu Sans Mono:style=Bold")), arg("size", num(3.8)),
                                                 arg("$fn", num(80))})));
  EXPECT_SAME_VERTICES(h, extrude(text("Sans?", {arg("font", str("DejaVu Sans"))})));
  EXPECT_SAME_VERTICES(h, extrude(text("Gq@", {arg("font", str("DejaVu Serif:style=Bold Italic"))})));
}

TEST(TextVsOpenscad, SizesAndCurveResolution) {
  Harness h;
  EXPECT_SAME_VERTICES(h, extrude(text("So", {arg("size", num(2.5))})));
  EXPECT_SAME_VERTICES(h, extrude(text("So", {arg("size", num(37.25))})));
  EXPECT_SAME_VERTICES(h, extrude(text("So", {arg("size", num(3)), arg("$fa", num(3)), arg("$fs", num(0.2))})));
  EXPECT_SAME_VERTICES(h, extrude(text("So", {arg("$fn", num(36))})));
  EXPECT_SAME_VERTICES(h, extrude(text("So", {arg("$fn", num(7))})));  // 7 / 8 = 0: two segments per curve
  EXPECT_SAME_VERTICES(h, extrude(text("o", {arg("$fn", num(200))})));
  // $fa and $fs are not clamped in text(): 360 / 0.001 fragments are 45001 segments for a circle.
  EXPECT_SAME_VERTICES(h, extrude(text("o", {arg("size", num(1)), arg("$fa", num(0.5)), arg("$fs", num(0.001))})));
  // A negative size mirrors the glyphs through the origin.
  EXPECT_SAME_VERTICES(h, extrude(text("Ra", {arg("size", num(-4))})));
}

TEST(TextVsOpenscad, Alignments) {
  Harness h;
  for (const char* halign : {"left", "center", "right"})
    for (const char* valign : {"baseline", "bottom", "center", "top"})
      EXPECT_SAME_VERTICES(h, extrude(text("Ag", {arg("size", num(4)), arg("halign", str(halign)), arg("valign", str(valign))})));
  // Unknown values align as left / baseline (OpenSCAD logs a message).
  EXPECT_SAME_VERTICES(h, extrude(text("Ag", {arg("halign", str("middle")), arg("valign", str("centre"))})));
}

TEST(TextVsOpenscad, SpacingKerningAndShaping) {
  Harness h;
  EXPECT_SAME_VERTICES(h, extrude(text("AVATAR", {arg("spacing", num(1.5)), arg("halign", str("center"))})));
  EXPECT_SAME_VERTICES(h, extrude(text("AVATAR", {arg("spacing", num(0.8)), arg("halign", str("right"))})));
  EXPECT_SAME_VERTICES(h, extrude(text("To Wa fi", {arg("font", str("DejaVu Serif"))})));  // kerning, a ligature
  EXPECT_SAME_VERTICES(h, extrude(text("  J", {arg("$fn", num(80))})));                   // leading spaces
  EXPECT_SAME_VERTICES(h, extrude(text("lo", {arg("spacing", num(0))})));                  // every glyph at the origin
}

TEST(TextVsOpenscad, Directions) {
  Harness h;
  EXPECT_SAME_VERTICES(h, extrude(text("abc", {arg("direction", str("rtl"))})));
  EXPECT_SAME_VERTICES(h, extrude(text("abc", {arg("direction", str("ttb")), arg("valign", str("top"))})));
  EXPECT_SAME_VERTICES(h, extrude(text("Wij", {arg("direction", str("ttb")), arg("halign", str("right")),
                                               arg("valign", str("bottom")), arg("font", str("DejaVu Sans Mono"))})));
  EXPECT_SAME_VERTICES(h, extrude(text("abc", {arg("direction", str("btt")), arg("halign", str("center")),
                                               arg("valign", str("center")), arg("spacing", num(1.2))})));
}

TEST(TextVsOpenscad, ScriptsLanguagesAndUnicode) {
  Harness h;
  // BOSL2 passes script = "latin": HarfBuzz reads the tag 'Lati'.
  EXPECT_SAME_VERTICES(h, extrude(text("FWD", {arg("script", str("Lati")), arg("halign", str("center")),
                                               arg("valign", str("center"))})));
  EXPECT_SAME_VERTICES(h, extrude(text("Größe àéîõü", {arg("language", str("de"))})));
  EXPECT_SAME_VERTICES(h, extrude(text("\u03a9\u03bc\u03ad\u03b3\u03b1 \u041f\u0440\u0438",
                                       {arg("font", str("DejaVu Sans")), arg("script", str(""))})));  // Greek, Cyrillic
  // Hebrew and Arabic in DejaVu Sans: right to left, Arabic letters joined by the shaper.
  EXPECT_SAME_VERTICES(h, extrude(text("\u05e9\u05dc\u05d5\u05dd", {arg("font", str("DejaVu Sans")), arg("direction", str("")),
                                                                  arg("script", str(""))})));
  EXPECT_SAME_VERTICES(h, extrude(text("\u0633\u0644\u0627\u0645", {arg("font", str("DejaVu Sans")), arg("direction", str("rtl")),
                                                                  arg("script", str("Arab")), arg("language", str("ar"))})));
  // Mixed scripts: no script, left to right.
  EXPECT_SAME_VERTICES(h, extrude(text("ab \u05e9\u05dc", {arg("font", str("DejaVu Sans")), arg("direction", str("")),
                                                          arg("script", str(""))})));
  // Digits only: no script to detect (the export then writes no script argument).
  EXPECT_SAME_VERTICES(h, extrude(call("text", {arg("text", str("0000009")), arg("size", num(4))})));
}

TEST(TextVsOpenscad, MissingGlyphsAndCjkDrawTheNotdefBox) {
  Harness h;
  // No installed font has CJK glyphs: Liberation Sans draws .notdef for each, as OpenSCAD.
  EXPECT_SAME_VERTICES(h, extrude(text("A\u4e2d\u6587", {arg("script", str(""))})));
  EXPECT_SAME_VERTICES(h, extrude(text("\u2603x", {arg("font", str("DejaVu Sans"))})));  // DejaVu Sans has the snowman
}

TEST(TextVsOpenscad, FontsThatAreNotInstalledFallBackAsInOpenscad) {
  Harness h;
  const Node wingdings = extrude(text("W", {arg("size", num(8)), arg("font", str("Wingdings")), arg("$fa", num(3)),
                                             arg("$fs", num(0.2))}));
  EXPECT_SAME_VERTICES(h, wingdings);
  EXPECT_TRUE(h.warned("font \"Wingdings\" is not installed; fontconfig chose \"DejaVu Sans:style=Book\""));
  EXPECT_SAME_VERTICES(h, extrude(text("@m", {arg("font", str("Roboto:style=Bold")), arg("$fn", num(64)),
                                              arg("halign", str("center")), arg("valign", str("center"))})));
  EXPECT_TRUE(h.warned("font \"Roboto:style=Bold\" is not installed; fontconfig chose \"DejaVu Sans:style=Bold\""));
}

TEST(TextVsOpenscad, PositionalArgumentsAndDefaults) {
  Harness h;
  // text(text, size, font) positionally; everything else from OpenSCAD's defaults.
  EXPECT_SAME_VERTICES(h, extrude(call("text", {arg("", str("Pos")), arg("", num(6)), arg("", str("Liberation Serif"))})));
  EXPECT_SAME_VERTICES(h, extrude(call("text", {arg("text", str("def"))})));
}

TEST(TextVsOpenscad, EmptyAndBlankStringsAreEmpty) {
  Harness h;
  for (const char* s : {"", "   "}) {
    const Node n = text(s, {arg("halign", str("center"))});
    EXPECT_TRUE(evaluate_2d(n, h.ctx).empty()) << s;
    EXPECT_TRUE(h.reference(extrude(n)).empty()) << s;
  }
}

}  // namespace
}  // namespace csgeval::geometry::test
