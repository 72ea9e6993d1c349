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

// Predicates on soup vertices: a repeated vertex makes them zero without arithmetic (adjacent
// triangles share vertices, and most candidate pairs are adjacent).
Sign orient3d_ids(Vec3 a, uint32_t ia, Vec3 b, uint32_t ib, Vec3 c, uint32_t ic, Vec3 d, uint32_t id) {
  if (ia == ib || ia == ic || ia == id || ib == ic || ib == id || ic == id) return Sign::Zero;
  return kernel::orient3d(a, b, c, d);
}
Sign orient2d_ids(Vec3 a, uint32_t ia, Vec3 b, uint32_t ib, Vec3 c, uint32_t ic, int axis) {
  if (ia == ib || ia == ic || ib == ic) return Sign::Zero;
  return kernel::orient2d(a, b, c, axis);
}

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
int locate_2d(Vec3 q, uint32_t qid, const Corners& B, int axis, int orientation) {
  Sign s[3];
  for (int k = 0; k < 3; ++k) {
    // Edge E_k = (V_{k+1}, V_{k+2}); oriented so that "inside" is positive.
    Sign o = orient2d_ids(B.p[(k + 1) % 3], B.id[(k + 1) % 3], B.p[(k + 2) % 3], B.id[(k + 2) % 3], q, qid, axis);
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
    int where = locate_2d(A.p[end], A.id[end], B, axis, b_orientation);
    if (where >= 0) pts.add_oriented(uint8_t(kV0 + end), uint8_t(where), a_is_first);
  }
  Sign side[3];
  for (int k = 0; k < 3; ++k) {
    side[k] = orient2d_ids(q1, A.id[i], q2, A.id[j], B.p[k], B.id[k], axis);
    if (side[k] == Sign::Zero && strictly_between(q1, q2, B.p[k])) pts.add_oriented(e, uint8_t(kV0 + k), a_is_first);
  }
  for (int k = 0; k < 3; ++k) {
    int u = (k + 1) % 3, v = (k + 2) % 3;  // B's edge E_k
    if (side[u] == Sign::Zero || side[v] == Sign::Zero || side[u] == side[v]) continue;
    Sign s1 = orient2d_ids(B.p[u], B.id[u], B.p[v], B.id[v], q1, A.id[i], axis);
    Sign s2 = orient2d_ids(B.p[u], B.id[u], B.p[v], B.id[v], q2, A.id[j], axis);
    if (s1 != Sign::Zero && s2 != Sign::Zero && s1 != s2) pts.add_oriented(e, uint8_t(kE0 + k), a_is_first);
  }
}

// A triangle's dominant projection and its orientation there, computed when first needed
// (only the 2D cases need them).
class LazyProjection {
 public:
  explicit LazyProjection(const Corners& t) : t_(t) {}
  int axis() {
    if (axis_ < 0) axis_ = dominant_axis(t_.p[0], t_.p[1], t_.p[2]);
    return axis_;
  }
  // +1 when counter-clockwise in `projection_axis`.
  int orientation(int projection_axis) { return projected_orientation(t_.p[0], t_.p[1], t_.p[2], projection_axis); }

 private:
  const Corners& t_;
  int axis_ = -1;
};

