#include "engine/arrangement/nesting.hpp"

#include <cmath>

#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::ExactPoint3;
using kernel::Interval;
using kernel::IntervalPoint3;
using kernel::Sign;

namespace {

using Probe = LocatedPoint;

// A point as orient3d below sees it: a lazy vertex or an explicit point.
struct View {
  const LazyPoint* lazy = nullptr;
  const Probe* probe = nullptr;
  const IntervalPoint3& box() const { return lazy ? lazy->box() : probe->box; }
  const ExactPoint3& exact() const { return lazy ? lazy->exact() : probe->exact; }
};

Sign orient3d(const View& a, const View& b, const View& c, const View& d) {
  Sign s = kernel::orient3d(a.box(), b.box(), c.box(), d.box());
  if (s != Sign::Zero) return s;
  return kernel::orient3d(a.exact(), b.exact(), c.exact(), d.exact());
}

// A fixed sequence of directions with short dyadic coordinates, far from axis-aligned.
Vec3 direction(int attempt) {
  auto frac = [](int i, int p) { return std::ldexp(double((i * p + 347) % 4093) - 2046.0, -11); };
  return {1.0, frac(attempt + 1, 1597) * 0.75, frac(attempt + 7, 2657) * 0.55};
}

enum class Outcome { Counted, Degenerate };

Outcome cast(const Arrangement& arr, const Probe& x, const std::vector<uint32_t>& faces, Vec3 r, double length,
             WindingVector& result) {
  Probe q;
  for (int k = 0; k < 3; ++k) q.box.c[k] = x.box.c[k] + Interval(length) * Interval(r[k]);
  q.exact = kernel::translated(x.exact, Vec3{length * r.x, length * r.y, length * r.z});
  View vx{nullptr, &x}, vq{nullptr, &q};
  IntervalPoint3 span;
  for (int k = 0; k < 3; ++k)
    span.c[k] = {std::min(x.box.c[k].lo, q.box.c[k].lo), std::max(x.box.c[k].hi, q.box.c[k].hi)};
  for (uint32_t f : faces) {
    const ArrangementFace& face = arr.faces[f];
    View v[3] = {{&arr.vertices[face.v[0]], nullptr}, {&arr.vertices[face.v[1]], nullptr},
                 {&arr.vertices[face.v[2]], nullptr}};
    bool apart = false;
    for (int k = 0; k < 3 && !apart; ++k) {
      double lo = std::min({v[0].box().c[k].lo, v[1].box().c[k].lo, v[2].box().c[k].lo});
      double hi = std::max({v[0].box().c[k].hi, v[1].box().c[k].hi, v[2].box().c[k].hi});
      apart = hi < span.c[k].lo || lo > span.c[k].hi;
    }
    if (apart) continue;
    Sign sq = orient3d(v[0], v[1], v[2], vq);
    if (sq == Sign::Zero) return Outcome::Degenerate;
    Sign sx = orient3d(v[0], v[1], v[2], vx);
    if (sx == Sign::Zero || sx == sq) continue;  // x is off the face: a plane touch at x is no crossing
    Sign o[3];
    for (int k = 0; k < 3; ++k) o[k] = orient3d(vx, vq, v[k], v[(k + 1) % 3]);
    bool pos = o[0] == Sign::Positive || o[1] == Sign::Positive || o[2] == Sign::Positive;
    bool neg = o[0] == Sign::Negative || o[1] == Sign::Negative || o[2] == Sign::Negative;
    if (pos && neg) continue;  // misses
    if (o[0] == Sign::Zero || o[1] == Sign::Zero || o[2] == Sign::Zero) return Outcome::Degenerate;
    // Crossing from the back (sx < 0) to the front lowers w by the jump: w(x) = sum of signs * jump.
    result.add(face.jump, sx == Sign::Negative ? 1 : -1);
  }
  return Outcome::Counted;
}

}  // namespace

WindingVector winding_at(const Arrangement& arr, const LocatedPoint& origin, const std::vector<uint32_t>& faces) {
  // A length that takes the ray beyond every face.
  double extent = 1.0;
  for (uint32_t f : faces)
    for (uint32_t v : arr.faces[f].v)
      for (int k = 0; k < 3; ++k) {
        const Interval& c = arr.vertices[v].box().c[k];
        const Interval& o = origin.box.c[k];
        extent = std::max({extent, std::fabs(c.hi - o.lo), std::fabs(o.hi - c.lo)});
      }
  if (!std::isfinite(extent)) throw ArrangementError("point location with an unbounded box");
  double length = std::ldexp(1.0, std::ilogb(extent) + 3);
  for (int attempt = 0; attempt < 256; ++attempt) {
    WindingVector w;
    if (cast(arr, origin, faces, direction(attempt), length, w) == Outcome::Counted) return w;
  }
  throw ArrangementError("no generic ray found for point location");
}

}  // namespace csgeval::arrangement
