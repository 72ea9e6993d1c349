// OpenSCAD 2021.01's DrawingCallback: FreeType glyph outlines to Polygon2d outlines. Points come
// in FreeType's 26.6 units at OpenSCAD's char size and are divided by 1e5; a point is placed at
// size * (point + glyph offset + advance so far); every quadratic or cubic Bezier piece becomes
// `segments` straight segments at equal parameter steps.
#pragma once

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <vector>

#include "engine/geometry/polyset.hpp"

namespace csgeval::geometry {

class GlyphDrawer {
 public:
  GlyphDrawer(unsigned long segments, double size) : segments_(segments), size_(size) {}

  // One glyph: its contours drawn at `offset` (plus the advances of the glyphs before it) become
  // one sanitized Polygon2d appended to `out` (nothing for a glyph without contours); then
  // `advance` is added for the next glyph.
  void draw(const FT_Outline& outline, Vec2 offset, Vec2 advance, std::vector<Polygon2d>& out);

 private:
  static int move_to(const FT_Vector* to, void* self);
  static int line_to(const FT_Vector* to, void* self);
  static int conic_to(const FT_Vector* c1, const FT_Vector* to, void* self);
  static int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* self);
  void add_vertex(Vec2 v);
  void close_contour();

  unsigned long segments_;
  double size_;
  Vec2 pen_{}, offset_{}, advance_{};
  Outline2d contour_;
  Polygon2d glyph_;
};

}  // namespace csgeval::geometry
