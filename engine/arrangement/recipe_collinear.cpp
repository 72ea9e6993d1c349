#include "engine/arrangement/recipe_collinear.hpp"

#include <algorithm>

#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

namespace {

struct Line {
  uint32_t a, b;  // a < b
};

bool same_edge(uint32_t x0, uint32_t x1, Line l) { return std::min(x0, x1) == l.a && std::max(x0, x1) == l.b; }

// The point lies on the line through input vertices l.a, l.b by construction.
bool on_line(const PointKey& k, Line l) {
  switch (k.kind) {
    case PointKind::Vertex:
      return k.id[0] == l.a || k.id[0] == l.b;
    case PointKind::EdgePlane:
      return same_edge(k.id[0], k.id[1], l);
    case PointKind::CoplanarEdges:
      return same_edge(k.id[0], k.id[1], l) || same_edge(k.id[2], k.id[3], l);
    case PointKind::ThreePlanes:
      return false;
  }
  return false;
}

// A plane through three input points (a soup triangle's corners, or an input edge's ends and
// another input vertex), not collinear.
struct Plane {
  Vec3 a, b, c;
};

Plane plane_of(const Soup& soup, uint32_t t) { return {soup.corner(t, 0), soup.corner(t, 1), soup.corner(t, 2)}; }

// Input point x lies in plane P: exact, on input doubles (no construction).
bool point_on(const Plane& P, Vec3 x) {
  return x == P.a || x == P.b || x == P.c || kernel::orient3d(P.a, P.b, P.c, x) == kernel::Sign::Zero;
}

bool triangle_in(const Soup& soup, uint32_t t, const Plane& P) {
  for (int k = 0; k < 3; ++k)
    if (!point_on(P, soup.corner(t, k))) return false;
  return true;
}

// The point lies in plane P by construction: an input vertex in it; on a triangle's plane that
// is P (the other half of a box's face, say); on an input edge whose ends are in it.
bool on_plane(const Soup& soup, const PointKey& k, const Plane& P) {
  const auto edge_in = [&](uint32_t a, uint32_t b) { return point_on(P, soup.point(a)) && point_on(P, soup.point(b)); };
  switch (k.kind) {
    case PointKind::Vertex:
      return point_on(P, soup.point(k.id[0]));
    case PointKind::EdgePlane:
      return triangle_in(soup, k.id[2], P) || edge_in(k.id[0], k.id[1]);
    case PointKind::CoplanarEdges:
      return edge_in(k.id[0], k.id[1]) || edge_in(k.id[2], k.id[3]);
    case PointKind::ThreePlanes:
      return triangle_in(soup, k.id[0], P) || triangle_in(soup, k.id[1], P) || triangle_in(soup, k.id[2], P);
  }
  return false;
}

template <class F>
void for_each_line(const PointKey& k, F f) {
  if (k.kind == PointKind::EdgePlane) f(Line{k.id[0], k.id[1]});
  if (k.kind == PointKind::CoplanarEdges) {
    f(Line{k.id[0], k.id[1]});
    f(Line{k.id[2], k.id[3]});
  }
}

template <class F>
void for_each_plane(const PointKey& k, F f) {
  if (k.kind == PointKind::EdgePlane) f(k.id[2]);
  if (k.kind == PointKind::ThreePlanes)
    for (int i = 0; i < 3; ++i) f(k.id[i]);
}

}  // namespace

bool recipes_prove_collinear(const Soup& soup, uint32_t plane, const PointKey& p, const PointKey& q, const PointKey& r) {
  if (p == q || q == r || r == p) return true;  // a repeated point
  const PointKey* keys[3] = {&p, &q, &r};
  bool proven = false;
  // An input edge's line through all three (three input vertices never get here: their
  // orientation is decided in double arithmetic).
  for (const PointKey* k : keys)
    for_each_line(*k, [&](Line l) { proven = proven || (on_line(p, l) && on_line(q, l) && on_line(r, l)); });
  if (proven) return true;
  // The line where another plane meets `plane`: every point of `plane` that is on that plane
  // too, unless the two planes are one. The other plane is a triangle's from a recipe, or one
  // through a recipe's input edge and another recipe's input vertex (three points crossing
  // `plane` on edges of one face of another operand, whose triangles no recipe names).
  const auto line_with = [&](const Plane& P) {
    return on_plane(soup, p, P) && on_plane(soup, q, P) && on_plane(soup, r, P) && !triangle_in(soup, plane, P);
  };
  for (const PointKey* k : keys)
    for_each_plane(*k, [&](uint32_t u) { proven = proven || (u != plane && line_with(plane_of(soup, u))); });
  if (proven) return true;
  // (Only the first two recipes with an edge: when all three cross on edges of one face, its
  // plane is among those; more candidates cost more than the construction they might spare.)
  const PointKey *first = nullptr, *second = nullptr;
  for (const PointKey* k : keys) {
    if (k->kind != PointKind::EdgePlane && k->kind != PointKind::CoplanarEdges) continue;
    if (!first)
      first = k;
    else if (!second)
      second = k;
  }
  if (!second) return false;
  for_each_line(*first, [&](Line l) {
    const Vec3 a = soup.point(l.a), b = soup.point(l.b);
    for_each_line(*second, [&](Line m) {
      for (uint32_t c : {m.a, m.b})
        if (!proven && !kernel::collinear(a, b, soup.point(c))) proven = line_with({a, b, soup.point(c)});
    });
  });
  return proven;
}

}  // namespace csgeval::arrangement