// Edge e of A against B in 3D (Lévy's edge_triangle); s1, s2: sides of e's ends w.r.t. B.
void edge_triangle_3d(const Corners& A, uint8_t e, const Corners& B, Sign s1, Sign s2, LazyProjection& b_projection,
                      PointList& pts, bool a_is_first) {
  if (s1 != Sign::Zero && s1 == s2) return;
  uint8_t i = edge_start(e), j = edge_end(e);
  if (s1 == Sign::Zero && s2 == Sign::Zero) {
    int axis = b_projection.axis();
    edge_triangle_2d(A, e, B, axis, b_projection.orientation(axis), pts, a_is_first);
    return;
  }
  Vec3 q1 = A.p[i], q2 = A.p[j];
  Sign o[3];  // o[k]: the line q1 q2 against B's edge E_k
  for (int k = 0; k < 3; ++k) {
    int u = (k + 1) % 3, v = (k + 2) % 3;
    o[k] = orient3d_ids(q1, A.id[i], q2, A.id[j], B.p[u], B.id[u], B.p[v], B.id[v]);
  }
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

bool apart_along_plane_line(const Vec3 (&a)[3], const Sign (&sa)[3], const Vec3 (&b)[3], const Sign (&sb)[3]) {
  // The corner alone on its side of the other's plane (the other two share a sign).
  auto alone = [](const Sign (&s)[3]) { return s[1] == s[2] ? 0 : s[0] == s[2] ? 1 : 2; };
  const int i = alone(sa), j = alone(sb);
  Vec3 p1 = a[i], q1 = a[(i + 1) % 3], r1 = a[(i + 2) % 3];
  Vec3 p2 = b[j], q2 = b[(j + 1) % 3], r2 = b[(j + 2) % 3];
  // Guigue and Devillers' bracket [a, b, c, d] is the opposite of orient3d(a, b, c, d). Orient
  // each plane so that the other triangle's lone corner is on its positive side...
  if (sa[i] == Sign::Positive) std::swap(q2, r2);  // [p2, q2, r2, p1] = -sa[i] > 0
  if (sb[j] == Sign::Positive) std::swap(q1, r1);  // [p1, q1, r1, p2] = -sb[j] > 0
  // ... then the two segments on the planes' common line overlap exactly when
  // [p1, q1, p2, q2] <= 0 and [p1, r1, r2, p2] <= 0.
  return kernel::orient3d(p1, q1, p2, q2) == Sign::Negative || kernel::orient3d(p1, r1, r2, p2) == Sign::Negative;
}

TriangleIntersection intersect_triangles(const Soup& soup, uint32_t t, uint32_t u) {
  TriangleIntersection result;
  Corners A = corners_of(soup, t), B = corners_of(soup, u);
  auto is_shared = [](uint32_t v, const Corners& other) { return v == other.id[0] || v == other.id[1] || v == other.id[2]; };
  // Sides of B's corners with respect to A's plane, then of A's with respect to B's: the
  // corners shared are on both planes. Nothing new when the corners not shared of either
  // triangle lie strictly on one side of the other's plane: then that triangle meets the
  // plane only in the shared corners, which both triangles contain (for two shared corners:
  // in their common edge).
  auto strictly_one_side = [&](const Sign* s, const Corners& T, const Corners& other) {
    Sign side = Sign::Zero;
    for (int k = 0; k < 3; ++k) {
      if (is_shared(T.id[k], other)) continue;
      if (s[k] == Sign::Zero || (side != Sign::Zero && s[k] != side)) return false;
      side = s[k];
    }
    return side != Sign::Zero;
  };
  Sign sa[3], sb[3];
  for (int k = 0; k < 3; ++k) sb[k] = orient3d_ids(A.p[0], A.id[0], A.p[1], A.id[1], A.p[2], A.id[2], B.p[k], B.id[k]);
  if (strictly_one_side(sb, B, A)) return result;
  for (int k = 0; k < 3; ++k) sa[k] = orient3d_ids(B.p[0], B.id[0], B.p[1], B.id[1], B.p[2], B.id[2], A.p[k], A.id[k]);
  if (strictly_one_side(sa, A, B)) return result;
  // Each crosses the other's plane, no corner on it (nor shared: a shared corner has sign zero):
  // the usual pair of a broad phase's candidates, decided by two more signs before the edges.
  const bool generic = sa[0] != Sign::Zero && sa[1] != Sign::Zero && sa[2] != Sign::Zero && sb[0] != Sign::Zero &&
                       sb[1] != Sign::Zero && sb[2] != Sign::Zero;
  if (generic && apart_along_plane_line(A.p, sa, B.p, sb)) return result;

  PointList pts{&result.points};
  result.coplanar = sb[0] == Sign::Zero && sb[1] == Sign::Zero && sb[2] == Sign::Zero;
  LazyProjection a_projection(A), b_projection(B);
  if (result.coplanar) {
    int axis = a_projection.axis();
    int a_or = a_projection.orientation(axis), b_or = b_projection.orientation(axis);
    for (uint8_t e = kE0; e <= kE2; ++e) edge_triangle_2d(A, e, B, axis, b_or, pts, true);
    for (uint8_t e = kE0; e <= kE2; ++e) edge_triangle_2d(B, e, A, axis, a_or, pts, false);
  } else {
    for (uint8_t e = kE0; e <= kE2; ++e)
      edge_triangle_3d(A, e, B, sa[edge_start(e)], sa[edge_end(e)], b_projection, pts, true);
    for (uint8_t e = kE0; e <= kE2; ++e)
      edge_triangle_3d(B, e, A, sb[edge_start(e)], sb[edge_end(e)], a_projection, pts, false);
  }
  connect(result);
  return result;
}

}  // namespace csgeval::arrangement
