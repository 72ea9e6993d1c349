// OpenSCAD 2021.01's FreetypeRenderer: script and direction detection, HarfBuzz shaping with
// FreeType metrics at OpenSCAD's char size, glyph loading (hinted, FT_LOAD_DEFAULT), the text's
// extent and the alignment offsets, and the glyphs drawn with DrawingCallback's arithmetic.
//
// FreeType is asked for a char size of 1e5 (26.6 points, so 1562.5 pt) at 100 dpi; outline points
// are divided by 1e5 but HarfBuzz positions and FreeType boxes by 1.024e5 (OpenSCAD keeps that
// 1000/1024 ratio for compatibility); everything is then multiplied by `size`.
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_GLYPH_H
#include FT_TRUETYPE_IDS_H
#include <hb-ft.h>
#include <hb.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>

#include "engine/geometry/glyph_outline.hpp"
#include "engine/geometry/text.hpp"

namespace csgeval::geometry {
namespace {

constexpr FT_F26Dot6 kCharSize = 100000;   // FreetypeRenderer::scale, as a char height
constexpr double kUnscale = 1.0 / 1.024e5;  // FreetypeRenderer::unscale

struct LibraryDeleter {
  void operator()(FT_Library l) const { FT_Done_FreeType(l); }
};
struct FaceDeleter {
  void operator()(FT_Face f) const { FT_Done_Face(f); }
};
struct GlyphDeleter {
  void operator()(FT_Glyph g) const { FT_Done_Glyph(g); }
};
struct HbFontDeleter {
  void operator()(hb_font_t* f) const { hb_font_destroy(f); }
};
struct HbBufferDeleter {
  void operator()(hb_buffer_t* b) const { hb_buffer_destroy(b); }
};
using Library = std::unique_ptr<std::remove_pointer_t<FT_Library>, LibraryDeleter>;
using Face = std::unique_ptr<std::remove_pointer_t<FT_Face>, FaceDeleter>;
using Glyph = std::unique_ptr<std::remove_pointer_t<FT_Glyph>, GlyphDeleter>;
using HbFont = std::unique_ptr<hb_font_t, HbFontDeleter>;
using HbBuffer = std::unique_ptr<hb_buffer_t, HbBufferDeleter>;

bool is_ignored_script(hb_script_t s) {
  return s == HB_SCRIPT_COMMON || s == HB_SCRIPT_INHERITED || s == HB_SCRIPT_UNKNOWN || s == HB_SCRIPT_INVALID;
}

hb_script_t script_of(const TextParams& params) {
  const hb_script_t given = hb_script_from_string(params.script.c_str(), -1);
  if (given != HB_SCRIPT_INVALID) return given;
  HbBuffer buf(hb_buffer_create());
  const int length = static_cast<int>(std::strlen(params.text.c_str()));
  hb_buffer_add_utf8(buf.get(), params.text.c_str(), length, 0, length);
  unsigned int count = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf.get(), &count);
  hb_script_t script = HB_SCRIPT_INVALID;
  for (unsigned int i = 0; i < count; ++i) {
    const hb_script_t s = hb_unicode_script(hb_unicode_funcs_get_default(), info[i].codepoint);
    if (is_ignored_script(s)) continue;
    if (script == HB_SCRIPT_INVALID) script = s;
    else if (script != s && script != HB_SCRIPT_UNKNOWN) script = HB_SCRIPT_UNKNOWN;  // mixed scripts
  }
  return script;
}

// FontCache::try_charmap.
bool try_charmap(FT_Face face, int platform_id, int encoding_id) {
  for (int i = 0; i < face->num_charmaps; ++i) {
    const FT_CharMap cm = face->charmaps[i];
    if (cm->platform_id == platform_id && (encoding_id < 0 || cm->encoding_id == encoding_id) &&
        FT_Set_Charmap(face, cm) == 0)
      return true;
  }
  return false;
}

// FT_New_Face and FontCache's charmap choice: Unicode, else the first of OpenSCAD's list.
Face open_face(FT_Library library, const FontMatch& font, std::vector<std::string>& messages) {
  FT_Face face = nullptr;
  if (FT_New_Face(library, font.file.c_str(), font.index, &face) != 0) return nullptr;
  Face owned(face);
  if (FT_Select_Charmap(face, FT_ENCODING_UNICODE) == 0) return owned;
  static constexpr int kCharmaps[][2] = {{TT_PLATFORM_MICROSOFT, TT_MS_ID_UNICODE_CS}, {TT_PLATFORM_ISO, TT_ISO_ID_10646},
                                         {TT_PLATFORM_APPLE_UNICODE, -1},           {TT_PLATFORM_MICROSOFT, TT_MS_ID_SYMBOL_CS},
                                         {TT_PLATFORM_MACINTOSH, TT_MAC_ID_ROMAN},  {TT_PLATFORM_ISO, TT_ISO_ID_8859_1},
                                         {TT_PLATFORM_ISO, TT_ISO_ID_7BIT_ASCII}};
  for (const auto& [platform, encoding] : kCharmaps)
    if (try_charmap(face, platform, encoding)) return owned;
  messages.push_back(std::string("Could not select a char map for font ") + face->family_name + "/" + face->style_name + "'");
  return owned;
}

// FontCache::is_windows_symbol_font: a Microsoft symbol charmap whose codes start in the Private
// Use Area at 0xf000.
bool is_windows_symbol_font(FT_Face face) {
  if (!face->charmap || face->charmap->platform_id != TT_PLATFORM_MICROSOFT ||
      face->charmap->encoding_id != TT_MS_ID_SYMBOL_CS)
    return false;
  FT_UInt gindex = 0;
  const FT_ULong first = FT_Get_First_Char(face, &gindex);
  return gindex != 0 && first >= 0xf000;
}

// Strict UTF-8 decoding (as g_utf8_validate): false on any malformed sequence.
bool decode_utf8(const std::string& s, std::vector<uint32_t>& out) {
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c == 0) break;
    const int n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    uint32_t cp = n == 1 ? c : c & (0x7f >> n);
    for (int k = 1; k < n; ++k) {
      const unsigned char t = static_cast<unsigned char>(s[i + k]);
      if ((t & 0xc0) != 0x80) return false;
      cp = (cp << 6) | (t & 0x3f);
    }
    static constexpr uint32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10ffff || (cp >= 0xd800 && cp < 0xe000)) return false;
    out.push_back(cp);
    i += n;
  }
  return true;
}

