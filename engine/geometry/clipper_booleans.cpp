// 2D booleans, sanitizing, minkowski, offset and mesh projection with Clipper 6.4.2, on
// OpenSCAD 2021.01's fixed point grid (coordinates times 2^16, truncated), as clipper-utils.cc.
#include <clipper.hpp>

#include <algorithm>
#include <cmath>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {
namespace {

namespace CL = ClipperLib;
constexpr double kScale = 1 << 16;  // OpenSCAD's CLIPPER_SCALE

// fromOutline2d: scale and truncate; unless told to keep it, make every path counter-clockwise
// (projected back faces come in clockwise).
CL::Path to_path(const Outline2d& o, bool keep_orientation) {
  CL::Path p;
  p.reserve(o.vertices.size());
  for (const Vec2& v : o.vertices) p.emplace_back(CL::cInt(v.x * kScale), CL::cInt(v.y * kScale));
  if (!keep_orientation && !CL::Orientation(p)) std::reverse(p.begin(), p.end());
  return p;
}

CL::Paths to_paths(const Polygon2d& poly) {
  CL::Paths r;
  for (const Outline2d& o : poly.outlines) r.push_back(to_path(o, poly.sanitized));
  return r;
}

// toPolygon2d: every node of the tree in order, orientation as `positive`, CleanPolygon, and
// paths that clean down to < 3 points dropped.
Polygon2d to_polygon(const CL::PolyTree& tree) {
  Polygon2d result;
  for (const CL::PolyNode* node = tree.GetFirst(); node; node = node->GetNext()) {
    Outline2d o;
    o.positive = CL::Orientation(node->Contour);
    CL::Path cleaned;
    CL::CleanPolygon(node->Contour, cleaned);
    if (cleaned.size() < 3) continue;
    for (const CL::IntPoint& ip : cleaned) o.vertices.push_back({1.0 * ip.X / kScale, 1.0 * ip.Y / kScale});
    result.outlines.push_back(std::move(o));
  }
  result.sanitized = true;
  return result;
}

void sanitize_paths(const CL::Paths& paths, CL::PolyTree& result) {
  CL::Clipper clipper;
  try {
    clipper.AddPaths(paths, CL::ptSubject, true);
  } catch (...) {
    // Clipper's range test: OpenSCAD warns "Range check failed for polygon. skipping".
  }
  clipper.Execute(CL::ctUnion, result, CL::pftEvenOdd);
}

CL::Paths process(const CL::Paths& polygons, CL::ClipType type, CL::PolyFillType fill) {
  CL::Paths result;
  CL::Clipper clipper;
  clipper.AddPaths(polygons, CL::ptSubject, true);
  clipper.Execute(type, result, fill);
  return result;
}

// Clipper's Minkowski without the union (OpenSCAD's minkowski_outline, for robustness): one
// quad per pair of edges, each counter-clockwise.
void minkowski_outline(const CL::Path& poly, const CL::Path& path, CL::Paths& quads) {
  const size_t poly_n = poly.size(), path_n = path.size();
  if (poly_n == 0 || path_n == 0) return;
  CL::Paths pp;
  pp.reserve(path_n);
  for (size_t i = 0; i < path_n; ++i) {
    CL::Path p;
    p.reserve(poly_n);
    for (const CL::IntPoint& q : poly) p.emplace_back(path[i].X + q.X, path[i].Y + q.Y);
    pp.push_back(std::move(p));
  }
  for (size_t i = 0; i < path_n; ++i)
    for (size_t j = 0; j < poly_n; ++j) {
      CL::Path quad{pp[i % path_n][j % poly_n], pp[(i + 1) % path_n][j % poly_n],
                    pp[(i + 1) % path_n][(j + 1) % poly_n], pp[i % path_n][(j + 1) % poly_n]};
      if (!CL::Orientation(quad)) CL::ReversePath(quad);
      quads.push_back(std::move(quad));
    }
}

// a translated to one point of each positive component of b (it lies inside the sum).
void fill_minkowski_insides(const CL::Paths& a, const CL::Paths& b, CL::Paths& target) {
  for (const CL::Path& b_path : b) {
    if (b_path.empty() || !CL::Orientation(b_path)) continue;
    const CL::IntPoint delta = b_path[0];
    for (const CL::Path& path : a) {
      target.push_back(path);
      for (CL::IntPoint& p : target.back()) p.X += delta.X, p.Y += delta.Y;
    }
  }
}

}  // namespace

Polygon2d sanitize(const Polygon2d& polygon) {
  CL::PolyTree tree;
  sanitize_paths(to_paths(polygon), tree);
  Polygon2d r = to_polygon(tree);
  r.convexity = polygon.convexity;
  return r;
}

