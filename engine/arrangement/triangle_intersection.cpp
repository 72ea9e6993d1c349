#include "engine/arrangement/triangle_intersection.hpp"

#include <algorithm>

#include "kernel/big_float.hpp"
#include "kernel/interval.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

bool on_same_edge(uint8_t s1, uint8_t s2) {
  if (is_edge(s1) && is_edge(s2)) return s1 == s2;
  if (is_edge(s1) && is_vertex(s2)) return s2 == edge_start(s1) || s2 == edge_end(s1);
  if (is_vertex(s1) && is_edge(s2)) return s1 == edge_start(s2) || s1 == edge_end(s2);
  if (is_vertex(s1) && is_vertex(s2)) return true;  // two corners of a triangle share an edge
  return false;
}

int dominant_axis(Vec3 a, Vec3 b, Vec3 c) {
  using kernel::Interval;
  Interval ab[3], ac[3];
  for (int k = 0; k < 3; ++k) {
    ab[k] = Interval(b[k]) - Interval(a[k]);
    ac[k] = Interval(c[k]) - Interval(a[k]);
  }
  Interval n[3];
  for (int k = 0; k < 3; ++k) {
    int u = (k + 1) % 3, v = (k + 2) % 3;
    Interval m = ab[u] * ac[v] - ab[v] * ac[u];
    n[k] = m.lo >= 0 ? m : m.hi <= 0 ? -m : Interval(0.0, std::max(-m.lo, m.hi));  // |m|
  }
  // Decided when one magnitude certainly exceeds the two others (ties: lowest axis).
  auto certainly_ge = [](Interval x, Interval y) { return x.lo > y.hi; };
  for (int k = 0; k < 3; ++k)
    if (certainly_ge(n[k], n[(k + 1) % 3]) && certainly_ge(n[k], n[(k + 2) % 3])) return k;
  kernel::BigFloat e[3];
  for (int k = 0; k < 3; ++k) {
    int u = (k + 1) % 3, v = (k + 2) % 3;
    using kernel::BigFloat;
    BigFloat m = (BigFloat(b[u]) - BigFloat(a[u])) * (BigFloat(c[v]) - BigFloat(a[v])) -
                 (BigFloat(b[v]) - BigFloat(a[v])) * (BigFloat(c[u]) - BigFloat(a[u]));
    e[k] = m.sign() == Sign::Negative ? -m : m;
  }
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (compare(e[k], e[best]) == Sign::Positive) best = k;
  return best;
}

int projected_orientation(Vec3 a, Vec3 b, Vec3 c, int axis) {
  return kernel::orient2d(a, b, c, axis) == Sign::Positive ? 1 : -1;
}

