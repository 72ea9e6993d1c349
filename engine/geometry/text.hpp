// text() as OpenSCAD 2021.01 draws it: TextModule's parameters (text.cc), FontCache's fontconfig
// lookup, FreetypeRenderer's HarfBuzz shaping and layout, DrawingCallback's curve subdivision.
//
// Pipeline, one text() call:
//   text_params()        the arguments with OpenSCAD's defaults and types (text.cpp)
//   detect_properties()  script and direction from the string when not given (text_layout.cpp)
//   match_font()         fontconfig pattern -> font file, with the substitution noted (font_lookup.cpp)
//   layout_text()        HarfBuzz glyphs and positions, FreeType outlines at OpenSCAD's char size,
//                        alignment; one Polygon2d per glyph (text_layout.cpp, glyph_outline.cpp)
// and the node's result is the non-zero union of the glyphs (Clipper, as GeometryEvaluator).
#pragma once

#include <string>
#include <vector>

#include "engine/geometry/context.hpp"
#include "engine/geometry/polyset.hpp"

namespace csgeval::geometry {

class Arguments;

// FreetypeRenderer::Params after TextModule::instantiate.
struct TextParams {
  std::string text;
  double size = 10;
  std::string font;                 // a fontconfig pattern; "" = Liberation Sans:style=Regular
  double spacing = 1;
  std::string direction;            // "ltr", "rtl", "ttb", "btt" (HarfBuzz's names); "" = from the script
  std::string language = "en";
  std::string script;               // ISO 15924 ("Latn"); "" = from the string
  std::string halign = "left";      // left, center, right
  std::string valign = "baseline";  // baseline, bottom, center, top
  double fn = 0, fa = 12, fs = 2;   // as given: text() does not clamp $fa/$fs
  unsigned long segments = 2;       // line segments per Bezier curve
};

// The call's arguments as TextModule reads them: positional text, size, font; a value of the
// wrong type takes the default (Context::lookup_variable_with_default).
TextParams text_params(const Arguments& a);

// Segments per curve: max(floor(get_fragments_from_r(size) / 8) + 1, 2), with $fa/$fs unclamped.
unsigned long text_segments(double size, double fn, double fa, double fs);

// FreetypeRenderer::detect_properties: a script given by name is kept (as its ISO 15924 tag, when
// HarfBuzz knows it as a real script); otherwise the one script of the string's letters. The
// direction, when not given, is the script's horizontal direction.
void detect_properties(TextParams& params);

// The font fontconfig picks for a pattern (FontCache::find_face_fontconfig). One fontconfig
// configuration serves the process: built on first use (the system's, plus ~/.fonts and
// OPENSCAD_FONT_PATH, as OpenSCAD's), read-only afterwards; FreeType faces are opened per text()
// call, so texts can be evaluated in parallel.
struct FontMatch {
  bool found = false;
  std::string file;
  int index = 0;                  // face index in the file
  std::string family, style;      // of the chosen face (first names)
  std::string requested;          // the pattern looked up ("" becomes Liberation Sans:style=Regular)
  // The pattern names a family (or style) that no installed face has: fontconfig fell back.
  bool substituted = false;
};
FontMatch match_font(const std::string& font);

// The glyphs of one text: outlines in user units, each glyph a sanitized Polygon2d as
// DrawingCallback makes it (outlines as the font draws them, not yet unioned). `messages` gets
// OpenSCAD's log lines (a glyph that does not load, an unknown halign, ...).
std::vector<Polygon2d> layout_text(const TextParams& params, const FontMatch& font,
                                   std::vector<std::string>& messages);

// The text() node (evaluate_2d's seam): its Polygon2d, warnings for a substituted font and for
// OpenSCAD's messages.
Polygon2d evaluate_text(const parser::Node& node, const Context& ctx);

}  // namespace csgeval::geometry