Polygon2d clip(const std::vector<const Polygon2d*>& children, ClipOp op) {
  std::vector<CL::Paths> paths_vector;
  for (const Polygon2d* p : children) {
    CL::Paths paths;
    if (p) {
      paths = to_paths(*p);
      if (!p->sanitized) {
        CL::PolyTree tree;
        sanitize_paths(paths, tree);
        CL::PolyTreeToPaths(tree, paths);
      }
    }
    paths_vector.push_back(std::move(paths));
  }
  CL::Clipper clipper;
  CL::PolyTree result;
  if (op == ClipOp::kIntersection && paths_vector.size() >= 2) {
    // A sequence of binary intersections.
    CL::Paths source = paths_vector[0];
    for (size_t i = 1; i < paths_vector.size(); ++i) {
      clipper.AddPaths(source, CL::ptSubject, true);
      clipper.AddPaths(paths_vector[i], CL::ptClip, true);
      clipper.Execute(CL::ctIntersection, result, CL::pftNonZero, CL::pftNonZero);
      if (i != paths_vector.size() - 1) {
        CL::PolyTreeToPaths(result, source);
        clipper.Clear();
      }
    }
    return to_polygon(result);
  }
  bool first = true;
  for (const CL::Paths& paths : paths_vector) {
    clipper.AddPaths(paths, first ? CL::ptSubject : CL::ptClip, true);
    first = false;
  }
  const CL::ClipType type = op == ClipOp::kUnion ? CL::ctUnion
                            : op == ClipOp::kIntersection ? CL::ctIntersection
                                                          : CL::ctDifference;
  clipper.Execute(type, result, CL::pftNonZero, CL::pftNonZero);
  return to_polygon(result);
}

Polygon2d minkowski_2d(const std::vector<const Polygon2d*>& children) {
  if (children.size() == 1) return children[0] ? *children[0] : Polygon2d{};
  CL::Clipper c;
  CL::Paths lhs = children[0] ? to_paths(*children[0]) : CL::Paths{};
  for (size_t i = 1; i < children.size(); ++i) {
    if (!children[i]) continue;
    CL::Paths terms;
    const CL::Paths rhs = to_paths(*children[i]);
    for (const CL::Path& rhs_path : rhs)
      for (const CL::Path& lhs_path : lhs) minkowski_outline(lhs_path, rhs_path, terms);
    fill_minkowski_insides(lhs, rhs, terms);
    fill_minkowski_insides(rhs, lhs, terms);
    c.Clear();
    c.AddPaths(terms, CL::ptSubject, true);
    if (i != children.size() - 1) c.Execute(CL::ctUnion, lhs, CL::pftNonZero, CL::pftNonZero);
  }
  CL::PolyTree tree;
  c.Execute(CL::ctUnion, tree, CL::pftNonZero, CL::pftNonZero);
  return to_polygon(tree);
}

Polygon2d offset(const Polygon2d& polygon, double delta, JoinType join, const Resolution& res) {
  // ClipperLib: steps per full circle = pi / acos(1 - arc_tolerance / |delta|); OpenSCAD picks the
  // tolerance that gives get_fragments_from_r(|delta|) steps.
  const double n = get_fragments_from_r(std::abs(delta), res);
  const double arc_tolerance = std::abs(delta) * (1 - cos_degrees(180 / n));
  constexpr double kMiterLimit = 1000000.0;  // OpenSCAD's fixed value (no chamfer on jtMiter)
  CL::ClipperOffset co(kMiterLimit, arc_tolerance * kScale);
  const CL::JoinType jt = join == JoinType::kRound ? CL::jtRound : join == JoinType::kMiter ? CL::jtMiter : CL::jtSquare;
  co.AddPaths(to_paths(polygon), jt, CL::etClosedPolygon);
  CL::PolyTree tree;
  co.Execute(tree, delta * kScale);
  return to_polygon(tree);
}

Polygon2d project_polysets(const std::vector<const PolySet*>& children) {
  CL::Clipper sum;
  for (const PolySet* ps : children) {
    if (!ps) continue;
    // PolysetUtils::project: every polygon, both facings; then a non-zero union per child so
    // polygons sharing edges make no holes.
    CL::Paths paths;
    for (size_t i = 0; i < ps->polygon_count(); ++i) {
      Outline2d o;
      for (const Vec3& v : ps->polygon(i)) o.vertices.push_back({v.x, v.y});
      paths.push_back(to_path(o, false));
    }
    sum.AddPaths(process(paths, CL::ctUnion, CL::pftNonZero), CL::ptSubject, true);
  }
  CL::PolyTree tree;
  sum.StrictlySimple(true);  // without it, results tend to self-intersect (OpenSCAD's note)
  sum.Execute(CL::ctUnion, tree, CL::pftNonZero, CL::pftNonZero);
  return to_polygon(tree);
}

}  // namespace csgeval::geometry