namespace {

// One triangle of the pair, seen from the routines below.
struct Corners {
  Vec3 p[3];
  uint32_t id[3];
};

// Collects distinct points; `swap` maps (simplex of A, simplex of B) to (first, second).
struct PointList {
  std::vector<IntersectionPoint>* out;
  void add(uint8_t first, uint8_t second) {
    IntersectionPoint ip{first, second};
    if (std::find(out->begin(), out->end(), ip) == out->end()) out->push_back(ip);
  }
  void add_oriented(uint8_t in_a, uint8_t in_b, bool a_is_first) {
    if (a_is_first)
      add(in_a, in_b);
    else
      add(in_b, in_a);
  }
};

// Where point q lies in closed triangle B (projected), as a simplex of B, or -1 outside.
int locate_2d(Vec3 q, const Corners& B, int axis, int orientation) {
  Sign s[3];
  for (int k = 0; k < 3; ++k) {
    // Edge E_k = (V_{k+1}, V_{k+2}); oriented so that "inside" is positive.
    Sign o = kernel::orient2d(B.p[(k + 1) % 3], B.p[(k + 2) % 3], q, axis);
    s[k] = orientation > 0 ? o : -o;
    if (s[k] == Sign::Negative) return -1;
  }
  int zeros = (s[0] == Sign::Zero) + (s[1] == Sign::Zero) + (s[2] == Sign::Zero);
  if (zeros == 0) return kT;
  if (zeros == 1) {
    for (int k = 0; k < 3; ++k)
      if (s[k] == Sign::Zero) return kE0 + k;
  }
  // Two zero edges meet at the vertex opposite the nonzero one.
  for (int k = 0; k < 3; ++k)
    if (s[k] != Sign::Zero) return kV0 + k;
  return -1;  // three zeros: impossible for a non-degenerate B
}

// p strictly between a and b, given that the three are collinear.
bool strictly_between(Vec3 a, Vec3 b, Vec3 p) {
  for (int k = 0; k < 3; ++k) {
    if (a[k] == b[k]) continue;
    return (a[k] < p[k] && p[k] < b[k]) || (b[k] < p[k] && p[k] < a[k]);
  }
  return false;
}

// Edge e of A against B, all in one plane (Lévy's edge_triangle_2D): its endpoints in B, B's
// corners on it, and proper crossings with B's edges.
void edge_triangle_2d(const Corners& A, uint8_t e, const Corners& B, int axis, int b_orientation,
                      PointList& pts, bool a_is_first) {
  uint8_t i = edge_start(e), j = edge_end(e);
  Vec3 q1 = A.p[i], q2 = A.p[j];
  for (uint8_t end : {i, j}) {
    int where = locate_2d(A.p[end], B, axis, b_orientation);
    if (where >= 0) pts.add_oriented(uint8_t(kV0 + end), uint8_t(where), a_is_first);
  }
  Sign side[3];
  for (int k = 0; k < 3; ++k) {
    side[k] = kernel::orient2d(q1, q2, B.p[k], axis);
    if (side[k] == Sign::Zero && strictly_between(q1, q2, B.p[k])) pts.add_oriented(e, uint8_t(kV0 + k), a_is_first);
  }
  for (int k = 0; k < 3; ++k) {
    int u = (k + 1) % 3, v = (k + 2) % 3;  // B's edge E_k
    if (side[u] == Sign::Zero || side[v] == Sign::Zero || side[u] == side[v]) continue;
    Sign s1 = kernel::orient2d(B.p[u], B.p[v], q1, axis), s2 = kernel::orient2d(B.p[u], B.p[v], q2, axis);
    if (s1 != Sign::Zero && s2 != Sign::Zero && s1 != s2) pts.add_oriented(e, uint8_t(kE0 + k), a_is_first);
  }
}

// Edge e of A against B in 3D (Lévy's edge_triangle); s1, s2: sides of e's ends w.r.t. B.
void edge_triangle_3d(const Corners& A, uint8_t e, const Corners& B, Sign s1, Sign s2, int b_axis,
                      int b_orientation, PointList& pts, bool a_is_first) {
  if (s1 != Sign::Zero && s1 == s2) return;
  uint8_t i = edge_start(e), j = edge_end(e);
  if (s1 == Sign::Zero && s2 == Sign::Zero) {
    edge_triangle_2d(A, e, B, b_axis, b_orientation, pts, a_is_first);
    return;
  }
  Vec3 q1 = A.p[i], q2 = A.p[j];
  Sign o[3];  // o[k]: the line q1 q2 against B's edge E_k
  for (int k = 0; k < 3; ++k) o[k] = kernel::orient3d(q1, q2, B.p[(k + 1) % 3], B.p[(k + 2) % 3]);
  for (int k = 0; k < 3; ++k)
    if (o[k] != Sign::Zero && o[(k + 1) % 3] != Sign::Zero && o[k] != o[(k + 1) % 3]) return;
  int zeros = (o[0] == Sign::Zero) + (o[1] == Sign::Zero) + (o[2] == Sign::Zero);
  uint8_t in_b = kT;
  if (zeros == 1) {
    for (int k = 0; k < 3; ++k)
      if (o[k] == Sign::Zero) in_b = uint8_t(kE0 + k);
  } else if (zeros == 2) {
    for (int k = 0; k < 3; ++k)
      if (o[k] != Sign::Zero) in_b = uint8_t(kV0 + k);
  } else if (zeros == 3) {
    return;  // the line lies in B's plane: handled as 2D above
  }
  uint8_t in_a = s1 == Sign::Zero ? uint8_t(kV0 + i) : s2 == Sign::Zero ? uint8_t(kV0 + j) : e;
  pts.add_oriented(in_a, in_b, a_is_first);
}

Corners corners_of(const Soup& soup, uint32_t t) {
  Corners c;
  for (int k = 0; k < 3; ++k) {
    c.id[k] = soup.triangles[t].v[k];
    c.p[k] = soup.point(c.id[k]);
  }
  return c;
}

// Connects the points: a segment for two points; for a coplanar polygon, every pair of points
// on one closed edge of either triangle (Lévy 2.1.2).
void connect(TriangleIntersection& r) {
  const auto& P = r.points;
  if (P.size() == 2) {
    r.segments.push_back({0, 1});
    return;
  }
  if (!r.coplanar) return;
  for (int i = 0; i < int(P.size()); ++i)
    for (int j = i + 1; j < int(P.size()); ++j)
      if (on_same_edge(P[i].in_first, P[j].in_first) || on_same_edge(P[i].in_second, P[j].in_second))
        r.segments.push_back({i, j});
}

}  // namespace

