// Constrained Delaunay triangulations (CGAL, Epick) for 2D tessellation and for 3D faces.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <list>
#include <cstring>
#include <map>
#include <unordered_map>

#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {
namespace {

struct FaceInfo {
  int nesting_level = 42;
  bool in_domain() const { return nesting_level % 2 == 1; }
};
struct VertexInfo {
  int index = -1;  // input vertex, -1 for a constructed intersection point
};
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Nesting levels from the infinite face across constrained edges (Polygon2d-CGAL.cc's
// mark_domains): odd levels are inside.
void mark_domains(Cdt& cdt, Cdt::Face_handle start, int index, std::list<Cdt::Edge>& border) {
  if (start->info().nesting_level != -1) return;
  std::list<Cdt::Face_handle> queue{start};
  while (!queue.empty()) {
    auto fh = queue.front();
    queue.pop_front();
    if (fh->info().nesting_level != -1) continue;
    fh->info().nesting_level = index;
    for (int i = 0; i < 3; ++i) {
      Cdt::Edge e(fh, i);
      auto n = fh->neighbor(i);
      if (n->info().nesting_level == -1) {
        if (cdt.is_constrained(e)) border.push_back(e);
        else queue.push_back(n);
      }
    }
  }
}

void mark_domains(Cdt& cdt) {
  for (auto it = cdt.all_faces_begin(); it != cdt.all_faces_end(); ++it) it->info().nesting_level = -1;
  std::list<Cdt::Edge> border;
  mark_domains(cdt, cdt.infinite_face(), 0, border);
  while (!border.empty()) {
    Cdt::Edge e = border.front();
    border.pop_front();
    auto n = e.first->neighbor(e.second);
    if (n->info().nesting_level == -1) mark_domains(cdt, n, e.first->info().nesting_level + 1, border);
  }
}

// Inserts closed contours as OpenSCAD does: the last point first, then each point with a
// constraint from the previous distinct one.
bool insert_contours(Cdt& cdt, const std::vector<std::vector<Vec2>>& contours) {
  try {
    int index = 0;
    for (const auto& c : contours) {
      if (c.empty()) continue;
      auto prev = cdt.insert(K::Point_2(c.back().x, c.back().y));
      prev->info().index = index + int(c.size()) - 1;
      for (size_t i = 0; i < c.size(); ++i) {
        auto curr = cdt.insert(K::Point_2(c[i].x, c[i].y));
        if (curr->info().index < 0) curr->info().index = index + int(i);
        if (prev != curr) {
          cdt.insert_constraint(prev, curr);
          prev = curr;
        }
      }
      index += int(c.size());
    }
  } catch (const std::exception&) {
    return false;  // CGAL precondition (NaN, ...): OpenSCAD gives no tessellation either
  }
  return true;
}

}  // namespace

PolySet tessellate_2d(const Polygon2d& polygon) {
  PolySet ps;
  std::vector<std::vector<Vec2>> contours;
  for (const Outline2d& o : polygon.outlines) contours.push_back(o.vertices);
  Cdt cdt;
  if (!insert_contours(cdt, contours)) return ps;
  mark_domains(cdt);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->info().in_domain()) continue;
    ps.begin_polygon();
    for (int i = 0; i < 3; ++i) ps.append_vertex({f->vertex(i)->point().x(), f->vertex(i)->point().y(), 0});
  }
  return ps;
}

