#include "engine/arrangement/segment_trace.hpp"

#include <algorithm>
#include <optional>

#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {

// orient3d over soup corners and up to two trace points, exact.
class Orient {
 public:
  Orient(const TracePoint& x, const TracePoint& y) : x_(x), y_(y) {}

  // Sign of orient3d(a, b, c, p) for corners a, b, c and p one of the ends.
  Sign plane(Vec3 a, Vec3 b, Vec3 c, const TracePoint& p) const {
    if (std::optional<Sign> s = plane_filtered(a, b, c, p)) return *s;
    return plane_exact(a, b, c, p);
  }
  // The same, or nullopt when only p's exact coordinates can tell.
  std::optional<Sign> plane_filtered(Vec3 a, Vec3 b, Vec3 c, const TracePoint& p) const {
    if (!p.box) return kernel::orient3d(a, b, c, p.input);
    Sign s = kernel::orient3d(kernel::interval_point(a), kernel::interval_point(b), kernel::interval_point(c), *p.box);
    if (s != Sign::Zero) return s;
    return std::nullopt;
  }
  Sign plane_exact(Vec3 a, Vec3 b, Vec3 c, const TracePoint& p) const {
    return kernel::orient3d(kernel::exact_point(a), kernel::exact_point(b), kernel::exact_point(c), (*p.exact)());
  }
  // Sign of orient3d(x, y, a, b).
  Sign line(Vec3 a, Vec3 b) const {
    if (!x_.box && !y_.box) return kernel::orient3d(x_.input, y_.input, a, b);
    Sign s = kernel::orient3d(box(x_), box(y_), kernel::interval_point(a), kernel::interval_point(b));
    if (s != Sign::Zero) return s;
    return kernel::orient3d(exact(x_), exact(y_), kernel::exact_point(a), kernel::exact_point(b));
  }

 private:
  static kernel::IntervalPoint3 box(const TracePoint& p) { return p.box ? *p.box : kernel::interval_point(p.input); }
  static kernel::ExactPoint3 exact(const TracePoint& p) { return p.box ? (*p.exact)() : kernel::exact_point(p.input); }
  const TracePoint &x_, &y_;
};

struct Bounds {
  double lo[3], hi[3];
};

Bounds bounds_of(const TracePoint& x, const TracePoint& y) {
  Bounds b;
  for (int k = 0; k < 3; ++k) {
    double xl = x.box ? x.box->c[k].lo : x.input[k], xh = x.box ? x.box->c[k].hi : x.input[k];
    double yl = y.box ? y.box->c[k].lo : y.input[k], yh = y.box ? y.box->c[k].hi : y.input[k];
    b.lo[k] = std::min(xl, yl);
    b.hi[k] = std::max(xh, yh);
  }
  return b;
}

bool coplanar(Vec3 a, Vec3 b, Vec3 c, const Soup& soup, uint32_t plane) {
  Vec3 p = soup.corner(plane, 0), q = soup.corner(plane, 1), r = soup.corner(plane, 2);
  return kernel::orient3d(p, q, r, a) == Sign::Zero && kernel::orient3d(p, q, r, b) == Sign::Zero &&
         kernel::orient3d(p, q, r, c) == Sign::Zero;
}

}  // namespace

Trace trace_segment(const Soup& soup, std::span<const uint32_t> triangles, const TracePoint& x, const TracePoint& y,
                    WindingVector& change, const TraceOptions& options) {
  const Bounds span = bounds_of(x, y);
  const Orient orient(x, y);
  for (uint32_t t : triangles) {
    const Vec3 a = soup.corner(t, 0), b = soup.corner(t, 1), c = soup.corner(t, 2);
    bool apart = false;
    for (int k = 0; k < 3 && !apart; ++k)
      apart = std::max({a[k], b[k], c[k]}) < span.lo[k] || std::min({a[k], b[k], c[k]}) > span.hi[k];
    if (apart) continue;
    const Sign sx = orient.plane(a, b, c, x);
    const std::optional<Sign> fy = orient.plane_filtered(a, b, c, y);
    // y is in the end plane (a point of the face classified): a triangle in that plane has y in
    // its plane, which its corners show without y's exact coordinates; then the cases below
    // come to this.
    if (!fy && options.end_plane != std::numeric_limits<uint32_t>::max() && coplanar(a, b, c, soup, options.end_plane)) {
      if (sx == Sign::Zero) return Trace::Degenerate;
      continue;
    }
    const Sign sy = fy ? *fy : orient.plane_exact(a, b, c, y);
    if (sx == Sign::Zero && sy == Sign::Zero) return Trace::Degenerate;  // in the triangle's plane
    if (sx == sy) continue;
    // The line through x and y meets the plane at one point; where, relative to the edges.
    Sign o[3] = {orient.line(a, b), orient.line(b, c), orient.line(c, a)};
    bool pos = o[0] == Sign::Positive || o[1] == Sign::Positive || o[2] == Sign::Positive;
    bool neg = o[0] == Sign::Negative || o[1] == Sign::Negative || o[2] == Sign::Negative;
    if (pos && neg) continue;  // misses the triangle
    bool on_boundary = o[0] == Sign::Zero || o[1] == Sign::Zero || o[2] == Sign::Zero;
    if (sx == Sign::Zero) return Trace::Degenerate;  // x on the triangle (or its boundary)
    if (sy == Sign::Zero) {
      // y on the triangle: allowed on the classified face's plane only, and then not crossed.
      if (options.end_plane != std::numeric_limits<uint32_t>::max() && coplanar(a, b, c, soup, options.end_plane))
        continue;
      return Trace::Degenerate;
    }
    if (on_boundary) return Trace::Degenerate;  // through an edge or a vertex
    // Leaving through the front (x behind, sx < 0) lowers the winding number.
    change.add_entry(soup.triangles[t].operand, sx == Sign::Negative ? -1 : 1);
  }
  return Trace::Counted;
}

}  // namespace csgeval::arrangement
