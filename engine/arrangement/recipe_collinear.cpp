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

bool corner_of(const Soup& soup, uint32_t v, uint32_t triangle) {
  const auto& c = soup.triangles[triangle].v;
  return c[0] == v || c[1] == v || c[2] == v;
}

// The point lies in the plane of soup triangle u by construction.
bool on_plane(const Soup& soup, const PointKey& k, uint32_t u) {
  switch (k.kind) {
    case PointKind::Vertex:
      return corner_of(soup, k.id[0], u);
    case PointKind::EdgePlane:
      return k.id[2] == u || (corner_of(soup, k.id[0], u) && corner_of(soup, k.id[1], u));
    case PointKind::CoplanarEdges:
      return (corner_of(soup, k.id[0], u) && corner_of(soup, k.id[1], u)) ||
             (corner_of(soup, k.id[2], u) && corner_of(soup, k.id[3], u));
    case PointKind::ThreePlanes:
      return k.id[0] == u || k.id[1] == u || k.id[2] == u;
  }
  return false;
}

bool coplanar_triangles(const Soup& soup, uint32_t t, uint32_t u) {
  Vec3 a = soup.corner(t, 0), b = soup.corner(t, 1), c = soup.corner(t, 2);
  for (int k = 0; k < 3; ++k)
    if (kernel::orient3d(a, b, c, soup.corner(u, k)) != kernel::Sign::Zero) return false;
  return true;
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
  // The line where another triangle's plane meets `plane`: every point of `plane` that is on
  // that plane too, unless the two planes are one.
  for (const PointKey* k : keys)
    for_each_plane(*k, [&](uint32_t u) {
      if (proven || u == plane) return;
      if (on_plane(soup, p, u) && on_plane(soup, q, u) && on_plane(soup, r, u) && !coplanar_triangles(soup, plane, u))
        proven = true;
    });
  return proven;
}

}  // namespace csgeval::arrangement
