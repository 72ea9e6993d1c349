// linear_extrude as OpenSCAD 2021.01's GeometryEvaluator::extrudePolygon / add_slice, with
// Eigen doing the 2D affine arithmetic as in OpenSCAD's binary.
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {
namespace {

Eigen::Matrix3d rotate_degrees(double angle) {
  const double s = sin_degrees(angle), c = cos_degrees(angle);
  Eigen::Matrix3d m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

Eigen::Affine2d slice_transform(const Eigen::Vector2d& scale, double rot) {
  return Eigen::Affine2d(Eigen::Scaling(scale) * Eigen::Affine2d(rotate_degrees(-rot)));
}

// Compares diagonal lengths with 10 ppm tolerance: -1 shorter, 0 about equal, 1 longer.
int sgn_vdiff(const Eigen::Vector2d& v1, const Eigen::Vector2d& v2) {
  constexpr double ratio_threshold = 1e5;
  const double l1 = v1.norm(), l2 = v2.norm();
  const double scale = l1 + l2;
  const double diff = 2 * std::fabs(l1 - l2) * ratio_threshold;
  return diff > scale ? (l1 < l2 ? -1 : 1) : 0;
}

// One slice between two transformed copies of every outline; each quad splits along its shorter
// diagonal (ties by twist direction and hole-ness), except at a zero-scaled top.
void add_slice(PolySet& ps, const Polygon2d& poly, double rot1, double rot2, double h1, double h2,
               const Eigen::Vector2d& scale1, const Eigen::Vector2d& scale2) {
  const Eigen::Affine2d trans1 = slice_transform(scale1, rot1);
  const Eigen::Affine2d trans2 = slice_transform(scale2, rot2);
  const bool any_zero = scale2[0] == 0 || scale2[1] == 0;
  const bool any_non_zero = scale2[0] != 0 || scale2[1] != 0;
  const bool back_twist = rot2 <= rot1;
  auto v3 = [](const Eigen::Vector2d& v, double z) { return Vec3{v[0], v[1], z}; };
  for (const Outline2d& o : poly.outlines) {
    if (o.vertices.empty()) continue;
    const size_t n = o.vertices.size();
    auto at = [&](size_t i) { return Eigen::Vector2d(o.vertices[i % n].x, o.vertices[i % n].y); };
    Eigen::Vector2d prev1 = trans1 * at(0);
    Eigen::Vector2d prev2 = trans2 * at(0);
    const bool flip = (!o.positive) != back_twist;
    for (size_t i = 1; i <= n; ++i) {
      const Eigen::Vector2d curr1 = trans1 * at(i);
      const Eigen::Vector2d curr2 = trans2 * at(i);
      const int diff_sign = sgn_vdiff(prev1 - curr2, curr1 - prev2);
      const bool splitfirst = diff_sign == -1 || (diff_sign == 0 && !flip);
      const bool second = !any_zero || (any_non_zero && prev2 != curr2);
      // insert_vertex order, as OpenSCAD (each triangle ends up reversed).
      auto triangle = [&](Vec3 a, Vec3 b, Vec3 c) {
        ps.begin_polygon();
        ps.insert_vertex(a), ps.insert_vertex(b), ps.insert_vertex(c);
      };
      const Vec3 p1 = v3(prev1, h1), p2 = v3(prev2, h2), c1 = v3(curr1, h1), c2 = v3(curr2, h2);
      if (splitfirst != any_zero) {
        triangle(p1, c2, c1);
        if (second) triangle(c2, p1, p2);
      } else {
        triangle(p1, p2, c1);
        if (second) triangle(p2, c2, c1);
      }
      prev1 = curr1;
      prev2 = curr2;
    }
  }
}

void translate_z(PolySet& ps, double z) {
  for (Vec3& p : ps.points) p.z += z;
}

}  // namespace

// The slices given, else as many as the twist or the non-uniform scale needs (extrudePolygon).
double linear_extrude_slices(const Polygon2d& poly, const LinearExtrude& node) {
  if (node.slices > 0) return node.slices;
  if (node.twist != 0) {
    double max_r1_sqr = 0;
    for (const Outline2d& o : poly.outlines)
      for (const Vec2& v : o.vertices) max_r1_sqr = std::fmax(max_r1_sqr, Eigen::Vector2d(v.x, v.y).squaredNorm());
    if ((node.scale_x == 1.0 && node.scale_y == 1.0) || node.scale_x != node.scale_y)
      return helix_slices(max_r1_sqr, node.height, node.twist, node.res);
    return conical_helix_slices(max_r1_sqr, node.height, node.twist, node.scale_x, node.res);
  }
  if (node.scale_x != node.scale_y) {
    double max_delta_sqr = 0;
    const Eigen::Vector2d scale(node.scale_x, node.scale_y);
    for (const Outline2d& o : poly.outlines)
      for (const Vec2& v : o.vertices) {
        const Eigen::Vector2d w(v.x, v.y);
        max_delta_sqr = std::fmax(max_delta_sqr, (w - w.cwiseProduct(scale)).squaredNorm());
      }
    return diagonal_slices(max_delta_sqr, node.height, node.res);
  }
  return 1;
}

PolySet linear_extrude(const Polygon2d& poly, const LinearExtrude& node) {
  PolySet ps;
  // A twist or a non-uniform scale makes a convex polygon into an unknown polyhedron.
  Convexity convex = is_convex(poly) ? Convexity::kConvex : Convexity::kNotConvex;
  if (convex == Convexity::kConvex && (node.twist != 0 || node.scale_x != node.scale_y)) convex = Convexity::kUnknown;
  ps.convex = convex;
  ps.convexity = node.convexity;
  if (node.height <= 0) return ps;
  const double h1 = node.center ? -node.height / 2.0 : 0;
  const double h2 = node.center ? +node.height / 2.0 : node.height;

  PolySet bottom = tessellate_2d(poly);
  for (size_t i = 0; i < bottom.polygon_count(); ++i) bottom.reverse_polygon(i);
  for (Vec3& p : bottom.points) p.z += h1;  // translate_PolySet: v += (0, 0, h1)
  ps.append(bottom);
  if (node.scale_x > 0 && node.scale_y > 0) {
    Polygon2d top_poly = poly;
    const Eigen::Affine2d trans(Eigen::Scaling(node.scale_x, node.scale_y) * Eigen::Affine2d(rotate_degrees(-node.twist)));
    for (Outline2d& o : top_poly.outlines)
      for (Vec2& v : o.vertices) {
        const Eigen::Vector2d w = trans * Eigen::Vector2d(v.x, v.y);
        v = {w[0], w[1]};
      }
    PolySet top = tessellate_2d(top_poly);
    translate_z(top, h2);
    ps.append(top);
  }

  const size_t slices = size_t(linear_extrude_slices(poly, node));
  for (unsigned int j = 0; j < slices; j++) {
    const double rot1 = node.twist * j / slices;
    const double rot2 = node.twist * (j + 1) / slices;
    const double height1 = h1 + (h2 - h1) * j / slices;
    const double height2 = h1 + (h2 - h1) * (j + 1) / slices;
    const Eigen::Vector2d scale1(1 - (1 - node.scale_x) * j / slices, 1 - (1 - node.scale_y) * j / slices);
    const Eigen::Vector2d scale2(1 - (1 - node.scale_x) * (j + 1) / slices, 1 - (1 - node.scale_y) * (j + 1) / slices);
    add_slice(ps, poly, rot1, rot2, height1, height2, scale1, scale2);
  }
  return ps;
}

}  // namespace csgeval::geometry
