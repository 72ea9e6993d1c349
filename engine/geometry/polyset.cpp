#include "engine/geometry/polyset.hpp"

#include <algorithm>

namespace csgeval::geometry {

void PolySet::append(const PolySet& other) {
  const uint32_t base = static_cast<uint32_t>(points.size());
  points.insert(points.end(), other.points.begin(), other.points.end());
  for (size_t i = 1; i < other.offsets.size(); ++i) offsets.push_back(base + other.offsets[i]);
}

void PolySet::reverse_polygon(size_t i) {
  std::reverse(points.begin() + offsets[i], points.begin() + offsets[i + 1]);
}

bool is_convex(const Polygon2d& polygon) {
  if (polygon.outlines.size() > 1) return false;
  if (polygon.outlines.empty()) return true;
  const auto& pts = polygon.outlines[0].vertices;
  const size_t n = pts.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 d1 = pts[(i + 1) % n] - pts[i];
    const Vec2 d2 = pts[(i + 2) % n] - pts[(i + 1) % n];
    if (d1.x * d2.y - d1.y * d2.x < 0) return false;
  }
  return true;
}

Box3 bounding_box(const PolySet& ps) {
  Box3 b;
  for (const Vec3& p : ps.points)
    for (int k = 0; k < 3; ++k) {
      b.min[k] = std::min(b.min[k], p[k]);
      b.max[k] = std::max(b.max[k], p[k]);
    }
  return b;
}

Box3 bounding_box(const Polygon2d& polygon) {
  Box3 b;
  for (const Outline2d& o : polygon.outlines)
    for (const Vec2& v : o.vertices) {
      b.min.x = std::min(b.min.x, v.x), b.max.x = std::max(b.max.x, v.x);
      b.min.y = std::min(b.min.y, v.y), b.max.y = std::max(b.max.y, v.y);
      b.min.z = std::min(b.min.z, 0.0), b.max.z = std::max(b.max.z, 0.0);
    }
  return b;
}

double signed_area(const Polygon2d& p) {
  double twice = 0;
  for (const Outline2d& o : p.outlines)
    for (size_t i = 0; i < o.vertices.size(); ++i) {
      const Vec2 &a = o.vertices[i], &b = o.vertices[(i + 1) % o.vertices.size()];
      twice += a.x * b.y - a.y * b.x;
    }
  return twice / 2;
}

}  // namespace csgeval::geometry
