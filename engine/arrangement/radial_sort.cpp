#include "engine/arrangement/radial_sort.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "kernel/big_float.hpp"
#include "kernel/interval.hpp"

namespace csgeval::arrangement {

using kernel::BigFloat;
using kernel::Interval;
using kernel::Sign;

namespace {

template <class T>
using V3 = std::array<T, 3>;

template <class T>
V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class T>
T dot(const V3<T>& a, const V3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class T>
V3<T> scaled(const V3<T>& a, int s) {
  return s > 0 ? a : V3<T>{T() - a[0], T() - a[1], T() - a[2]};
}

template <class T>
V3<T> normal_of(const Soup& soup, uint32_t t) {
  V3<T> p[3];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) p[i][k] = T(soup.corner(t, i)[k]);
  V3<T> u{p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
  V3<T> v{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
  return cross(u, v);
}


// A face of the fan: its normal n of (a, b, c) in both number types.
struct Spoke {
  FanEntry entry;
  V3<Interval> ni;
  V3<BigFloat> ne;
};

class Comparator {
 public:
  Comparator(V3<Interval> di, V3<BigFloat> de) : di_(di), de_(std::move(de)) {}

  // sign(det(n1, n2, d)): > 0 when spoke 2 is counter-clockwise after spoke 1 (within pi).
  Sign turn(const Spoke& s1, const Spoke& s2) const {
    Sign s = dot(cross(s1.ni, s2.ni), di_).certain_sign();
    if (s != Sign::Zero) return s;
    return dot(cross(s1.ne, s2.ne), de_).sign();
  }
  Sign alignment(const Spoke& s1, const Spoke& s2) const {
    Sign s = dot(s1.ni, s2.ni).certain_sign();
    if (s != Sign::Zero) return s;
    return dot(s1.ne, s2.ne).sign();
  }

 private:
  V3<Interval> di_;
  V3<BigFloat> de_;
};

}  // namespace

std::vector<FanEntry> radial_sort(const Soup& soup, const std::vector<ArrangementFace>& faces,
                                  const EdgeFans& fans, const EdgeFan& fan) {
  std::vector<Spoke> spokes;
  for (uint32_t i = fan.begin; i < fan.end; ++i) {
    const FanEntry& e = fans.entries[i];
    uint32_t parent = faces[e.face].parent;
    int s = e.forward ? 1 : -1;
    spokes.push_back({e, scaled(normal_of<Interval>(soup, parent), s), scaled(normal_of<BigFloat>(soup, parent), s)});
  }
  // The edge direction from two non-parallel normals.
  std::optional<V3<BigFloat>> d;
  for (size_t i = 1; i < spokes.size() && !d; ++i) {
    V3<BigFloat> c = cross(spokes[0].ne, spokes[i].ne);
    if (!c[0].is_zero() || !c[1].is_zero() || !c[2].is_zero()) d = c;
  }
  for (size_t i = 1; i < spokes.size() && !d; ++i)
    for (size_t j = i + 1; j < spokes.size() && !d; ++j) {
      V3<BigFloat> c = cross(spokes[i].ne, spokes[j].ne);
      if (!c[0].is_zero() || !c[1].is_zero() || !c[2].is_zero()) d = c;
    }
  if (!d) throw ArrangementError("radial sort around an edge whose faces are all coplanar");
  // Point from the lexicographically smaller end a to b: first nonzero component positive.
  for (int k = 0; k < 3; ++k) {
    if ((*d)[k].is_zero()) continue;
    if ((*d)[k].sign() == Sign::Negative) *d = scaled(*d, -1);
    break;
  }
  V3<Interval> di;
  for (int k = 0; k < 3; ++k) di[k] = (*d)[k].to_interval();
  Comparator cmp(di, *d);

  // Angle classes relative to spoke 0: 0 itself, 1 in (0, pi), 2 at pi, 3 in (pi, 2 pi).
  const Spoke& ref = spokes[0];
  std::vector<int> cls(spokes.size());
  cls[0] = 0;
  for (size_t i = 1; i < spokes.size(); ++i) {
    Sign t = cmp.turn(ref, spokes[i]);
    if (t == Sign::Positive)
      cls[i] = 1;
    else if (t == Sign::Negative)
      cls[i] = 3;
    else if (cmp.alignment(ref, spokes[i]) == Sign::Negative)
      cls[i] = 2;
    else
      throw ArrangementError("two distinct faces share a half-plane around an edge");
  }
  std::vector<size_t> order(spokes.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t x, size_t y) {
    if (cls[x] != cls[y]) return cls[x] < cls[y];
    if (cls[x] == 0 || cls[x] == 2) return x < y;
    return cmp.turn(spokes[x], spokes[y]) == Sign::Positive;
  });
  for (size_t i = 0; i + 1 < order.size(); ++i) {
    size_t x = order[i], y = order[i + 1];
    if (cls[x] == cls[y] && cmp.turn(spokes[x], spokes[y]) == Sign::Zero)
      throw ArrangementError("two distinct faces share a half-plane around an edge");
  }
  std::vector<FanEntry> out;
  for (size_t i : order) out.push_back(spokes[i].entry);
  return out;
}

}  // namespace csgeval::arrangement
