// Constrained Delaunay triangulation of one input triangle with the points and segments its
// intersections put in it (Lévy 2.1.3, after Sloan 1993): points are inserted by walking and
// Lawson flips; a constraint is walked from one end to the other, stopping at vertices on it
// and creating the crossing point where it meets an earlier constraint, then forced in by
// flips and the neighbourhood made Delaunay again. All geometry goes through the oracle G:
//   Sign orient2d(int a, int b, int c)       exact, > 0 counter-clockwise
//   Sign incircle(int a, int b, int c, int d) exact and perturbed (never Zero), a b c CCW
//   int  crossing(int c1, int c2)            a new point where constraints c1, c2 cross
// The result is unique for a given point set and constraint set (the perturbation makes the
// Delaunay criterion total), which makes overlapping coplanar triangles remesh identically.
#pragma once

#include <array>
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernel/sign.hpp"

namespace csgeval::arrangement {

class CdtError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

template <class G>
class ConstrainedDelaunay {
 public:
  using Sign = kernel::Sign;
  static constexpr int kNone = -1;

  struct Tri {
    std::array<int, 3> v;   // counter-clockwise
    std::array<int, 3> n;   // n[i]: neighbour across edge i, the edge opposite v[i]; kNone on the boundary
    std::array<int, 3> c;   // c[i]: constraint on edge i, or kNone
  };

  // Starts from the counter-clockwise triangle (v0, v1, v2) whose edges carry constraints
  // c0 (edge v1 v2), c1 (edge v2 v0), c2 (edge v0 v1).
  ConstrainedDelaunay(G& geometry, int v0, int v1, int v2, int c0, int c1, int c2) : g_(geometry) {
    tris_.push_back(Tri{{v0, v1, v2}, {kNone, kNone, kNone}, {c0, c1, c2}});
    touch(0);
  }

  // Inserts point p (an index of the oracle); returns the vertex it became, which is an
  // earlier vertex when p coincides with one.
  int insert_point(int p) {
    auto [t, where] = locate(p);
    if (where >= 4) return tris_[t].v[where - 4];
    if (where == 0)
      split_triangle(t, p);
    else
      split_edge(t, where - 1, p);
    return p;
  }

  // Makes the segment a b (both already vertices) a union of edges carrying constraint `cid`.
  void insert_constraint(int a, int b, int cid) {
    // Goals along the segment: b, then each crossing point created on the way (innermost last),
    // so the walk continues from the crossing instead of starting over.
    std::vector<int> goals{b};
    int guard = 0;
    while (!goals.empty()) {
      int goal = goals.back();
      if (a == goal) {
        goals.pop_back();
        continue;
      }
      if (++guard > 1 << 22) throw CdtError("constraint insertion does not terminate");
      // The wedge at a that holds direction goal.
      auto [t, k] = wedge_towards(a, goal);
      const Tri& T = tris_[t];
      int x = T.v[(k + 1) % 3], y = T.v[(k + 2) % 3];
      if (g_.orient2d(a, x, goal) == Sign::Zero) {  // x lies on the segment
        set_constraint(t, (k + 2) % 3, cid);
        a = x;
        continue;
      }
      if (g_.orient2d(a, goal, y) == Sign::Zero) {
        set_constraint(t, (k + 1) % 3, cid);
        a = y;
        continue;
      }
      // Walk the triangles the open segment crosses, from edge x y on.
      std::vector<std::pair<int, int>> crossed;  // edges as (right, left) vertices
      int target = kNone;
      int cur = t, edge = k;
      for (;;) {
        const Tri& C = tris_[cur];
        int r = C.v[(edge + 1) % 3], l = C.v[(edge + 2) % 3];
        if (C.c[edge] != kNone) {  // crosses an earlier constraint: create the crossing point
          int p = g_.crossing(C.c[edge], cid);
          split_edge(cur, edge, p);
          goals.push_back(p);
          break;
        }
        crossed.push_back({r, l});
        int u = C.n[edge];
        if (u == kNone) throw CdtError("constraint leaves the triangle");
        int j = index_of_neighbor(u, cur);
        int s = tris_[u].v[j];
        if (s == goal) {
          target = goal;
          break;
        }
        Sign o = g_.orient2d(a, goal, s);
        if (o == Sign::Zero) {
          target = s;
          break;
        }
        // U = (s, l, r) counter-clockwise; leave through (r, s) when s is left of a->goal.
        cur = u;
        edge = o == Sign::Positive ? index_of(u, l) : index_of(u, r);
      }
      if (target == kNone) continue;  // a crossing point became the next goal
      force_edge(a, target, crossed, cid);
      a = target;
    }
  }

