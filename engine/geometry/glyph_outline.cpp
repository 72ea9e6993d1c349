#include "engine/geometry/glyph_outline.hpp"

#include <cmath>

namespace csgeval::geometry {
namespace {

constexpr double kOutlineScale = 1e5;  // FreetypeRenderer::scale (also the char size given to FreeType)

Vec2 scaled(const FT_Vector* v) {
  return {static_cast<double>(v->x) / kOutlineScale, static_cast<double>(v->y) / kOutlineScale};
}

GlyphDrawer& drawer(void* self) { return *static_cast<GlyphDrawer*>(self); }

}  // namespace

void GlyphDrawer::draw(const FT_Outline& outline, Vec2 offset, Vec2 advance, std::vector<Polygon2d>& out) {
  glyph_ = Polygon2d{};
  glyph_.sanitized = true;  // as the font draws it: Clipper's non-zero union sorts it out
  offset_ = offset;
  FT_Outline_Funcs funcs{};
  funcs.move_to = &GlyphDrawer::move_to;
  funcs.line_to = &GlyphDrawer::line_to;
  funcs.conic_to = &GlyphDrawer::conic_to;
  funcs.cubic_to = &GlyphDrawer::cubic_to;
  FT_Outline copy = outline;  // FT_Outline_Decompose takes a non-const outline; it does not change it
  FT_Outline_Decompose(&copy, &funcs, this);
  advance_ = advance_ + advance;
  close_contour();
  if (!glyph_.outlines.empty()) out.push_back(std::move(glyph_));
}

// size * (v + offset + advance), in this order of operations (Eigen's, per coordinate).
void GlyphDrawer::add_vertex(Vec2 v) {
  contour_.vertices.push_back(size_ * ((v + offset_) + advance_));
}

void GlyphDrawer::close_contour() {
  if (contour_.vertices.empty()) return;
  glyph_.outlines.push_back(std::move(contour_));
  contour_ = Outline2d{};
}

int GlyphDrawer::move_to(const FT_Vector* to, void* self) {
  GlyphDrawer& d = drawer(self);
  d.close_contour();
  d.add_vertex(scaled(to));
  d.pen_ = scaled(to);
  return 0;
}

int GlyphDrawer::line_to(const FT_Vector* to, void* self) {
  GlyphDrawer& d = drawer(self);
  d.add_vertex(scaled(to));
  d.pen_ = scaled(to);
  return 0;
}

// Quadratic Bezier: pen (1-a)^2 + c1 2 (1-a) a + to a^2, a = i / segments for i = 1..segments, with
// DrawingCallback's expression (and so its rounding).
int GlyphDrawer::conic_to(const FT_Vector* c1_ft, const FT_Vector* to_ft, void* self) {
  GlyphDrawer& d = drawer(self);
  const Vec2 p = d.pen_, c1 = scaled(c1_ft), to = scaled(to_ft);
  for (unsigned long i = 1; i <= d.segments_; ++i) {
    const double a = i * (1.0 / static_cast<double>(d.segments_));
    const double w0 = std::pow(1 - a, 2), w2 = std::pow(a, 2);
    d.add_vertex({p.x * w0 + c1.x * 2 * std::pow(1 - a, 1) * a + to.x * w2,
                  p.y * w0 + c1.y * 2 * std::pow(1 - a, 1) * a + to.y * w2});
  }
  d.pen_ = to;
  return 0;
}

// Cubic Bezier: pen (1-a)^3 + c1 3 (1-a)^2 a + c2 3 (1-a) a^2 + to a^3.
int GlyphDrawer::cubic_to(const FT_Vector* c1_ft, const FT_Vector* c2_ft, const FT_Vector* to_ft, void* self) {
  GlyphDrawer& d = drawer(self);
  const Vec2 p = d.pen_, c1 = scaled(c1_ft), c2 = scaled(c2_ft), to = scaled(to_ft);
  for (unsigned long i = 1; i <= d.segments_; ++i) {
    const double a = i * (1.0 / static_cast<double>(d.segments_));
    const double w0 = std::pow(1 - a, 3), w1 = std::pow(1 - a, 2), w2 = std::pow(1 - a, 1), a2 = std::pow(a, 2),
                 a3 = std::pow(a, 3);
    d.add_vertex({p.x * w0 + c1.x * 3 * w1 * a + c2.x * 3 * w2 * a2 + to.x * a3,
                  p.y * w0 + c1.y * 3 * w1 * a + c2.y * 3 * w2 * a2 + to.y * a3});
  }
  d.pen_ = to;
  return 0;
}

}  // namespace csgeval::geometry
