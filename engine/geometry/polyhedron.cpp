// polyhedron() and polygon() from their point and index lists (OpenSCAD 2021.01 primitives.cc).
#include <cmath>

#include "engine/geometry/arguments.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/geometry/value_meshing.hpp"

namespace csgeval::geometry {

using parser::Value;

// Faces are clockwise seen from outside in the input; insert_vertex reverses each to the
// PolySet's counter-clockwise. As primitives.cc: `points` and `faces` that are not lists are
// empty lists (Value::toVector), a face that is not a list has no points, an index out of range
// is skipped with a warning, and a point that is not 2 or 3 finite numbers is OpenSCAD's ERROR
// that ends the polyhedron with the faces read so far.
PolySet mesh_polyhedron(const Arguments& args) {
  PolySet p;
  p.convexity = std::max(1, int(args.number("convexity", 1)));
  const Value* points = args.get("points");
  const Value* faces = args.get("faces");
  if (!faces || faces->is_undef()) {
    faces = args.get("triangles");
    if (faces && !faces->is_undef()) args.deprecated("polyhedron(triangles=[]) will be removed in future releases. Use polyhedron(faces=[]) instead.");
  }
  if (!faces || !faces->is_vector()) return p;
  static const Value::Vector kNone;
  const auto& pts = points && points->is_vector() ? points->vector() : kNone;
  std::vector<Vec3> coords(pts.size());
  std::vector<char> checked(pts.size(), 0);
  size_t face_i = 0;
  for (const Value& face : faces->vector()) {
    p.begin_polygon();
    size_t fp_i = 0;
    for (const Value& idx_v : face.is_vector() ? face.vector() : kNone) {
      const double d = idx_v.is_number() ? idx_v.number() : 0;  // Value::toDouble
      const bool in_range = d >= 0 && d < double(pts.size());
      if (!in_range) {
        args.warn("Point index " + to_echo_string(idx_v) + " is out of bounds (from faces[" + std::to_string(face_i) +
                  "][" + std::to_string(fp_i) + "])");
      } else {
        const size_t pt_i = size_t(d);
        if (!checked[pt_i]) {
          double x, y, z;
          if (!get_vec3_default_z(pts[pt_i], x, y, z, 0.0) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
            args.soft_failure("points", "Unable to convert points[" + std::to_string(pt_i) + "] = " + to_echo_string(pts[pt_i]) +
                                            " to a vec3 of numbers", true);
            return p;  // with the faces so far, the current one partial, as primitives.cc
          }
          coords[pt_i] = {x, y, z};
          checked[pt_i] = 1;
        }
        p.insert_vertex(coords[pt_i]);
      }
      ++fp_i;
    }
    ++face_i;
  }
  return p;
}

// Points as one outline when `paths` is empty/undef (and there are > 2 points), else one outline
// per path. Not sanitized: the caller runs Clipper's even-odd union over it.
Polygon2d mesh_polygon(const Arguments& args) {
  Polygon2d p;
  p.convexity = std::max(1, int(args.number("convexity", 1)));
  const Value* points = args.get("points");
  const Value* paths = args.get("paths");
  std::vector<Vec2> outline;
  if (points && points->is_vector()) {
    size_t i = 0;
    for (const Value& v : points->vector()) {
      double x, y;
      if (!get_vec2(v, x, y) || std::isinf(x) || std::isinf(y)) {
        args.soft_failure("points", "Unable to convert points[" + std::to_string(i) + "] = " + to_echo_string(v) + " to a vec2 of numbers", true);
        return p;  // primitives.cc returns the empty polygon
      }
      outline.push_back({x, y});
      ++i;
    }
  }  // anything but a list is an empty list (Value::toVector)
  const bool no_paths = !paths || !paths->is_vector() || paths->vector().empty();
  if (no_paths) {
    if (outline.size() > 2) p.outlines.push_back({outline, true});
    return p;
  }
  size_t path_i = 0;
  for (const Value& path : paths->vector()) {
    Outline2d o;
    size_t k = 0;
    if (path.is_vector())
      for (const Value& index : path.vector()) {
        const double d = index.is_number() ? index.number() : 0;
        if (d >= 0 && d < double(outline.size())) o.vertices.push_back(outline[size_t(d)]);
        else args.warn("Point index " + to_echo_string(index) + " is out of bounds (from paths[" + std::to_string(path_i) + "][" + std::to_string(k) + "])");
        ++k;
      }
    p.outlines.push_back(std::move(o));
    ++path_i;
  }
  return p;
}

}  // namespace csgeval::geometry