  const std::vector<Tri>& triangles() const { return tris_; }

  // Checks the combinatorial invariants (for tests and debugging); returns "" when valid.
  std::string validate() const {
    for (size_t t = 0; t < tris_.size(); ++t) {
      const Tri& T = tris_[t];
      if (g_.orient2d(T.v[0], T.v[1], T.v[2]) != Sign::Positive) return "triangle " + std::to_string(t) + " not CCW";
      for (int i = 0; i < 3; ++i) {
        int u = T.n[i];
        if (u == kNone) continue;
        const Tri& U = tris_[u];
        int j = index_of_neighbor(u, int(t));
        if (U.n[j] != int(t)) return "neighbour link not symmetric at " + std::to_string(t);
        int a = T.v[(i + 1) % 3], b = T.v[(i + 2) % 3];
        if (U.v[(j + 1) % 3] != b || U.v[(j + 2) % 3] != a) return "neighbour edge mismatch at " + std::to_string(t);
        if ((T.c[i] == kNone) != (U.c[j] == kNone)) return "constraint flag not symmetric at " + std::to_string(t);
      }
    }
    for (size_t v = 0; v < vertex_tri_.size(); ++v) {
      int t = vertex_tri_[v];
      if (t == kNone) continue;
      const Tri& T = tris_[t];
      if (T.v[0] != int(v) && T.v[1] != int(v) && T.v[2] != int(v)) return "stale vertex triangle for " + std::to_string(v);
    }
    return "";
  }

 private:
  G& g_;
  std::vector<Tri> tris_;
  std::vector<int> vertex_tri_;  // a triangle incident to each vertex (sized on demand)

  int index_of(int t, int v) const {
    const Tri& T = tris_[t];
    return T.v[0] == v ? 0 : T.v[1] == v ? 1 : 2;
  }
  int index_of_neighbor(int t, int nb) const {
    const Tri& T = tris_[t];
    return T.n[0] == nb ? 0 : T.n[1] == nb ? 1 : 2;
  }
  void touch(int t) {
    for (int v : tris_[t].v) {
      if (v >= int(vertex_tri_.size())) vertex_tri_.resize(v + 1, kNone);
      vertex_tri_[v] = t;
    }
  }
  void link(int t, int i, int u) {  // neighbour across edge i of t is u (u's side set by caller)
    tris_[t].n[i] = u;
  }
  void relink(int outer, int old_t, int new_t) {
    if (outer == kNone) return;
    Tri& O = tris_[outer];
    for (int i = 0; i < 3; ++i)
      if (O.n[i] == old_t) {
        O.n[i] = new_t;
        return;
      }
  }
  void set_constraint(int t, int i, int cid) {
    Tri& T = tris_[t];
    if (T.c[i] == kNone) T.c[i] = cid;
    int u = T.n[i];
    if (u != kNone) {
      int j = index_of_neighbor(u, t);
      if (tris_[u].c[j] == kNone) tris_[u].c[j] = cid;
    }
  }

  // Returns (triangle, where): where 0 inside, 1..3 on edge where-1, 4..6 on vertex where-4.
  std::pair<int, int> locate(int p) {
    int t = 0;
    if (!tris_.empty()) t = int(tris_.size()) - 1;
    unsigned step = 0;
    for (;;) {
      if (++step > 4u * tris_.size() + 64) throw CdtError("point location does not terminate");
      const Tri& T = tris_[t];
      bool moved = false;
      Sign s[3];
      for (int r = 0; r < 3; ++r) {
        int i = int((r + step) % 3);
        s[i] = g_.orient2d(T.v[(i + 1) % 3], T.v[(i + 2) % 3], p);
        if (s[i] == Sign::Negative) {
          if (T.n[i] == kNone) throw CdtError("point outside the triangle");
          t = T.n[i];
          moved = true;
          break;
        }
      }
      if (moved) continue;
      int zeros = (s[0] == Sign::Zero) + (s[1] == Sign::Zero) + (s[2] == Sign::Zero);
      if (zeros == 0) return {t, 0};
      if (zeros == 1) {
        for (int i = 0; i < 3; ++i)
          if (s[i] == Sign::Zero) return {t, 1 + i};
      }
      for (int i = 0; i < 3; ++i)
        if (s[i] != Sign::Zero) return {t, 4 + i};
      throw CdtError("degenerate triangle in the triangulation");
    }
  }