TriangleIntersection intersect_triangles(const Soup& soup, uint32_t t, uint32_t u) {
  TriangleIntersection result;
  Corners A = corners_of(soup, t), B = corners_of(soup, u);
  // Sides of each triangle's corners with respect to the other's plane.
  Sign sa[3], sb[3];
  for (int k = 0; k < 3; ++k) {
    sa[k] = kernel::orient3d(B.p[0], B.p[1], B.p[2], A.p[k]);
    sb[k] = kernel::orient3d(A.p[0], A.p[1], A.p[2], B.p[k]);
  }
  auto strictly_one_side = [](const Sign* s) {
    return s[0] != Sign::Zero && s[0] == s[1] && s[1] == s[2];
  };
  if (strictly_one_side(sa) || strictly_one_side(sb)) return result;

  PointList pts{&result.points};
  result.coplanar = sb[0] == Sign::Zero && sb[1] == Sign::Zero && sb[2] == Sign::Zero;
  int a_axis = dominant_axis(A.p[0], A.p[1], A.p[2]);
  int b_axis = dominant_axis(B.p[0], B.p[1], B.p[2]);
  if (result.coplanar) {
    int a_or = projected_orientation(A.p[0], A.p[1], A.p[2], a_axis);
    int b_or = projected_orientation(B.p[0], B.p[1], B.p[2], a_axis);
    for (uint8_t e = kE0; e <= kE2; ++e) edge_triangle_2d(A, e, B, a_axis, b_or, pts, true);
    for (uint8_t e = kE0; e <= kE2; ++e) edge_triangle_2d(B, e, A, a_axis, a_or, pts, false);
  } else {
    int a_or = projected_orientation(A.p[0], A.p[1], A.p[2], a_axis);
    int b_or = projected_orientation(B.p[0], B.p[1], B.p[2], b_axis);
    for (uint8_t e = kE0; e <= kE2; ++e)
      edge_triangle_3d(A, e, B, sa[edge_start(e)], sa[edge_end(e)], b_axis, b_or, pts, true);
    for (uint8_t e = kE0; e <= kE2; ++e)
      edge_triangle_3d(B, e, A, sb[edge_start(e)], sb[edge_end(e)], a_axis, a_or, pts, false);
  }
  connect(result);
  return result;
}

}  // namespace csgeval::arrangement
