#include "engine/compile/same_solid.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <map>
#include <numeric>

#include <tbb/parallel_for.h>

#include "engine/mesh/union_find.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::compile {

namespace {

using Coordinates = std::array<uint64_t, 3>;  // a point's coordinates, bit for bit
using Edge = std::array<uint32_t, 2>;         // directed, between canonical vertex numbers

uint64_t bits(double x) { return std::bit_cast<uint64_t>(x); }

// What the solid of a closed mesh depends on, written so that two triangulations of the same
// faces give the same form. A mesh bounds the solid its 2-chain (the triangles with their
// orientations) gives winding numbers to. Its triangles fall into planar regions: triangles
// joined across an edge where the neighbour's third corner is exactly in the plane (exact
// orient3d; triangles with collinear corners join nothing). The chain of a planar region is
// determined by its boundary (two chains in a plane with the same boundary differ by a chain
// without boundary, which is zero), and a nonzero region's boundary is not collinear, so it
// fixes the plane too. So the points, each region's boundary (interior edges cancelled, the
// rest with their multiplicity) and the degenerate triangles as they are determine the chain:
// equal forms are the same solid, whatever the diagonals of the faces (a square turned by 180
// degrees splits its side faces the other way).
struct SolidForm {
  std::vector<Coordinates> points;            // sorted, distinct: vertex numbers below index it
  std::vector<std::array<uint32_t, 3>> flat;  // triangles with collinear corners, canonical
  std::vector<std::vector<Edge>> regions;     // each sorted; sorted; empty boundaries left out
  bool operator==(const SolidForm&) const = default;
};

SolidForm form_of(const TriangleMesh& m) {
  SolidForm f;
  // Vertices numbered by their coordinates (equal coordinates, one number).
  std::vector<uint32_t> order(m.vertices.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto coordinates = [&](uint32_t v) {
    return Coordinates{bits(m.vertices[v].x), bits(m.vertices[v].y), bits(m.vertices[v].z)};
  };
  std::vector<char> used(m.vertices.size(), 0);
  for (const Triangle& t : m.triangles)
    for (uint32_t v : t) used[v] = 1;
  std::erase_if(order, [&](uint32_t v) { return !used[v]; });
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return coordinates(a) < coordinates(b); });
  std::vector<uint32_t> number(m.vertices.size(), 0);
  for (uint32_t v : order) {
    if (f.points.empty() || f.points.back() != coordinates(v)) f.points.push_back(coordinates(v));
    number[v] = uint32_t(f.points.size() - 1);
  }
  // Half-edges of the triangles that have an area, grouped by undirected edge.
  struct HalfEdge {
    uint32_t lo, hi, triangle;
    int8_t sign;  // +1: runs lo -> hi
    uint8_t corner;  // the triangle's corner opposite it
  };
  std::vector<HalfEdge> half;
  half.reserve(3 * m.triangles.size());
  std::vector<uint32_t> solid_triangles;
  for (uint32_t t = 0; t < m.triangles.size(); ++t) {
    const Triangle& tri = m.triangles[t];
    const std::array<uint32_t, 3> n{number[tri[0]], number[tri[1]], number[tri[2]]};
    if (kernel::collinear(m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]])) {
      const int r = int(std::min_element(n.begin(), n.end()) - n.begin());
      f.flat.push_back({n[r], n[(r + 1) % 3], n[(r + 2) % 3]});
      continue;
    }
    for (uint8_t k = 0; k < 3; ++k) {
      const uint32_t a = n[k], b = n[(k + 1) % 3];
      half.push_back({std::min(a, b), std::max(a, b), t, int8_t(a < b ? 1 : -1), uint8_t((k + 2) % 3)});
    }
  }
  std::sort(f.flat.begin(), f.flat.end());
  const auto by_edge = [](const HalfEdge& x, const HalfEdge& y) {
    return std::tie(x.lo, x.hi, x.sign) < std::tie(y.lo, y.hi, y.sign);
  };
  std::sort(half.begin(), half.end(), by_edge);
  // Regions: across manifold edges whose two triangles are coplanar.
  UnionFind regions(uint32_t(m.triangles.size()));
  const auto corner = [&](const HalfEdge& h, int k) { return m.vertices[m.triangles[h.triangle][k]]; };
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    if (j - i == 2 && half[i].sign != half[i + 1].sign &&
        kernel::orient3d(corner(half[i], 0), corner(half[i], 1), corner(half[i], 2),
                         corner(half[i + 1], half[i + 1].corner)) == kernel::Sign::Zero)
      regions.unite(half[i].triangle, half[i + 1].triangle);
    i = j;
  }
  // Each region's boundary: the net count of each of its edges.
  std::vector<std::pair<uint32_t, HalfEdge>> owned;
  owned.reserve(half.size());
  for (const HalfEdge& h : half) owned.push_back({regions.find(h.triangle), h});
  std::sort(owned.begin(), owned.end(), [&](const auto& x, const auto& y) {
    return x.first != y.first ? x.first < y.first : by_edge(x.second, y.second);
  });
  for (size_t i = 0; i < owned.size();) {
    std::vector<Edge> boundary;
    size_t j = i;
    while (j < owned.size() && owned[j].first == owned[i].first) {
      size_t k = j;
      int net = 0;
      while (k < owned.size() && owned[k].first == owned[j].first && owned[k].second.lo == owned[j].second.lo &&
             owned[k].second.hi == owned[j].second.hi)
        net += owned[k++].second.sign;
      const HalfEdge& h = owned[j].second;
      for (int c = 0; c < std::abs(net); ++c) boundary.push_back(net > 0 ? Edge{h.lo, h.hi} : Edge{h.hi, h.lo});
      j = k;
    }
    if (!boundary.empty()) {
      std::sort(boundary.begin(), boundary.end());
      f.regions.push_back(std::move(boundary));
    }
    i = j;
  }
  std::sort(f.regions.begin(), f.regions.end());
  return f;
}