  void split_triangle(int t, int p) {
    Tri T = tris_[t];
    int ids[3] = {t, int(tris_.size()), int(tris_.size()) + 1};
    tris_.resize(tris_.size() + 2);
    for (int i = 0; i < 3; ++i) {
      Tri& N = tris_[ids[i]];
      N.v = {p, T.v[(i + 1) % 3], T.v[(i + 2) % 3]};
      N.n = {T.n[i], ids[(i + 1) % 3], ids[(i + 2) % 3]};
      N.c = {T.c[i], kNone, kNone};
    }
    for (int i = 1; i < 3; ++i) relink(T.n[i], t, ids[i]);
    for (int id : ids) touch(id);
    std::vector<std::pair<int, int>> stack;
    for (int id : ids) stack.push_back({id, 0});
    legalize(stack);
  }

  // p lies on edge i of t (strictly inside it).
  void split_edge(int t, int i, int p) {
    Tri T = tris_[t];
    int a = T.v[i], b = T.v[(i + 1) % 3], c = T.v[(i + 2) % 3];  // edge b c
    int u = T.n[i], cons = T.c[i];
    int ta = t, tb = int(tris_.size());
    tris_.push_back({});
    int ua = kNone, ub = kNone, d = kNone;
    Tri U{};
    if (u != kNone) {
      U = tris_[u];
      int j = index_of_neighbor(u, t);
      d = U.v[j];
      ua = u;
      ub = int(tris_.size());
      tris_.push_back({});
      // U = (d, c, b): its edge opposite c is (b, d), opposite b is (d, c).
      int jc = index_of(u, c), jb = index_of(u, b);
      // ua = (d, c, p), ub = (d, p, b)
      tris_[ua] = Tri{{d, c, p}, {tb, ub, U.n[jb]}, {cons, kNone, U.c[jb]}};
      tris_[ub] = Tri{{d, p, b}, {ta, U.n[jc], ua}, {cons, U.c[jc], kNone}};
      relink(U.n[jc], u, ub);
    }
    // ta = (a, b, p), tb = (a, p, c)
    int ib = (i + 1) % 3, ic = (i + 2) % 3;  // T's edge opposite b is (c, a); opposite c is (a, b)
    tris_[ta] = Tri{{a, b, p}, {ub, tb, T.n[ic]}, {cons, kNone, T.c[ic]}};
    tris_[tb] = Tri{{a, p, c}, {ua, T.n[ib], ta}, {cons, T.c[ib], kNone}};
    relink(T.n[ib], t, tb);
    touch(ta);
    touch(tb);
    if (u != kNone) {
      touch(ua);
      touch(ub);
    }
    std::vector<std::pair<int, int>> stack{{ta, 2}, {tb, 1}};
    if (u != kNone) {
      stack.push_back({ua, 2});
      stack.push_back({ub, 1});
    }
    legalize(stack);
  }

  // Flips edge i of t: t = (x, a, b), neighbour (d, b, a) become (x, a, d) and (x, d, b).
  void flip(int t, int i) {
    Tri T = tris_[t];
    int u = T.n[i];
    Tri U = tris_[u];
    int j = index_of_neighbor(u, t);
    int x = T.v[i], a = T.v[(i + 1) % 3], b = T.v[(i + 2) % 3], d = U.v[j];
    int ja = index_of(u, a), jb = index_of(u, b);
    int ia = (i + 1) % 3, ib = (i + 2) % 3;
    // t' = (x, a, d): opposite x is (a, d) = U's edge opposite b; opposite a is (d, x) -> u';
    //                 opposite d is (x, a) = T's edge opposite b.
    // u' = (x, d, b): opposite x is (d, b) = U's edge opposite a; opposite d is (b, x) = T's
    //                 edge opposite a; opposite b is (x, d) -> t'.
    tris_[t] = Tri{{x, a, d}, {U.n[jb], u, T.n[ib]}, {U.c[jb], kNone, T.c[ib]}};
    tris_[u] = Tri{{x, d, b}, {U.n[ja], T.n[ia], t}, {U.c[ja], T.c[ia], kNone}};
    relink(U.n[jb], u, t);
    relink(T.n[ia], t, u);
    touch(t);
    touch(u);
  }

