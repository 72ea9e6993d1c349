#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {

// Eigen itself does the arithmetic, with OpenSCAD's types (Transform3d = Affine3d), so that the
// operation order (t + ((m0 x + m1 y) + m2 z)) is the one OpenSCAD's binary executes.
void transform(PolySet& ps, const Matrix4& m) {
  Eigen::Affine3d t;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t.matrix()(r, c) = m[r][c];
  const bool mirrored = t.matrix().determinant() < 0;
  for (Vec3& p : ps.points) {
    const Eigen::Vector3d v = t * Eigen::Vector3d(p.x, p.y, p.z);
    p = {v[0], v[1], v[2]};
  }
  if (mirrored)
    for (size_t i = 0; i < ps.polygon_count(); ++i) ps.reverse_polygon(i);
}

bool transform(Polygon2d& polygon, const Matrix4& m) {
  Eigen::Affine2d t;
  t.matrix() << m[0][0], m[0][1], m[0][3], m[1][0], m[1][1], m[1][3], m[3][0], m[3][1], m[3][3];
  const double det = t.matrix().determinant();
  if (det == 0) {
    polygon.outlines.clear();
    return false;
  }
  for (Outline2d& o : polygon.outlines)
    for (Vec2& p : o.vertices) {
      const Eigen::Vector2d v = t * Eigen::Vector2d(p.x, p.y);
      p = {v[0], v[1]};
    }
  if (polygon.sanitized && det <= 0) polygon = sanitize(polygon);
  return true;
}

bool has_non_finite(const Matrix4& m) {
  for (const auto& row : m)
    for (double v : row)
      if (!std::isfinite(v)) return true;
  return false;
}

// PolySet::resize: scale factors newsize/size; `auto` axes take the factor of the largest
// requested dimension.
void resize(PolySet& ps, const std::array<double, 3>& newsize, const std::array<bool, 3>& autosize) {
  const Box3 b = bounding_box(ps);
  int maxdim = 0;
  for (int i = 1; i < 3; ++i)
    if (newsize[i] > newsize[maxdim]) maxdim = i;
  double scale[3] = {1, 1, 1};
  for (int i = 0; i < 3; ++i)
    if (newsize[i] > 0) scale[i] = newsize[i] / (b.max[i] - b.min[i]);
  const double autoscale = scale[maxdim];
  Matrix4 m = kIdentity;
  for (int i = 0; i < 3; ++i) m[i][i] = !autosize[i] || newsize[i] > 0 ? scale[i] : autoscale;
  transform(ps, m);
}

void resize(Polygon2d& polygon, const std::array<double, 2>& newsize, const std::array<bool, 2>& autosize) {
  const Box3 b = bounding_box(polygon);
  const double size[2] = {b.max.x - b.min.x, b.max.y - b.min.y};
  const int maxdim = (newsize[1] != 0 && newsize[1] > newsize[0]) ? 1 : 0;
  const double scale[2] = {newsize[0] > 0 ? newsize[0] / size[0] : 1, newsize[1] > 0 ? newsize[1] / size[1] : 1};
  const double autoscale = newsize[maxdim] > 0 ? newsize[maxdim] / size[maxdim] : 1;
  Matrix4 m = kIdentity;
  m[0][0] = !autosize[0] || newsize[0] > 0 ? scale[0] : autoscale;
  m[1][1] = !autosize[1] || newsize[1] > 0 ? scale[1] : autoscale;
  transform(polygon, m);
}

}  // namespace csgeval::geometry
