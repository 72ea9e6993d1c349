#include "engine/arrangement/lazy_point.hpp"

#include <algorithm>
#include <initializer_list>

#include "kernel/nearest_construction.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {
// The box's centre and a bound on every coordinate's distance from it (the centre lies in the box).
double near_radius(const LazyPoint& p, Vec3& centre) {
  double r = 0;
  for (int k = 0; k < 3; ++k) {
    const kernel::Interval& c = p.box().c[k];
    centre[k] = c.mid();
    r = std::max(r, c.hi - c.lo);
  }
  return r * (1.0 + 0x1p-50);  // (the width's own rounding)
}

// Whether the points' coordinate k is one double, the same for all: known exactly (a box of no
// width encloses the exact value), so that column of the orientation's differences is zero and
// so is the determinant (points in one axis plane: the caps of 2.5D models and the points
// constructed on them), which no filter can tell and exact coordinates would be built for.
bool same_exact_coordinate(std::initializer_list<const LazyPoint*> ps, int k) {
  const kernel::IntervalPoint3& first = (*ps.begin())->box();
  for (const LazyPoint* p : ps)
    if (kernel::compare_coordinate(first, p->box(), k) != Sign::Zero) return false;
  return true;
}
}  // namespace

std::optional<Sign> orient2d_filtered(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, int axis) {
  if (a.has_doubles() && b.has_doubles() && c.has_doubles()) return kernel::orient2d(a.doubles(), b.doubles(), c.doubles(), axis);
  Sign s = kernel::orient2d(a.box(), b.box(), c.box(), axis);
  if (s != Sign::Zero) return s;
  if (same_exact_coordinate({&a, &b, &c}, (axis + 1) % 3) || same_exact_coordinate({&a, &b, &c}, (axis + 2) % 3))
    return Sign::Zero;
  return std::nullopt;
}

Sign orient2d(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, int axis) {
  if (std::optional<Sign> s = orient2d_filtered(a, b, c, axis)) return *s;
  return kernel::orient2d(a.exact(), b.exact(), c.exact(), axis);
}

Sign orient3d(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, const LazyPoint& d) {
  if (a.has_doubles() && b.has_doubles() && c.has_doubles() && d.has_doubles())
    return kernel::orient3d(a.doubles(), b.doubles(), c.doubles(), d.doubles());
  Sign s = kernel::orient3d(a.box(), b.box(), c.box(), d.box());
  if (s != Sign::Zero) return s;
  for (int k = 0; k < 3; ++k)
    if (same_exact_coordinate({&a, &b, &c, &d}, k)) return Sign::Zero;
  return kernel::orient3d(a.exact(), b.exact(), c.exact(), d.exact());
}

Sign incircle(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, const LazyPoint& d, int axis) {
  Vec3 ma, mb, mc, md;
  const double ra = near_radius(a, ma), rb = near_radius(b, mb), rc = near_radius(c, mc), rd = near_radius(d, md);
  Sign s = kernel::incircle_near(ma, ra, mb, rb, mc, rc, md, rd, axis);
  if (s != Sign::Zero) return s;
  if (a.has_doubles() && b.has_doubles() && c.has_doubles() && d.has_doubles())
    return kernel::incircle_exact(a.doubles(), b.doubles(), c.doubles(), d.doubles(), axis);
  s = kernel::incircle(a.box(), b.box(), c.box(), d.box(), axis);
  if (s != Sign::Zero) return s;
  return kernel::incircle(a.exact(), b.exact(), c.exact(), d.exact(), axis);
}

Sign lexicographic_compare(const LazyPoint& a, const LazyPoint& b) {
  if (a.in_soup() && b.in_soup() && a.key() == b.key()) return Sign::Zero;
  for (int k = 0; k < 3; ++k) {
    std::optional<Sign> s = kernel::compare_coordinate(a.box(), b.box(), k);
    if (!s) s = kernel::compare_coordinate(a.exact(), b.exact(), k);
    if (*s != Sign::Zero) return *s;
  }
  return Sign::Zero;
}

Vec3 nearest_doubles(const LazyPoint& p) {
  if (p.has_doubles()) return p.doubles();
  const PointKey& k = p.key();
  if (k.kind == PointKind::EdgePlane && !p.has_exact()) {  // (with it, GMP's division is cheaper)
    const Soup& s = *p.soup();
    if (std::optional<Vec3> r = kernel::segment_plane_nearest(s.point(k.id[0]), s.point(k.id[1]), s.corner(k.id[2], 0),
                                                              s.corner(k.id[2], 1), s.corner(k.id[2], 2)))
      return *r;
  }
  return kernel::nearest_double(p.exact());
}

}  // namespace csgeval::arrangement