std::string encode_utf8(uint32_t c) {
  std::string s;
  if (c < 0x80) {
    s += char(c);
  } else if (c < 0x800) {
    s += char(0xc0 | (c >> 6)), s += char(0x80 | (c & 0x3f));
  } else if (c < 0x10000) {
    s += char(0xe0 | (c >> 12)), s += char(0x80 | ((c >> 6) & 0x3f)), s += char(0x80 | (c & 0x3f));
  } else {
    s += char(0xf0 | (c >> 18)), s += char(0x80 | ((c >> 12) & 0x3f)), s += char(0x80 | ((c >> 6) & 0x3f));
    s += char(0x80 | (c & 0x3f));
  }
  return s;
}

void add_text(hb_buffer_t* buf, FT_Face face, const std::string& text, std::vector<std::string>& messages) {
  if (!is_windows_symbol_font(face)) {
    const int length = static_cast<int>(std::strlen(text.c_str()));
    hb_buffer_add_utf8(buf, text.c_str(), length, 0, length);
    return;
  }
  // Symbol fonts (Webdings): codes below 0x100 move to the 0xf000 page, one character at a time.
  std::vector<uint32_t> codes;
  if (!decode_utf8(text, codes)) {
    messages.push_back("Ignoring text with invalid UTF-8 encoding: \"" + text + "\"");
    return;
  }
  for (uint32_t c : codes) {
    const std::string one = encode_utf8(c < 0x100 ? 0xf000 + c : c);
    hb_buffer_add_utf8(buf, one.c_str(), static_cast<int>(one.size()), 0, static_cast<int>(one.size()));
  }
}

double x_offset_for(const std::string& halign, double width, std::vector<std::string>& messages) {
  if (halign == "right") return -width;
  if (halign == "center") return -width / 2.0;
  if (halign != "left")
    messages.push_back("Unknown value for the halign parameter (use \"left\", \"right\" or \"center\"): '" + halign + "'");
  return 0;
}

double y_offset_for(const std::string& valign, double ascend, double descend, std::vector<std::string>& messages) {
  if (valign == "top") return -ascend;
  if (valign == "center") return descend / 2.0 - ascend / 2.0;
  if (valign == "bottom") return descend;
  if (valign != "baseline")
    messages.push_back("Unknown value for the valign parameter (use \"baseline\", \"bottom\", \"top\" or \"center\"): '" +
                       valign + "'");
  return 0;
}

