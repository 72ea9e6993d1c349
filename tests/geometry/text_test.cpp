// text()'s rules that need no openscad run: parameters and defaults, curve segments, script and
// direction detection, font lookup and fallback, and input that must not crash.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>

#include "engine/geometry/arguments.hpp"
#include "engine/geometry/text.hpp"
#include "tests/geometry/harness.hpp"

namespace csgeval::geometry::test {
namespace {

TEST(TextSegments, AnEighthOfTheCircleFragmentsPlusOneAtLeastTwo) {
  struct Case {
    double size, fn, fa, fs;
    unsigned long segments;
  };
  const Case cases[] = {
      {10, 0, 12, 2, 4},       // min(360/12, 2 pi 10 / 2) = 30 fragments -> 30 / 8 + 1
      {3, 0, 3, 0.2, 12},      // ceil(94.2) = 95 -> 11 + 1
      {8, 0, 2, 0.1, 23},      // min(180, 502.7) = 180 -> 22 + 1
      {1, 0, 12, 2, 2},        // 5 fragments -> 0 + 1 -> 2
      {10, 7, 12, 2, 2},       // $fn = 7 -> 0 + 1 -> 2
      {10, 80, 12, 2, 11},     // $fn = 80 -> 10 + 1
      {10, 64, 12, 2, 9},
      {0, 0, 12, 2, 2},        // below the grid: 3 fragments
      {10, INFINITY, 12, 2, 2},
      {10, NAN, 12, 2, 2},
      {1, 0, 0.5, 0.001, 91},  // $fa/$fs unclamped: min(720, 6283.2) = 720 -> 90 + 1
      {10, 0, 0, 0, 2},        // infinitely many fragments: the int conversion gives INT_MIN
      {10, 1e10, 12, 2, 2},    // likewise for $fn beyond int
      {-4, 0, 12, 2, 2},       // a negative size is below the grid
  };
  for (const Case& c : cases)
    EXPECT_EQ(text_segments(c.size, c.fn, c.fa, c.fs), c.segments) << c.size << " " << c.fn << " " << c.fa << " " << c.fs;
}

TEST(TextParams, DefaultsPositionalsAndWrongTypes) {
  Harness h;
  const Node bare = call("text", {});
  const TextParams d = text_params(Arguments(bare, h.ctx, {"text", "size", "font"}));
  EXPECT_EQ(d.text, "");
  EXPECT_EQ(d.size, 10);
  EXPECT_EQ(d.font, "");
  EXPECT_EQ(d.spacing, 1);
  EXPECT_EQ(d.direction, "");
  EXPECT_EQ(d.language, "en");
  EXPECT_EQ(d.script, "");
  EXPECT_EQ(d.halign, "left");
  EXPECT_EQ(d.valign, "baseline");
  EXPECT_EQ(d.fn, 0);
  EXPECT_EQ(d.fa, 12);
  EXPECT_EQ(d.fs, 2);
  EXPECT_EQ(d.segments, 4u);

  const Node n = call("text", {arg("", str("abc")), arg("", num(3)), arg("", str("DejaVu Sans")), arg("spacing", str("x")),
                               arg("halign", num(1)), arg("$fa", str("x")), arg("$fs", num(0.5))});
  const TextParams p = text_params(Arguments(n, h.ctx, {"text", "size", "font"}));
  EXPECT_EQ(p.text, "abc");
  EXPECT_EQ(p.size, 3);
  EXPECT_EQ(p.font, "DejaVu Sans");
  EXPECT_EQ(p.spacing, 1);      // not a number: the default
  EXPECT_EQ(p.halign, "left");  // not a string: the default
  EXPECT_EQ(p.fa, 0);           // a special variable that is not a number reads as 0
  EXPECT_EQ(p.fs, 0.5);
  EXPECT_EQ(p.segments, 5u);    // 360 / 0 = inf, 2 pi 3 / 0.5 = 37.7 -> 38 fragments -> 4 + 1
  EXPECT_FALSE(h.warned("clamping"));  // text() does not clamp $fa / $fs
}

TEST(TextParams, SegmentsFollowSizeAndResolution) {
  Harness h;
  const Node n = call("text", {arg("text", str("a")), arg("size", num(3)), arg("$fn", num(0)), arg("$fa", num(3)), arg("$fs", num(0.2))});
  EXPECT_EQ(text_params(Arguments(n, h.ctx, {"text", "size", "font"})).segments, 12u);
}

TextParams detected(const std::string& text, const std::string& script = "", const std::string& direction = "") {
  TextParams p;
  p.text = text;
  p.script = script;
  p.direction = direction;
  detect_properties(p);
  return p;
}

TEST(TextProperties, ScriptAndDirectionFromTheString) {
  EXPECT_EQ(detected("Hello").script, "Latn");
  EXPECT_EQ(detected("Hello").direction, "ltr");
  EXPECT_EQ(detected("0000009").script, "");  // digits are Common: no script
  EXPECT_EQ(detected("0000009").direction, "ltr");
  EXPECT_EQ(detected("\u05e9\u05dc\u05d5\u05dd").script, "Hebr");
  EXPECT_EQ(detected("\u05e9\u05dc\u05d5\u05dd").direction, "rtl");
  EXPECT_EQ(detected("\u0633\u0644\u0627\u0645 12").direction, "rtl");
  EXPECT_EQ(detected("ab \u05e9").script, "");  // mixed scripts: Unknown, not written
  EXPECT_EQ(detected("ab \u05e9").direction, "ltr");
  EXPECT_EQ(detected("\u4e2d\u6587").script, "Hani");
  // A given script is kept as HarfBuzz reads it: BOSL2's "latin" is the tag 'Lati'.
  EXPECT_EQ(detected("abc", "latin").script, "Lati");
  EXPECT_EQ(detected("abc", "Arab").direction, "rtl");
  // A given direction wins; an unreadable one is replaced by the script's.
  EXPECT_EQ(detected("abc", "", "ttb").direction, "ttb");
  EXPECT_EQ(detected("\u05e9", "", "sideways").direction, "rtl");
}

TEST(FontLookup, DefaultAndInstalledFonts) {
  const FontMatch d = match_font("");
  ASSERT_TRUE(d.found);
  EXPECT_EQ(d.requested, "Liberation Sans:style=Regular");
  EXPECT_EQ(d.family, "Liberation Sans");
  EXPECT_EQ(d.style, "Regular");
  EXPECT_NE(d.file.find("liberation2/LiberationSans-Regular.ttf"), std::string::npos) << d.file;  // fonts-liberation2
  EXPECT_FALSE(d.substituted);
  EXPECT_EQ(match_font("  ").requested, "Liberation Sans:style=Regular");  // trimmed, then the default

  const FontMatch narrow = match_font("LiberationSansNarrow");  // fontconfig ignores blanks and case
  EXPECT_EQ(narrow.family, "Liberation Sans Narrow");
  EXPECT_FALSE(narrow.substituted);
  const FontMatch mono = match_font("DejaVu Sans Mono:style=Bold");
  EXPECT_EQ(mono.family, "DejaVu Sans Mono");
  EXPECT_EQ(mono.style, "Bold");
  EXPECT_NE(mono.file.find("DejaVuSansMono-Bold.ttf"), std::string::npos) << mono.file;
  EXPECT_FALSE(mono.substituted);
}

TEST(FontLookup, FontsThatAreNotInstalledFallBack) {
  for (const char* missing : {"Wingdings", "TSCu_Comic", "Roboto:style=Bold"}) {
    const FontMatch m = match_font(missing);
    ASSERT_TRUE(m.found) << missing;
    EXPECT_TRUE(m.substituted) << missing;
    EXPECT_EQ(m.family, "DejaVu Sans") << missing;  // the corpus README's fallback
  }
  EXPECT_EQ(match_font("Roboto:style=Bold").style, "Bold");
  // A family that is installed in a style it does not have.
  const FontMatch style = match_font("Liberation Sans:style=Heavy Condensed");
  EXPECT_EQ(style.family, "Liberation Sans");
  EXPECT_TRUE(style.substituted);
}

TEST(Text, WarnsNamingTheRequestedAndTheChosenFont) {
  Harness h;
  const Polygon2d p = evaluate_2d(call("text", {arg("text", str("W")), arg("font", str("Wingdings"))}), h.ctx);
  EXPECT_FALSE(p.empty());
  ASSERT_EQ(h.warnings.messages().size(), 1u);
  const std::string& w = h.warnings.messages()[0];
  EXPECT_NE(w.find("font \"Wingdings\" is not installed; fontconfig chose \"DejaVu Sans:style=Book\""), std::string::npos) << w;
  EXPECT_NE(w.find("DejaVuSans.ttf"), std::string::npos) << w;
  Harness quiet;
  evaluate_2d(call("text", {arg("text", str("W")), arg("font", str("Liberation Serif:style=Bold"))}), quiet.ctx);
  EXPECT_TRUE(quiet.warnings.messages().empty());
}

TEST(Text, UnknownAlignmentsAreReported) {
  Harness h;
  evaluate_2d(call("text", {arg("text", str("a")), arg("halign", str("middle")), arg("valign", str("centre"))}), h.ctx);
  EXPECT_TRUE(h.warned("Unknown value for the halign parameter (use \"left\", \"right\" or \"center\"): 'middle'"));
  EXPECT_TRUE(h.warned("Unknown value for the valign parameter"));
}

TEST(Text, GlyphsAreUnionedAndSanitized) {
  Harness h;
  const Polygon2d o = evaluate_2d(call("text", {arg("text", str("o"))}), h.ctx);
  ASSERT_EQ(o.outlines.size(), 2u);  // the ring and its hole
  EXPECT_TRUE(o.sanitized);
  EXPECT_NE(o.outlines[0].positive, o.outlines[1].positive);
  // Overlapping glyphs (negative spacing) come out as one outline.
  const Polygon2d overlapped =
      evaluate_2d(call("text", {arg("text", str("ll")), arg("spacing", num(0.1)), arg("font", str("Liberation Sans:style=Bold"))}), h.ctx);
  EXPECT_EQ(overlapped.outlines.size(), 1u);
  // Size scales every coordinate: 2x the size is 2x the box.
  const Box3 a = bounding_box(evaluate_2d(call("text", {arg("text", str("H")), arg("size", num(5))}), h.ctx));
  const Box3 b = bounding_box(evaluate_2d(call("text", {arg("text", str("H")), arg("size", num(10))}), h.ctx));
  EXPECT_NEAR(b.max.x - b.min.x, 2 * (a.max.x - a.min.x), 1e-4);
  EXPECT_NEAR(b.max.y, 2 * a.max.y, 1e-4);
}

TEST(Text, OddInputDoesNotCrash) {
  Harness h;
  auto text = [&](std::vector<Argument> args) { return evaluate_2d(call("text", std::move(args)), h.ctx); };
  EXPECT_TRUE(text({arg("text", str(""))}).empty());
  EXPECT_TRUE(text({arg("text", num(42))}).empty());  // not a string: the default ""
  EXPECT_FALSE(text({arg("text", str("\xff\xfe" "a\xc3"))}).empty());  // invalid UTF-8: replacement glyphs
  EXPECT_FALSE(text({arg("text", str("\u200b\u0301e\u0301"))}).empty());  // zero width space, combining marks
  EXPECT_TRUE(text({arg("text", str("a")), arg("size", num(0))}).outlines.empty());  // everything at the origin
  EXPECT_FALSE(text({arg("text", str("a")), arg("direction", str("sideways")), arg("script", str("Zzzz"))}).empty());
  for (double bad : {NAN, INFINITY}) {
    try {
      text({arg("text", str("a")), arg("size", num(bad))});
      ADD_FAILURE() << "expected an error for size " << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("text(): size and spacing must be finite"), std::string::npos) << e.what();
    }
  }
  try {
    text({arg("text", str("W")), arg("size", num(1e14))});  // 2^62 / 2^16 is 7e13
    ADD_FAILURE() << "expected an error for a size beyond Clipper's range";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("out of Clipper's range"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace csgeval::geometry::test
