#include "engine/arrangement/radial_sort.hpp"

#include <algorithm>

#include "kernel/big_float.hpp"
#include "kernel/exact_point.hpp"

namespace csgeval::arrangement {

using kernel::BigFloat;
using kernel::Interval;
using kernel::Sign;

namespace {

template <class T>
using V3 = std::array<T, 3>;

template <class T>
V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {T(a[1] * b[2] - a[2] * b[1]), T(a[2] * b[0] - a[0] * b[2]), T(a[0] * b[1] - a[1] * b[0])};
}
template <class T>
T dot(const V3<T>& a, const V3<T>& b) {
  return T(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}
Sign sign_z(const mpz_class& z) { return Sign(sgn(z)); }

// A face of the fan: its normal n of (a, b, c) is s times its parent's normal.
struct Spoke {
  FanEntry entry;
  uint32_t parent;
  int s;
};

bool nonzero(const V3<mpz_class>& v) { return sgn(v[0]) != 0 || sgn(v[1]) != 0 || sgn(v[2]) != 0; }

// The edge direction d: the cross product of two parents' normals that are not parallel,
// pointing from the edge's lexicographically smaller end a to b. Its interval is found from
// the normals' intervals and the ends' boxes whenever they decide (d is parallel to b - a, so
// d . (b - a) is far from 0); exact integers only when a comparison needs them.
class EdgeDirection {
 public:
  EdgeDirection(PlaneNormals& normals, const std::vector<Spoke>& spokes, const LazyPoint& a, const LazyPoint& b)
      : normals_(normals) {
    V3<Interval> ab;
    for (int k = 0; k < 3; ++k) ab[k] = b.box().c[k] - a.box().c[k];
    for (size_t i = 0; i < spokes.size() && !found_; ++i)
      for (size_t j = i + 1; j < spokes.size() && !found_; ++j) {
        V3<Interval> c = cross(normals.interval(spokes[i].parent), normals.interval(spokes[j].parent));
        if (!c[0].decided() && !c[1].decided() && !c[2].decided()) continue;
        Sign along = dot(c, ab).certain_sign();
        if (along == Sign::Zero) continue;
        found_ = true;
        pair_ = {spokes[i].parent, spokes[j].parent};
        negate_ = along == Sign::Negative;
        interval_ = negate_ ? V3<Interval>{-c[0], -c[1], -c[2]} : c;
      }
    if (!found_) {
      // Parallel-looking normals or ends too close for the boxes: all exact.
      for (size_t i = 0; i < spokes.size() && !exact_; ++i)
        for (size_t j = i + 1; j < spokes.size() && !exact_; ++j) {
          V3<mpz_class> c = cross(normals.exact(spokes[i].parent), normals.exact(spokes[j].parent));
          if (nonzero(c)) exact_ = std::move(c);
        }
      if (!exact_) throw ArrangementError("radial sort around an edge whose faces are all coplanar");
      for (int k = 0; k < 3; ++k) {
        if (sgn((*exact_)[k]) == 0) continue;
        if (sgn((*exact_)[k]) < 0)
          for (mpz_class& c : *exact_) c = -c;
        break;
      }
      for (int k = 0; k < 3; ++k) interval_[k] = kernel::to_interval((*exact_)[k]);
    }
  }
  const V3<Interval>& interval() const { return interval_; }
  const V3<mpz_class>& exact() {
    if (!exact_) {
      V3<mpz_class> c = cross(normals_.exact(pair_[0]), normals_.exact(pair_[1]));
      if (negate_)
        for (mpz_class& x : c) x = -x;
      exact_ = std::move(c);
    }
    return *exact_;
  }

 private:
  PlaneNormals& normals_;
  bool found_ = false, negate_ = false;
  std::array<uint32_t, 2> pair_{};
  V3<Interval> interval_;
  std::optional<V3<mpz_class>> exact_;
};

class Comparator {
 public:
  Comparator(PlaneNormals& normals, EdgeDirection& d) : normals_(normals), d_(d) {}

  // sign(det(n1, n2, d)): > 0 when spoke 2 is counter-clockwise after spoke 1 (within pi).
  Sign turn(const Spoke& s1, const Spoke& s2) const {
    if (s1.parent == s2.parent) return Sign::Zero;  // one plane: n x n = 0 (the usual pairs of a fan)
    const V3<Interval>& a = normals_.interval(s1.parent);
    const V3<Interval>& b = normals_.interval(s2.parent);
    Sign s = dot(cross(a, b), d_.interval()).certain_sign();
    if (s == Sign::Zero) s = sign_z(dot(cross(normals_.exact(s1.parent), normals_.exact(s2.parent)), d_.exact()));
    return s1.s * s2.s > 0 ? s : -s;
  }
  Sign alignment(const Spoke& s1, const Spoke& s2) const {
    if (s1.parent == s2.parent) return s1.s * s2.s > 0 ? Sign::Positive : Sign::Negative;  // n . n > 0
    Sign s = dot(normals_.interval(s1.parent), normals_.interval(s2.parent)).certain_sign();
    if (s == Sign::Zero) s = sign_z(dot(normals_.exact(s1.parent), normals_.exact(s2.parent)));
    return s1.s * s2.s > 0 ? s : -s;
  }

 private:
  PlaneNormals& normals_;
  EdgeDirection& d_;
};


}  // namespace

const std::array<Interval, 3>& PlaneNormals::interval(uint32_t t) {
  if (interval_slot_[t] == kNone) {
    V3<Interval> p[3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) p[i][k] = Interval(soup_.corner(t, i)[k]);
    V3<Interval> u{p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    V3<Interval> v{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    interval_slot_[t] = uint32_t(interval_.size());
    interval_.push_back(cross(u, v));
  }
  return interval_[interval_slot_[t]];
}

const std::array<mpz_class, 3>& PlaneNormals::exact(uint32_t t) {
  if (exact_slot_[t] == kNone) {
    V3<BigFloat> p[3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) p[i][k] = BigFloat(soup_.corner(t, i)[k]);
    V3<BigFloat> u{p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    V3<BigFloat> v{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    exact_slot_[t] = uint32_t(exact_.size());
    exact_.push_back(kernel::integer_vector(cross(u, v)));
  }
  return exact_[exact_slot_[t]];
}

std::vector<FanEntry> radial_sort(PlaneNormals& normals, const std::vector<LazyPoint>& vertices,
                                  const std::vector<ArrangementFace>& faces, const EdgeFans& fans, const EdgeFan& fan) {
  std::vector<Spoke> spokes;
  for (uint32_t i = fan.begin; i < fan.end; ++i) {
    const FanEntry& e = fans.entries[i];
    spokes.push_back({e, faces[e.face].parent, e.forward ? 1 : -1});
  }
  EdgeDirection d(normals, spokes, vertices[fan.a], vertices[fan.b]);
  Comparator cmp(normals, d);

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
