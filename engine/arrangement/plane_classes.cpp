#include "engine/arrangement/plane_classes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>
#include <tuple>

#include "engine/arrangement/triangle_intersection.hpp"
#include "engine/mesh/block_scan.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

namespace {

// A triangle's plane in double arithmetic: its normal scaled so that the dominant component is
// 1, the other two quantized, and the offset along the dominant axis. Sorted by these, the
// triangles of one plane come next to each other (a plane whose offset lies within rounding of
// another's may come between them; then they stay apart).
struct PlaneOrder {
  int axis;
  int64_t n1, n2;
  double d;
  uint32_t triangle;
  auto tie() const { return std::tie(axis, n1, n2, d, triangle); }
  bool same_normal(const PlaneOrder& o) const { return axis == o.axis && n1 == o.n1 && n2 == o.n2; }
};

PlaneOrder order_of(const Soup& soup, uint32_t t) {
  const Vec3 a = soup.corner(t, 0), b = soup.corner(t, 1), c = soup.corner(t, 2);
  const Vec3 u{b.x - a.x, b.y - a.y, b.z - a.z}, v{c.x - a.x, c.y - a.y, c.z - a.z};
  const double n[3] = {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
  const int k = dominant_axis(a, b, c);
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const double ni = n[i] / n[k], nj = n[j] / n[k];
  const auto q = [](double x) { return std::isfinite(x) ? int64_t(std::llround(x * 0x1p24)) : INT64_MIN; };
  const double d = a[k] + ni * a[i] + nj * a[j];
  return {k, q(ni), q(nj), std::isfinite(d) ? d : 0.0, t};
}

// Every corner of triangle t in triangle r's plane, exactly.
bool in_plane_of(const Soup& soup, uint32_t r, uint32_t t) {
  const Vec3 a = soup.corner(r, 0), b = soup.corner(r, 1), c = soup.corner(r, 2);
  for (int m = 0; m < 3; ++m)  // (axis-aligned planes: kernel::orient3d's zero column)
    if (kernel::orient3d(a, b, c, soup.corner(t, m)) != kernel::Sign::Zero) return false;
  return true;
}

}  // namespace

PlaneClasses::PlaneClasses(const Soup& soup, const std::vector<char>& member) {
  const uint32_t n = uint32_t(soup.triangles.size());
  first_.resize(n);
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, n, kScanBlock), [&](const tbb::blocked_range<uint32_t>& r) {
    std::iota(first_.begin() + r.begin(), first_.begin() + r.end(), r.begin());
  });
  std::vector<PlaneOrder> order = pack_flagged(std::span<const char>(member.data(), std::min<size_t>(member.size(), n)),
                                               [&](size_t t) { return order_of(soup, uint32_t(t)); });
  tbb::parallel_sort(order.begin(), order.end(), [](const PlaneOrder& x, const PlaneOrder& y) { return x.tie() < y.tie(); });
  std::vector<size_t> runs;  // where each normal's run starts
  for (size_t i = 0; i < order.size(); ++i)
    if (i == 0 || !order[i].same_normal(order[i - 1])) runs.push_back(i);
  runs.push_back(order.size());
  // Each run by itself, in offset order: a triangle joins the class before it when it lies in
  // that one's plane (one exact test each); each class is then named after its smallest
  // triangle.
  tbb::parallel_for(size_t(0), runs.size() - 1, [&](size_t r) {
    size_t begin = runs[r];
    while (begin < runs[r + 1]) {
      const uint32_t head = order[begin].triangle;
      size_t end = begin + 1;
      while (end < runs[r + 1] && in_plane_of(soup, head, order[end].triangle)) ++end;
      uint32_t smallest = head;
      for (size_t i = begin; i < end; ++i) smallest = std::min(smallest, order[i].triangle);
      for (size_t i = begin; i < end; ++i) first_[order[i].triangle] = smallest;
      begin = end;
    }
  });
}

PointKey PlaneClasses::canonical(const PointKey& k) const {
  if (first_.empty()) return k;
  if (k.kind == PointKind::EdgePlane) return edge_plane_key(k.id[0], k.id[1], of(k.id[2]));
  if (k.kind == PointKind::ThreePlanes) {
    const uint32_t a = of(k.id[0]), b = of(k.id[1]), c = of(k.id[2]);
    if (a != b && b != c && a != c) return three_planes_key(a, b, c);
  }
  return k;
}

}  // namespace csgeval::arrangement
