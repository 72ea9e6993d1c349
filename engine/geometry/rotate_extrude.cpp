// rotate_extrude as OpenSCAD 2021.01's GeometryEvaluator::rotatePolygon: rings of the profile
// around Z (x -> x sin a, y -> x cos a, z = y), end caps for angles below 360.
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {
namespace {

// OpenSCAD's angle_axis_degrees (Rodrigues, dividing by |v| as little as possible).
Eigen::Matrix3d angle_axis_degrees(double a, const Eigen::Vector3d& v) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  const double s = sin_degrees(a), c = cos_degrees(a);
  const double sq = v.squaredNorm();
  if (sq > 0) {
    const Eigen::Vector3d cv = v * ((1 - c) / sq);
    const Eigen::Vector3d us = v.normalized() * s;
    m << cv[0] * v[0] + c, cv[1] * v[0] - us[2], cv[2] * v[0] + us[1],
         cv[0] * v[1] + us[2], cv[1] * v[1] + c, cv[2] * v[1] - us[0],
         cv[0] * v[2] - us[1], cv[1] * v[2] + us[0], cv[2] * v[2] + c;
  }
  return m;
}

void apply(PolySet& ps, const Eigen::Matrix3d& linear) {
  const Eigen::Affine3d t(linear);
  for (Vec3& p : ps.points) {
    const Eigen::Vector3d v = t * Eigen::Vector3d(p.x, p.y, p.z);
    p = {v[0], v[1], v[2]};
  }
}

void fill_ring(std::vector<Vec3>& ring, const Outline2d& o, double a, bool flip) {
  const size_t n = o.vertices.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& v = o.vertices[flip ? n - 1 - i : i];
    ring[i] = {v.x * sin_degrees(a), v.x * cos_degrees(a), v.y};
  }
}

}  // namespace

bool rotate_extrude(const Polygon2d& poly, const RotateExtrude& node, PolySet& ps, std::string& error) {
  ps = PolySet{};
  ps.convexity = node.convexity;
  if (node.angle == 0) return true;
  double min_x = 0, max_x = 0;
  for (const Outline2d& o : poly.outlines)
    for (const Vec2& v : o.vertices) {
      min_x = std::fmin(min_x, v.x);
      max_x = std::fmax(max_x, v.x);
      if ((max_x - min_x) > max_x && (max_x - min_x) > std::fabs(min_x)) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "all points for rotate_extrude() must have the same X coordinate sign (range is %.2f -> %.2f)",
                      min_x, max_x);
        error = buf;
        return false;
      }
    }
  const unsigned int fragments =
      (unsigned int)std::fmax(get_fragments_from_r(max_x - min_x, node.res) * std::abs(node.angle) / 360, 1);
  const bool flip_faces = (min_x >= 0 && node.angle > 0 && node.angle != 360) ||
                          (min_x < 0 && (node.angle < 0 || node.angle == 360));
  if (node.angle != 360) {
    PolySet start = tessellate_2d(poly);
    apply(start, angle_axis_degrees(90, Eigen::Vector3d::UnitX()));
    if (!flip_faces)
      for (size_t i = 0; i < start.polygon_count(); ++i) start.reverse_polygon(i);
    ps.append(start);
    PolySet end = tessellate_2d(poly);
    apply(end, angle_axis_degrees(node.angle, Eigen::Vector3d::UnitZ()) * angle_axis_degrees(90, Eigen::Vector3d::UnitX()));
    if (flip_faces)
      for (size_t i = 0; i < end.polygon_count(); ++i) end.reverse_polygon(i);
    ps.append(end);
  }
  for (const Outline2d& o : poly.outlines) {
    const size_t n = o.vertices.size();
    std::vector<Vec3> rings[2] = {std::vector<Vec3>(n), std::vector<Vec3>(n)};
    fill_ring(rings[0], o, node.angle == 360 ? -90 : 90, flip_faces);
    for (unsigned int j = 0; j < fragments; ++j) {
      const double a = node.angle == 360 ? -90 + ((j + 1) % fragments) * 360.0 / fragments  // from -X, legacy
                                         : 90 - (j + 1) * node.angle / fragments;           // from +X
      fill_ring(rings[(j + 1) % 2], o, a, flip_faces);
      const auto& r0 = rings[j % 2];
      const auto& r1 = rings[(j + 1) % 2];
      for (size_t i = 0; i < n; ++i) {
        ps.begin_polygon();
        ps.insert_vertex(r0[i]);
        ps.insert_vertex(r1[(i + 1) % n]);
        ps.insert_vertex(r0[(i + 1) % n]);
        ps.begin_polygon();
        ps.insert_vertex(r0[i]);
        ps.insert_vertex(r1[i]);
        ps.insert_vertex(r1[(i + 1) % n]);
      }
    }
  }
  return true;
}

}  // namespace csgeval::geometry