struct ShapedGlyph {
  Glyph glyph;
  hb_glyph_position_t pos;
};

}  // namespace

void detect_properties(TextParams& params) {
  const hb_script_t script = script_of(params);
  if (!is_ignored_script(script)) {
    char tag[5] = {0, 0, 0, 0, 0};
    hb_tag_to_string(hb_script_to_iso15924_tag(script), tag);
    params.script = tag;
  }
  hb_direction_t direction = hb_direction_from_string(params.direction.c_str(), -1);
  if (direction == HB_DIRECTION_INVALID) direction = hb_script_get_horizontal_direction(script);
  params.direction = hb_direction_to_string(direction);
}

std::vector<Polygon2d> layout_text(const TextParams& params, const FontMatch& font, std::vector<std::string>& messages) {
  std::vector<Polygon2d> glyphs;
  FT_Library library_raw = nullptr;
  if (!font.found || FT_Init_FreeType(&library_raw) != 0) return glyphs;
  const Library library(library_raw);
  const Face face = open_face(library.get(), font, messages);
  if (!face) return glyphs;
  if (FT_Set_Char_Size(face.get(), 0, kCharSize, 100, 100) != 0) {
    messages.push_back("Can't set font size for font " + params.font);
    return glyphs;
  }

  const HbFont hb_font(hb_ft_font_create(face.get(), nullptr));
  const HbBuffer buf(hb_buffer_create());
  hb_buffer_set_direction(buf.get(), hb_direction_from_string(params.direction.c_str(), -1));
  hb_buffer_set_script(buf.get(), hb_script_from_string(params.script.c_str(), -1));
  hb_buffer_set_language(buf.get(), hb_language_from_string(params.language.c_str(), -1));
  add_text(buf.get(), face.get(), params.text, messages);
  hb_shape(hb_font.get(), buf.get(), nullptr, 0);

  unsigned int count = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf.get(), &count);
  const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf.get(), &count);
  std::vector<ShapedGlyph> shaped;
  for (unsigned int i = 0; i < count; ++i) {
    const FT_UInt index = info[i].codepoint;
    const std::string where = std::to_string(index) + " for char at index " + std::to_string(i) + " in text '" + params.text + "'";
    if (FT_Load_Glyph(face.get(), index, FT_LOAD_DEFAULT) != 0) {
      messages.push_back("Could not load glyph " + where);
      continue;
    }
    FT_Glyph g = nullptr;
    if (FT_Get_Glyph(face->glyph, &g) != 0) {
      messages.push_back("Could not get glyph " + where);
      continue;
    }
    shaped.push_back({Glyph(g), pos[i]});
  }

  // The extent: along the line the advances, across it the grid-fitted boxes.
  const bool horizontal = HB_DIRECTION_IS_HORIZONTAL(hb_buffer_get_direction(buf.get()));
  double width = 0, ascend = 0, descend = 0;
  for (const ShapedGlyph& s : shaped) {
    FT_BBox box;
    FT_Glyph_Get_CBox(s.glyph.get(), FT_GLYPH_BBOX_GRIDFIT, &box);
    if (horizontal) {
      width += s.pos.x_advance * kUnscale * params.spacing;
      ascend = std::max(ascend, std::max(0.0, box.yMax * kUnscale));
      descend = std::max(descend, std::max(0.0, -box.yMin * kUnscale));
    } else {
      width = std::max(width, (box.xMax - box.xMin) * kUnscale);
      ascend += s.pos.y_advance * kUnscale * params.spacing;
    }
  }
  const double x_offset = x_offset_for(params.halign, width, messages);
  const double y_offset = y_offset_for(params.valign, ascend, descend, messages);

  GlyphDrawer drawer(params.segments, params.size);
  for (const ShapedGlyph& s : shaped) {
    const Vec2 offset{x_offset + s.pos.x_offset * kUnscale, y_offset + s.pos.y_offset * kUnscale};
    const Vec2 advance{s.pos.x_advance * kUnscale * params.spacing, s.pos.y_advance * kUnscale * params.spacing};
    if (s.glyph->format != FT_GLYPH_FORMAT_OUTLINE) {  // a bitmap-only face: nothing to draw
      drawer.draw(FT_Outline{}, offset, advance, glyphs);
      continue;
    }
    drawer.draw(reinterpret_cast<FT_OutlineGlyph>(s.glyph.get())->outline, offset, advance, glyphs);
  }
  return glyphs;
}

}  // namespace csgeval::geometry