void triangulate_polygon(std::span<const Vec3> poly, std::vector<std::array<uint32_t, 3>>& out) {
  const size_t n = poly.size();
  if (n < 3) return;
  if (n == 3) {
    out.push_back({0, 1, 2});
    return;
  }
  // Newell normal; project along its dominant axis (as libtess2 does without a given normal).
  Vec3 nrm{0, 0, 0};
  for (size_t i = 0; i < n; ++i) {
    const Vec3 &a = poly[i], &b = poly[(i + 1) % n];
    nrm.x += (a.y - b.y) * (a.z + b.z);
    nrm.y += (a.z - b.z) * (a.x + b.x);
    nrm.z += (a.x - b.x) * (a.y + b.y);
  }
  int axis = 2;
  if (std::fabs(nrm.x) > std::fabs(nrm.y) && std::fabs(nrm.x) > std::fabs(nrm.z)) axis = 0;
  else if (std::fabs(nrm.y) > std::fabs(nrm.z)) axis = 1;
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::vector<std::vector<Vec2>> contour(1);
  for (const Vec3& p : poly) contour[0].push_back({p[u], p[v]});
  // Signed area of the projection gives the polygon's orientation there.
  double area = 0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &a = contour[0][i], &b = contour[0][(i + 1) % n];
    area += a.x * b.y - a.y * b.x;
  }
  Cdt cdt;
  if (!insert_contours(cdt, contour)) return;
  mark_domains(cdt);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->info().in_domain()) continue;
    int idx[3];
    bool constructed = false;
    for (int i = 0; i < 3; ++i) {
      idx[i] = f->vertex(i)->info().index;
      constructed |= idx[i] < 0;
    }
    if (constructed) continue;  // an intersection point of a self-intersecting face
    // CGAL faces are counter-clockwise in the projection; follow the polygon's orientation.
    if (area >= 0) out.push_back({uint32_t(idx[0]), uint32_t(idx[1]), uint32_t(idx[2])});
    else out.push_back({uint32_t(idx[0]), uint32_t(idx[2]), uint32_t(idx[1])});
  }
}

PolySet tessellate_faces(const PolySet& ps, int* degenerate) {
  PolySet out;
  out.convex = ps.convex;
  out.convexity = ps.convexity;
  out.from_boolean = ps.from_boolean;
  // Reindexer<Vector3f>: one index per distinct float position.
  struct FloatHash {
    size_t operator()(const std::array<float, 3>& f) const {
      uint32_t u[3];
      std::memcpy(u, f.data(), 12);
      for (int k = 0; k < 3; ++k)
        if (f[k] == 0) u[k] = 0;  // +0 and -0 are equal keys
      return size_t((uint64_t(u[0]) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(u[1]) * 0xC2B2AE3D27D4EB4Full) ^ u[2]);
    }
  };
  std::unordered_map<std::array<float, 3>, uint32_t, FloatHash> index_of;
  std::vector<Vec3> verts;
  auto lookup = [&](const Vec3& p) {
    const std::array<float, 3> f{float(p.x), float(p.y), float(p.z)};
    auto [it, inserted] = index_of.emplace(f, uint32_t(verts.size()));
    if (inserted) verts.push_back({double(f[0]), double(f[1]), double(f[2])});
    return it->second;
  };
  int degenerate_count = 0;
  std::vector<uint32_t> face;
  std::vector<Vec3> face_points;
  std::vector<std::array<uint32_t, 3>> tris;
  for (size_t i = 0; i < ps.polygon_count(); ++i) {
    auto pgon = ps.polygon(i);
    if (pgon.size() < 3) {
      ++degenerate_count;
      continue;
    }
    face.clear();
    for (const Vec3& p : pgon) {
      const uint32_t idx = lookup(p);
      if (face.empty() || idx != face.back()) face.push_back(idx);
    }
    if (face.front() == face.back()) face.pop_back();
    // tessellatePolygonWithHoles' cleaning: consecutive equal indices, null ears (a b a),
    // non-finite vertices.
    for (size_t k = 0; face.size() >= 3 && k < face.size();) {
      const size_t m = face.size();
      if (face[k] == face[(k + 1) % m]) {
        face.erase(face.begin() + k);
      } else if (face[(k + m - 1) % m] == face[(k + 1) % m]) {
        // OpenSCAD's size_t i-- wraps at 0 and ends the cleaning loop.
        if (k == 0) {
          face.erase(face.begin(), face.begin() + 2);
          break;
        }
        face.erase(face.begin() + k - 1, face.begin() + k + 1);
        --k;
      } else {
        const Vec3& v = verts[face[k]];
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) face.erase(face.begin() + k);
        else ++k;
      }
    }
    if (face.size() < 3) continue;
    face_points.clear();
    for (uint32_t idx : face) face_points.push_back(verts[idx]);
    tris.clear();
    triangulate_polygon(face_points, tris);
    for (const auto& t : tris) {
      out.begin_polygon();
      for (uint32_t k : t) out.append_vertex(face_points[k]);
    }
  }
  if (degenerate) *degenerate = degenerate_count;
  return out;
}

}  // namespace csgeval::geometry
