#include "engine/geometry/projection.hpp"

#include <gmpxx.h>

#include <map>

#include "engine/geometry/arguments.hpp"
#include "engine/geometry/geometry.hpp"
#include "engine/geometry/node_support.hpp"

namespace csgeval::geometry {
namespace {

struct ExactPoint {
  mpq_class x, y;
};

// Orientation of three exact points: > 0 counter-clockwise.
int orient(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c) {
  const mpq_class d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sgn(d);
}

Polygon2d section(const TriangleMesh& m, bool zero_is_above) {
  auto above = [&](const Vec3& p) { return p.z > 0 || (zero_is_above && p.z == 0); };
  // One exact point per crossing edge (keyed by the ordered vertex pair above -> below).
  std::map<std::pair<uint32_t, uint32_t>, int> point_of_edge;
  std::vector<ExactPoint> points;
  auto crossing = [&](uint32_t up, uint32_t down) {
    auto [it, inserted] = point_of_edge.emplace(std::make_pair(up, down), int(points.size()));
    if (inserted) {
      const Vec3 &p = m.vertices[up], &q = m.vertices[down];
      if (p.z == 0) {
        points.push_back({mpq_class(p.x), mpq_class(p.y)});
      } else if (q.z == 0) {
        points.push_back({mpq_class(q.x), mpq_class(q.y)});
      } else {
        const mpq_class pz(p.z), t = pz / (pz - mpq_class(q.z));
        points.push_back({mpq_class(p.x) + t * (mpq_class(q.x) - mpq_class(p.x)),
                          mpq_class(p.y) + t * (mpq_class(q.y) - mpq_class(p.y))});
      }
    }
    return it->second;
  };
  // Segments oriented with the solid on their left, seen from +z: from the point on the edge
  // that goes down (above -> below, in the triangle's counter-clockwise order) to the point on
  // the edge that goes up.
  std::map<int, int> next;
  for (const Triangle& t : m.triangles) {
    int start = -1, end = -1;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      const bool ua = above(m.vertices[a]), ub = above(m.vertices[b]);
      if (ua && !ub) start = crossing(a, b);
      if (!ua && ub) end = crossing(b, a);
    }
    if (start >= 0 && end >= 0 && start != end) next[start] = end;
  }
  Polygon2d out;
  out.sanitized = true;
  std::map<int, bool> used;
  for (const auto& [first, unused] : next) {
    if (used[first]) continue;
    std::vector<int> loop;
    int cur = first;
    bool closed = false;
    while (!used[cur]) {
      used[cur] = true;
      loop.push_back(cur);
      auto it = next.find(cur);
      if (it == next.end()) break;
      cur = it->second;
      if (cur == first) {
        closed = true;
        break;
      }
    }
    if (!closed || loop.size() < 3) continue;
    // Drop vertices where the boundary runs straight on.
    for (bool changed = true; changed && loop.size() >= 3;) {
      changed = false;
      for (size_t i = 0; i < loop.size() && loop.size() >= 3; ++i) {
        const size_t n = loop.size();
        if (orient(points[loop[(i + n - 1) % n]], points[loop[i]], points[loop[(i + 1) % n]]) == 0) {
          loop.erase(loop.begin() + i);
          changed = true;
        }
      }
    }
    if (loop.size() < 3) continue;
    Outline2d o;
    mpq_class area = 0;
    for (size_t i = 0; i < loop.size(); ++i) {
      const ExactPoint &a = points[loop[i]], &b = points[loop[(i + 1) % loop.size()]];
      area += a.x * b.y - a.y * b.x;
      o.vertices.push_back({mpq_get_d(a.x.get_mpq_t()), mpq_get_d(a.y.get_mpq_t())});
    }
    o.positive = sgn(area) > 0;
    out.outlines.push_back(std::move(o));
  }
  return out;
}

// Nef -> PolySet conversion goes through float (createPolySetFromNefPolyhedron3's Vector3f).
PolySet as_float(PolySet ps) {
  for (Vec3& p : ps.points) p = {double(float(p.x)), double(float(p.y)), double(float(p.z))};
  return ps;
}

}  // namespace

Polygon2d section_at_z0(const TriangleMesh& mesh) {
  Polygon2d p = section(mesh, true);
  if (p.empty()) p = section(mesh, false);
  return p;
}

Polygon2d projection_node(const parser::Node& node, const Context& ctx) {
  const Arguments a(node, ctx, {"cut"});
  const bool cut = a.boolean("cut", false);
  if (!cut) {
    std::vector<PolySet> kids = children_3d(node, ctx);
    std::vector<const PolySet*> ptrs;
    for (PolySet& k : kids) {
      if (k.from_boolean) k = as_float(std::move(k));
      ptrs.push_back(&k);
    }
    Polygon2d p = project_polysets(ptrs);
    return p;
  }
  PolySet ps = union_3d(node, ctx);
  if (ps.empty()) return {};
  TriangleMesh mesh;
  if (ps.from_boolean) {
    // Already the engine's exact result (rounded once); back to an indexed mesh.
    std::map<Vec3, uint32_t> index;
    for (size_t i = 0; i < ps.polygon_count(); ++i) {
      auto f = ps.polygon(i);
      Triangle t{};
      for (int k = 0; k < 3; ++k) {
        auto [it, ins] = index.emplace(f[k], uint32_t(mesh.vertices.size()));
        if (ins) mesh.vertices.push_back(f[k]);
        t[k] = it->second;
      }
      mesh.triangles.push_back(t);
    }
  } else {
    mesh = to_boolean_operand(ps, ctx.options.snap_to_grid).mesh;
  }
  Polygon2d p = section_at_z0(mesh);
  if (p.empty()) ctx.warn(node, "Projection() failed.");
  p.convexity = int(a.number("convexity", 0));
  return p;
}

}  // namespace csgeval::geometry
