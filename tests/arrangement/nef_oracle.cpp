#include "nef_oracle.hpp"

#include <CGAL/Cartesian.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_incremental_builder_3.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <stdexcept>

namespace csgeval::testing {

namespace {

using Kernel = CGAL::Cartesian<CGAL::Gmpq>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using Nef = CGAL::Nef_polyhedron_3<Kernel>;

class Builder : public CGAL::Modifier_base<Polyhedron::HalfedgeDS> {
 public:
  explicit Builder(const TriangleMesh& m) : m_(m) {}
  void operator()(Polyhedron::HalfedgeDS& hds) override {
    CGAL::Polyhedron_incremental_builder_3<Polyhedron::HalfedgeDS> b(hds, true);
    b.begin_surface(m_.vertices.size(), m_.triangles.size());
    for (Vec3 p : m_.vertices) b.add_vertex(Kernel::Point_3(CGAL::Gmpq(p.x), CGAL::Gmpq(p.y), CGAL::Gmpq(p.z)));
    for (const Triangle& t : m_.triangles) {
      b.begin_facet();
      for (uint32_t v : t) b.add_vertex_to_facet(v);
      b.end_facet();
    }
    b.end_surface();
    if (b.error()) throw std::runtime_error("oracle: mesh is not a polyhedral surface");
  }

