#include "engine/arrangement/plane_classes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "engine/arrangement/triangle_intersection.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

namespace {

// A triangle's plane in double arithmetic, quantized: its normal scaled so that the dominant
// component is 1 and the offset along it. Triangles of one plane almost always agree on it;
// a bucket may hold several planes (the exact test tells them apart).
struct PlaneBucket {
  int axis;
  int64_t n1, n2, d;
  uint32_t triangle;
  auto tie() const { return std::tie(axis, n1, n2, d, triangle); }
  bool same_bucket(const PlaneBucket& o) const { return axis == o.axis && n1 == o.n1 && n2 == o.n2 && d == o.d; }
};

PlaneBucket bucket_of(const Soup& soup, uint32_t t, double scale) {
  const Vec3 a = soup.corner(t, 0), b = soup.corner(t, 1), c = soup.corner(t, 2);
  const Vec3 u{b.x - a.x, b.y - a.y, b.z - a.z}, v{c.x - a.x, c.y - a.y, c.z - a.z};
  const double n[3] = {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
  const int k = dominant_axis(a, b, c);
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const double ni = n[i] / n[k], nj = n[j] / n[k];
  const double d = a[k] + ni * a[i] + nj * a[j];
  const auto q = [](double x) { return std::isfinite(x) ? int64_t(std::llround(x)) : INT64_MIN; };
  return {k, q(ni * 0x1p24), q(nj * 0x1p24), q(d * 0x1p24 / scale), t};
}

bool in_plane_of(const Soup& soup, uint32_t r, uint32_t t) {
  const Vec3 a = soup.corner(r, 0), b = soup.corner(r, 1), c = soup.corner(r, 2);
  for (int k = 0; k < 3; ++k)
    if (kernel::orient3d(a, b, c, soup.corner(t, k)) != kernel::Sign::Zero) return false;
  return true;
}

}  // namespace

PlaneClasses::PlaneClasses(const Soup& soup, const std::vector<char>& member) {
  const uint32_t n = uint32_t(soup.triangles.size());
  first_.resize(n);
  std::iota(first_.begin(), first_.end(), 0u);
  double scale = 1;  // a power of two at least the largest coordinate
  for (const Vec3& p : soup.vertices)
    scale = std::max({scale, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  scale = std::exp2(std::ceil(std::log2(scale)));
  std::vector<uint32_t> members;
  for (uint32_t t = 0; t < n && t < member.size(); ++t)
    if (member[t]) members.push_back(t);
  std::vector<PlaneBucket> buckets(members.size());
  tbb::parallel_for(size_t(0), members.size(), [&](size_t i) { buckets[i] = bucket_of(soup, members[i], scale); });
  tbb::parallel_sort(buckets.begin(), buckets.end(), [](const PlaneBucket& x, const PlaneBucket& y) { return x.tie() < y.tie(); });
  std::vector<size_t> runs;  // where each bucket's run starts
  for (size_t i = 0; i < buckets.size(); ++i)
    if (i == 0 || !buckets[i].same_bucket(buckets[i - 1])) runs.push_back(i);
  runs.push_back(buckets.size());
  // Each run by itself: its triangles ascend, each joins the first earlier class whose plane
  // holds it.
  tbb::parallel_for(size_t(0), runs.size() - 1, [&](size_t r) {
    std::vector<uint32_t> classes;
    for (size_t i = runs[r]; i < runs[r + 1]; ++i) {
      const uint32_t t = buckets[i].triangle;
      for (uint32_t c : classes)
        if (in_plane_of(soup, c, t)) {
          first_[t] = c;
          break;
        }
      if (first_[t] == t) classes.push_back(t);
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
