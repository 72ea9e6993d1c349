#include "engine/arrangement/operand_checks.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/arrangement/segment_trace.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {

struct Range {
  uint32_t begin = 0, end = 0;  // the operand's triangles in the soup (contiguous)
};

std::vector<Range> operand_ranges(const Soup& soup) {
  std::vector<Range> r(soup.operand_count);
  for (uint32_t t = 0; t < soup.triangles.size(); ++t) {
    Range& x = r[soup.triangles[t].operand];
    if (x.begin == x.end) x.begin = t;
    x.end = t + 1;
  }
  return r;
}

// The range's triangles are one operand's and their edges cancel (mesh_checks.hpp). The soup's
// vertex ids are renumbered densely for the check (`local`: soup vertex -> ~0u, a scratch the
// size of the soup's vertices, left as it was found).
bool closed_operand(const Soup& soup, Range r, std::vector<uint32_t>& local) {
  std::vector<Triangle> triangles;
  std::vector<uint32_t> used;
  triangles.reserve(r.end - r.begin);
  bool contiguous = true;
  for (uint32_t t = r.begin; t < r.end && contiguous; ++t) {
    const SoupTriangle& s = soup.triangles[t];
    contiguous = s.operand == soup.triangles[r.begin].operand;
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      uint32_t& id = local[s.v[k]];
      if (id == ~0u) {
        id = uint32_t(used.size());
        used.push_back(s.v[k]);
      }
      tri[k] = id;
    }
    triangles.push_back(tri);
  }
  for (uint32_t v : used) local[v] = ~0u;
  return contiguous && edges_cancel(triangles);
}

// Every triangle has c strictly on the same side (behind, or in front for an inside-out
// operand); returns that side, Zero when not.
Sign common_side(const Soup& soup, Range r, Vec3 c) {
  Sign side = Sign::Zero;
  for (uint32_t t = r.begin; t < r.end; ++t) {
    Sign s = kernel::orient3d(soup.corner(t, 0), soup.corner(t, 1), soup.corner(t, 2), c);
    if (s == Sign::Zero || (side != Sign::Zero && s != side)) return Sign::Zero;
    side = s;
  }
  return side;
}

// A fixed sequence of directions with short dyadic coordinates, far from axis-aligned.
Vec3 direction(int attempt) {
  auto frac = [](int i, int p) { return std::ldexp(double((i * p + 347) % 4093) - 2046.0, -11); };
  return {1.0, frac(attempt + 1, 1597) * 0.75, frac(attempt + 7, 2657) * 0.55};
}

// Star-shaped from c with one crossing of a ray: see the header.
bool star_shaped_from(const Soup& soup, Range r, Vec3 c, double extent) {
  const Sign side = common_side(soup, r, c);
  if (side == Sign::Zero) return false;
  std::vector<uint32_t> ts(r.end - r.begin);
  std::iota(ts.begin(), ts.end(), r.begin);
  const double length = std::ldexp(1.0, std::ilogb(extent) + 3);
  for (int attempt = 0; attempt < 16; ++attempt) {
    Vec3 d = direction(attempt);
    WindingVector change;
    TracePoint x{c}, y{Vec3{c.x + length * d.x, c.y + length * d.y, c.z + length * d.z}};
    if (trace_segment(soup, ts, x, y, change) == Trace::Degenerate) continue;
    // w(far) - w(c) = -w(c); one crossing, of the sign the common side implies.
    const int32_t w = -change[soup.triangles[r.begin].operand];
    return w == (side == Sign::Negative ? 1 : -1) && change.entries().size() == 1;
  }
  return false;
}

bool proven_clean(const Soup& soup, Range r) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  double sum[3] = {0, 0, 0};
  size_t n = 0;
  for (uint32_t t = r.begin; t < r.end; ++t)
    for (uint32_t v : soup.triangles[t].v) {
      Vec3 p = soup.point(v);
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
        sum[k] += p[k];
      }
      ++n;
    }
  double extent = 1;
  for (int k = 0; k < 3; ++k) extent = std::max({extent, std::fabs(lo[k]), std::fabs(hi[k]), hi[k] - lo[k]});
  if (!std::isfinite(extent)) return false;
  // Two centres: the mean of the corners and the box centre.
  const Vec3 mean{sum[0] / double(n), sum[1] / double(n), sum[2] / double(n)};
  const Vec3 middle{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  return star_shaped_from(soup, r, mean, extent) || star_shaped_from(soup, r, middle, extent);
}

}  // namespace

std::vector<OperandFacts> check_operands(const Soup& soup) {
  const std::vector<Range> ranges = operand_ranges(soup);
  std::vector<OperandFacts> facts(soup.operand_count);
  tbb::enumerable_thread_specific<std::vector<uint32_t>> scratch(
      [&] { return std::vector<uint32_t>(soup.vertices.size(), ~0u); });
  tbb::parallel_for(size_t(0), ranges.size(), [&](size_t op) {
    if (ranges[op].begin == ranges[op].end) {
      facts[op] = {true, true};  // nothing left of it: empty, trivially closed
      return;
    }
    facts[op].closed = closed_operand(soup, ranges[op], scratch.local());
    facts[op].clean = facts[op].closed && proven_clean(soup, ranges[op]);
  });
  return facts;
}

}  // namespace csgeval::arrangement