 private:
  const TriangleMesh& m_;
};

Nef nef_of(const TriangleMesh& m) {
  Polyhedron p;
  Builder b(m);
  p.delegate(b);
  if (!p.is_closed()) throw std::runtime_error("oracle: mesh is not closed");
  return Nef(p);
}

mpq_class to_mpq(const CGAL::Gmpq& q) { return mpq_class(q.mpq()); }

// Sum over boundary halffacets (a marked volume on one side only) of the cone volumes of their
// facet cycles, each fan-triangulated (exact for polygons with holes).
mpq_class volume_of(const Nef& nef) {
  mpq_class six_v = 0;
  for (auto f = nef.halffacets_begin(); f != nef.halffacets_end(); ++f) {
    if (!f->incident_volume()->mark() || f->twin()->incident_volume()->mark()) continue;
    for (auto c = f->facet_cycles_begin(); c != f->facet_cycles_end(); ++c) {
      if (!c.is_shalfedge()) continue;
      Nef::SHalfedge_const_handle start(c), e(c);
      std::vector<Kernel::Point_3> pts;
      do {
        pts.push_back(e->source()->source()->point());
        e = e->next();
      } while (e != start);
      for (size_t i = 1; i + 1 < pts.size(); ++i) {
        const Kernel::Point_3 &a = pts[0], &b = pts[i], &d = pts[i + 1];
        mpq_class ax = to_mpq(a.x()), ay = to_mpq(a.y()), az = to_mpq(a.z());
        mpq_class bx = to_mpq(b.x()), by = to_mpq(b.y()), bz = to_mpq(b.z());
        mpq_class dx = to_mpq(d.x()), dy = to_mpq(d.y()), dz = to_mpq(d.z());
        six_v += ax * (by * dz - bz * dy) - ay * (bx * dz - bz * dx) + az * (bx * dy - by * dx);
      }
    }
  }
  return six_v / 6;
}

}  // namespace

mpq_class nef_volume(const std::vector<TriangleMesh>& solids, NefOperation op) {
  Nef result = nef_of(solids.at(0));
  if (op == NefOperation::Difference) {
    if (solids.size() > 1) {
      Nef rest = nef_of(solids[1]);
      for (size_t i = 2; i < solids.size(); ++i) rest += nef_of(solids[i]);
      result -= rest;
    }
  } else {
    for (size_t i = 1; i < solids.size(); ++i) {
      if (op == NefOperation::Union)
        result += nef_of(solids[i]);
      else
        result *= nef_of(solids[i]);
    }
  }
  mpq_class v = volume_of(result);
  return v < 0 ? mpq_class(-v) : v;  // the facet-cycle orientation convention does not matter
}

struct ExactSolid::Nef {
  testing::Nef nef;
};

namespace {

// The solid's Nef is kept as the operations leave it, not regularized: CGAL 5.5's
// regularization() (and interior().closure()) can corrupt a valid non-manifold Nef (fuzz seeds
// 438043, 422326: is_valid() false afterwards, the volume wrong). Regularizing is not needed:
// the volume counts only facets between a marked and an unmarked volume, booleans keep the
// volume (the leftovers have none), and the hull and grid check read only vertices of such
// facets -- those of the regularized solid, and at most points on its boundary besides.
std::shared_ptr<const ExactSolid::Nef> wrapped(Nef n) {
  return std::make_shared<const ExactSolid::Nef>(ExactSolid::Nef{std::move(n)});
}

bool bounds_volume(Nef::Halffacet_const_handle f) {
  return f->incident_volume()->mark() != f->twin()->incident_volume()->mark();
}

// The vertices of the facets bounding the solid's volume.
std::vector<Kernel::Point_3> boundary_points(const Nef& nef) {
  std::vector<Kernel::Point_3> points;
  for (auto f = nef.halffacets_begin(); f != nef.halffacets_end(); ++f) {
    if (!bounds_volume(f) || !f->incident_volume()->mark()) continue;
    for (auto c = f->facet_cycles_begin(); c != f->facet_cycles_end(); ++c) {
      if (!c.is_shalfedge()) continue;
      Nef::SHalfedge_const_handle start(c), e(c);
      do {
        points.push_back(e->source()->source()->point());
        e = e->next();
      } while (e != start);
    }
  }
  return points;
}

}  // namespace

ExactSolid::ExactSolid() : nef_(std::make_shared<const Nef>()) {}
ExactSolid::ExactSolid(const TriangleMesh& closed_mesh) : nef_(wrapped(nef_of(closed_mesh))) {}

ExactSolid ExactSolid::hull(const std::vector<ExactSolid>& solids) {
  std::vector<Kernel::Point_3> points;
  for (const ExactSolid& s : solids)
    for (const Kernel::Point_3& p : boundary_points(s.nef_->nef)) points.push_back(p);
  ExactSolid out;
  if (points.size() < 4) return out;
  Polyhedron p;
  CGAL::convex_hull_3(points.begin(), points.end(), p);
  if (!p.is_closed() || p.size_of_vertices() < 4) return out;  // coplanar points: no volume
  out.nef_ = wrapped(testing::Nef(p));
  return out;
}

ExactSolid ExactSolid::joined(const ExactSolid& other) const {
  ExactSolid out;
  out.nef_ = wrapped(nef_->nef + other.nef_->nef);
  return out;
}
ExactSolid ExactSolid::intersected(const ExactSolid& other) const {
  ExactSolid out;
  out.nef_ = wrapped(nef_->nef * other.nef_->nef);
  return out;
}
ExactSolid ExactSolid::subtracted(const ExactSolid& other) const {
  ExactSolid out;
  out.nef_ = wrapped(nef_->nef - other.nef_->nef);
  return out;
}

mpq_class ExactSolid::volume() const {
  const mpq_class v = volume_of(nef_->nef);
  return v < 0 ? mpq_class(-v) : v;
}

bool ExactSolid::empty() const { return boundary_points(nef_->nef).empty(); }

bool ExactSolid::vertices_on_grid(int bits) const {
  mpq_class scale = 1;
  mpq_mul_2exp(scale.get_mpq_t(), scale.get_mpq_t(), mp_bitcnt_t(bits));
  const auto on_grid = [&](const CGAL::Gmpq& q) {
    const mpq_class scaled = to_mpq(q) * scale;
    return scaled.get_den() == 1;
  };
  for (const Kernel::Point_3& p : boundary_points(nef_->nef))
    if (!on_grid(p.x()) || !on_grid(p.y()) || !on_grid(p.z())) return false;
  return true;
}

size_t ExactSolid::vertex_count() const {
  std::vector<Kernel::Point_3> points = boundary_points(nef_->nef);
  std::sort(points.begin(), points.end());
  return size_t(std::unique(points.begin(), points.end()) - points.begin());
}

}  // namespace csgeval::testing