  // Lawson: flip every unconstrained edge whose far vertex lies inside the circumcircle.
  void legalize(std::vector<std::pair<int, int>>& stack) {
    while (!stack.empty()) {
      auto [t, i] = stack.back();
      stack.pop_back();
      const Tri& T = tris_[t];
      int u = T.n[i];
      if (u == kNone || T.c[i] != kNone) continue;
      int j = index_of_neighbor(u, t);
      int d = tris_[u].v[j];
      if (g_.incircle(T.v[0], T.v[1], T.v[2], d) != Sign::Positive) continue;
      flip(t, i);
      // The two edges beyond the flipped quad on each side.
      stack.push_back({t, 0});
      stack.push_back({u, 0});
      stack.push_back({t, 2});
      stack.push_back({u, 1});
    }
  }

  // Calls f(triangle, index of a in it) for the triangles around vertex a, counter-clockwise
  // from the most clockwise one, until f returns true; returns whether it did.
  template <class F>
  bool around(int a, F f) const {
    int t = vertex_tri_[a];
    const int start = t;
    for (;;) {  // rotate clockwise to the boundary, or all the way round
      int prev = tris_[t].n[(index_of(t, a) + 2) % 3];
      if (prev == kNone || prev == start) break;
      t = prev;
    }
    const int first = t;
    for (size_t steps = 0;; ++steps) {
      int k = index_of(t, a);
      if (f(t, k)) return true;
      int next = tris_[t].n[(k + 1) % 3];
      if (next == kNone || next == first) return false;
      t = next;
      if (steps > tris_.size()) throw CdtError("broken vertex fan");
    }
  }

  std::pair<int, int> wedge_towards(int a, int b) const {
    std::pair<int, int> found{kNone, kNone};
    around(a, [&](int t, int k) {
      const Tri& T = tris_[t];
      int x = T.v[(k + 1) % 3], y = T.v[(k + 2) % 3];
      if (g_.orient2d(a, x, b) == Sign::Negative || g_.orient2d(a, b, y) == Sign::Negative) return false;
      found = {t, k};
      return true;
    });
    if (found.first == kNone) throw CdtError("no triangle around a vertex faces the constraint");
    return found;
  }

  // (triangle, edge index) of edge u v.
  std::pair<int, int> find_edge(int u, int v) const {
    std::pair<int, int> found{kNone, kNone};
    around(u, [&](int t, int k) {
      const Tri& T = tris_[t];
      if (T.v[(k + 1) % 3] == v) found = {t, (k + 2) % 3};
      if (T.v[(k + 2) % 3] == v) found = {t, (k + 1) % 3};
      return found.first != kNone;
    });
    if (found.first == kNone) throw CdtError("edge not found");
    return found;
  }

  bool crosses(int a, int c, int p, int q) const {
    if (p == a || p == c || q == a || q == c) return false;
    Sign sp = g_.orient2d(a, c, p), sq = g_.orient2d(a, c, q);
    return sp != Sign::Zero && sq != Sign::Zero && sp != sq;
  }

  // Sloan's edge forcing: flip the crossed edges away until a c is an edge, constrain it (so
  // that nothing flips it back), then make the flipped edges Delaunay again.
  void force_edge(int a, int c, const std::vector<std::pair<int, int>>& crossed_edges, int cid) {
    std::deque<std::pair<int, int>> queue(crossed_edges.begin(), crossed_edges.end());
    std::vector<std::pair<int, int>> fresh;
    size_t stall = 0;
    while (!queue.empty()) {
      auto [u, v] = queue.front();
      queue.pop_front();
      auto [t, i] = find_edge(u, v);
      int w = tris_[t].n[i];
      int p = tris_[t].v[i], q = tris_[w].v[index_of_neighbor(w, t)];
      Sign su = g_.orient2d(p, q, u), sv = g_.orient2d(p, q, v);
      bool convex = su != Sign::Zero && sv != Sign::Zero && su != sv;
      if (!convex) {
        queue.push_back({u, v});
        if (++stall > 4 * queue.size() + 16) throw CdtError("edge forcing stalls");
        continue;
      }
      stall = 0;
      flip(t, i);
      if (crosses(a, c, p, q))
        queue.push_back({p, q});
      else
        fresh.push_back({p, q});
    }
    auto [et, ei] = find_edge(a, c);
    set_constraint(et, ei, cid);
    std::vector<std::pair<int, int>> stack;
    for (auto [p, q] : fresh) {
      if ((p == a && q == c) || (p == c && q == a)) continue;
      stack.push_back(find_edge(p, q));
    }
    legalize(stack);
  }
};

}  // namespace csgeval::arrangement
