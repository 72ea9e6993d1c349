#include "engine/arrangement/lazy_point.hpp"

#include "kernel/nearest_construction.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

std::optional<Sign> orient2d_filtered(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, int axis) {
  if (a.is_input() && b.is_input() && c.is_input()) return kernel::orient2d(a.input(), b.input(), c.input(), axis);
  Sign s = kernel::orient2d(a.box(), b.box(), c.box(), axis);
  if (s != Sign::Zero) return s;
  return std::nullopt;
}

Sign orient2d(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, int axis) {
  if (std::optional<Sign> s = orient2d_filtered(a, b, c, axis)) return *s;
  return kernel::orient2d(a.exact(), b.exact(), c.exact(), axis);
}

Sign orient3d(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, const LazyPoint& d) {
  if (a.is_input() && b.is_input() && c.is_input() && d.is_input())
    return kernel::orient3d(a.input(), b.input(), c.input(), d.input());
  Sign s = kernel::orient3d(a.box(), b.box(), c.box(), d.box());
  if (s != Sign::Zero) return s;
  return kernel::orient3d(a.exact(), b.exact(), c.exact(), d.exact());
}

Sign incircle(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, const LazyPoint& d, int axis) {
  Sign s = kernel::incircle(a.box(), b.box(), c.box(), d.box(), axis);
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
  if (p.is_input()) return p.input();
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
