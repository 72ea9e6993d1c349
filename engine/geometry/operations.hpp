// Operations on PolySets and Polygon2ds with OpenSCAD 2021.01's arithmetic: transformations,
// grid snapping, face tessellation, the convexity test, hulls, resize, extrusions, 2D booleans
// (Clipper), offset, 2D minkowski, projection. Node-level entry points are in geometry.hpp.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/geometry/fragments.hpp"
#include "engine/geometry/polyset.hpp"
#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::geometry {

// Row-major 4x4, as multmatrix() writes it: m[row][column].
using Matrix4 = std::array<std::array<double, 4>, 4>;
constexpr Matrix4 kIdentity{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};

// PolySet::transform: v = M * v with Eigen's Affine3d arithmetic (translation + linear * v), so
// results agree with OpenSCAD bit for bit; a mirroring matrix (det < 0) reverses every polygon.
// OpenSCAD applies nested multmatrix nodes one after the other (innermost first), not composed.
void transform(PolySet& ps, const Matrix4& m);
// Polygon2d under a multmatrix: the 2D affine part (rows/columns 0, 1, 3). A singular matrix
// empties the polygon (returns false: OpenSCAD warns "Scaling a 2D object with 0"); a
// non-positive determinant of a sanitized polygon re-sanitizes it (winding flips).
bool transform(Polygon2d& polygon, const Matrix4& m);
bool has_non_finite(const Matrix4& m);

// PolySet::quantizeVertices: snap to the 2^-20 grid by truncation, merging a vertex into an
// already-seen neighbouring grid cell (the order of visits matters), then drop consecutive
// duplicates and polygons left with < 3 vertices.
void quantize_vertices(PolySet& ps);

// PolysetUtils::tessellate_faces: vertices become float (as OpenSCAD's Reindexer<Vector3f>),
// consecutive duplicates go, polygons of > 3 vertices are triangulated. OpenSCAD uses libtess2's
// constrained Delaunay mode; here: a constrained Delaunay triangulation of the polygon projected
// along its dominant normal axis (the same projection libtess2 makes), which picks the same
// diagonals except for cocircular ties. `degenerate` counts polygons with < 3 vertices.
PolySet tessellate_faces(const PolySet& ps, int* degenerate = nullptr);

// Triangulates one simple polygon (3D, near planar) into index triples into `poly`, oriented as
// the polygon. Used by tessellate_faces and for planar faces on the way into a boolean.
void triangulate_polygon(std::span<const Vec3> poly, std::vector<std::array<uint32_t, 3>>& out);

// PolySet::is_convex(): the convex flag, else CGALUtils::is_approximately_convex on a
// tessellated PolySet (every dihedral angle within 0.1 degree of convex, one closed shell).
bool is_convex(const PolySet& tessellated);
bool is_approximately_convex(const PolySet& tessellated);

// CGALUtils::applyHull: the convex hull (exact predicates, CGAL's hull: exact_hull_3d.hpp) of all
// points; false when there are 3 points or fewer, or no facet. Facets are triangles,
// counter-clockwise seen from outside.
bool hull_3d(const std::vector<Vec3>& points, PolySet& result);
// CGAL::convex_hull_2 of all outline vertices, as applyHull2D (one counter-clockwise outline).
Polygon2d hull_2d(const std::vector<const Polygon2d*>& children);

// PolySet::resize / Polygon2d::resize: scale to newsize (0 = keep, or auto-scale with the
// largest given dimension where `autosize`).
void resize(PolySet& ps, const std::array<double, 3>& newsize, const std::array<bool, 3>& autosize);
void resize(Polygon2d& polygon, const std::array<double, 2>& newsize, const std::array<bool, 2>& autosize);

// Polygon2d::tessellate(): CGAL's constrained Delaunay triangulation of the outlines (Epick, the
// same insertion order), triangles inside by odd nesting level, at z = 0, counter-clockwise.
PolySet tessellate_2d(const Polygon2d& polygon);

// ---- 2D booleans with Clipper (clipper_booleans.cpp), OpenSCAD's fixed point 2^16 ----
enum class ClipOp { kUnion, kIntersection, kDifference };
// ClipperUtils::sanitize: even-odd union of the outlines (self-intersections resolved).
Polygon2d sanitize(const Polygon2d& polygon);
// ClipperUtils::apply: children in order; nullptr = an empty child (it still takes its place,
// so an empty first child of a difference gives an empty result).
Polygon2d clip(const std::vector<const Polygon2d*>& children, ClipOp op);
// ClipperUtils::applyMinkowski.
Polygon2d minkowski_2d(const std::vector<const Polygon2d*>& children);
enum class JoinType { kRound, kMiter, kSquare };
// offset(): ClipperOffset with OpenSCAD's arc tolerance from $fn/$fa/$fs and miter limit 2.
Polygon2d offset(const Polygon2d& polygon, double delta, JoinType join, const Resolution& res);
// projection(cut = false): every polygon of the mesh projected to z = 0 (both facings), unioned
// with non-zero winding, per child, then all children unioned (StrictlySimple).
Polygon2d project_polysets(const std::vector<const PolySet*>& children);

// ---- extrusions ----
struct LinearExtrude {
  double height = 100;
  bool center = false;
  double twist = 0;
  int slices = 0;  // 0 = not given
  double scale_x = 1, scale_y = 1;
  int convexity = 1;
  Resolution res;
};
// GeometryEvaluator::extrudePolygon for a sanitized polygon.
PolySet linear_extrude(const Polygon2d& polygon, const LinearExtrude& params);
// How many slices it makes (an integer, for any input: the memory budget asks first).
double linear_extrude_slices(const Polygon2d& polygon, const LinearExtrude& params);

struct RotateExtrude {
  double angle = 360;
  int convexity = 2;
  Resolution res;
};
// GeometryEvaluator::rotatePolygon. Throws nothing: returns false and sets `error` (OpenSCAD's
// message) when the profile has points on both sides of the Y axis.
bool rotate_extrude(const Polygon2d& polygon, const RotateExtrude& params, PolySet& result, std::string& error);

// ---- the path into a boolean (boolean_operand.cpp) ----
struct BooleanOperand {
  TriangleMesh mesh;        // counter-clockwise seen from outside
  bool convex_hull = false; // replaced by the convex hull of its snapped points
  // CGAL 2021 would refuse this operand ("The given mesh is not closed!") and OpenSCAD would drop
  // it from the boolean; the mesh is still returned (the engine may do better).
  bool openscad_drops = false;
  bool nonplanar_fallback = false;  // a face was not planar after snapping: float triangles used
  std::string note;                 // why it would be dropped, for a warning
};
// What OpenSCAD 2021's createNefPolyhedronFromPolySet sees for a world-space PolySet.
BooleanOperand to_boolean_operand(const PolySet& ps, bool snap_to_grid);

// The vertices of each part of a convex decomposition of a closed solid (CGAL's
// convex_decomposition_3, as OpenSCAD's minkowski); none when the mesh is not closed.
std::vector<std::vector<Vec3>> convex_parts(const TriangleMesh& solid);

}  // namespace csgeval::geometry