// What two leaves must share to be compared at all: cheap, and different for nearly every pair
// of different leaves (triangle count and bounding box, bit for bit).
struct Key {
  size_t triangles = 0;
  std::array<uint64_t, 6> box{};
  auto operator<=>(const Key&) const = default;
};

Key key_of(const TriangleMesh& m) {
  Key k;
  k.triangles = m.triangles.size();
  // Only the corners the triangles use: unused vertices are not part of the solid.
  Vec3 lo = m.vertices[m.triangles[0][0]], hi = lo;
  for (const Triangle& t : m.triangles)
    for (uint32_t v : t) {
      const Vec3& p = m.vertices[v];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  k.box = {bits(lo.x), bits(lo.y), bits(lo.z), bits(hi.x), bits(hi.y), bits(hi.z)};
  return k;
}

// A nested result whose triangles each name where they come from (colored output): its copies
// may differ in that, so it is not merged with them.
bool has_triangle_provenance(const Compiled& c, uint32_t l) {
  return l < c.triangle_provenance.size() && !c.triangle_provenance[l].empty();
}

}  // namespace

std::vector<uint32_t> same_solid_leaves(const Compiled& compiled) {
  const size_t n = compiled.meshes.size();
  std::vector<uint32_t> same(n);
  std::iota(same.begin(), same.end(), 0u);
  std::map<Key, std::vector<uint32_t>> groups;
  for (uint32_t l = 0; l < n; ++l)
    if (!compiled.meshes[l].empty() && !has_triangle_provenance(compiled, l))
      groups[key_of(compiled.meshes[l])].push_back(l);
  // Each group on its own (side by side): a leaf's form is compared with the forms of the
  // solids met so far in its group and kept only when it is a new one, so that many copies of a
  // large leaf cost one form in memory, not one each.
  std::vector<const std::vector<uint32_t>*> shared;
  for (const auto& [key, leaves] : groups)
    if (leaves.size() > 1) shared.push_back(&leaves);
  tbb::parallel_for(size_t(0), shared.size(), [&](size_t g) {
    std::vector<std::pair<uint32_t, SolidForm>> solids;
    for (uint32_t b : *shared[g]) {
      SolidForm f = form_of(compiled.meshes[b]);
      bool found = false;
      for (const auto& [a, form] : solids)
        if (compiled.provenance[a].color == compiled.provenance[b].color && form == f) {
          same[b] = a;
          found = true;
          break;
        }
      if (!found) solids.emplace_back(b, std::move(f));
    }
  });
  return same;
}

}  // namespace csgeval::compile
