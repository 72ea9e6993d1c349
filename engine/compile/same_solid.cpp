#include "engine/compile/same_solid.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <map>
#include <numeric>

#include <tbb/parallel_for.h>

#include "engine/mesh/edge_buckets.hpp"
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
  // The triangles that have an area, numbered so; the others are kept as they are.
  std::vector<Triangle> solid;
  std::vector<uint32_t> source;  // each one's triangle in m
  for (uint32_t t = 0; t < m.triangles.size(); ++t) {
    const Triangle& tri = m.triangles[t];
    const Triangle n{number[tri[0]], number[tri[1]], number[tri[2]]};
    if (kernel::collinear(m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]])) {
      const int r = int(std::min_element(n.begin(), n.end()) - n.begin());
      f.flat.push_back({n[r], n[(r + 1) % 3], n[(r + 2) % 3]});
      continue;
    }
    solid.push_back(n);
    source.push_back(t);
  }
  std::sort(f.flat.begin(), f.flat.end());
  // Their edges as runs (edge_buckets.hpp). Regions: across manifold edges whose two triangles
  // are coplanar (the second's corner off the edge in the first's plane).
  const EdgeBuckets edges(solid, uint32_t(f.points.size()));
  const auto smaller_vertex = [&](uint32_t entry) {
    return uint32_t(std::upper_bound(edges.start.begin(), edges.start.end(), entry) - edges.start.begin() - 1);
  };
  const auto corner = [&](uint32_t s, int k) { return m.vertices[m.triangles[source[s]][k]]; };
  UnionFind regions(uint32_t(solid.size()));
  edges.for_each_edge([&](uint32_t first, uint32_t last) {
    if (last - first != 2) return;
    const EdgeBuckets::Entry &x = edges.entries[first], &y = edges.entries[first + 1];
    if (x.forward == y.forward) return;
    const uint32_t lo = smaller_vertex(first), hi = x.other;
    int off = 0;
    while (solid[y.triangle][off] == lo || solid[y.triangle][off] == hi) ++off;
    if (kernel::orient3d(corner(x.triangle, 0), corner(x.triangle, 1), corner(x.triangle, 2), corner(y.triangle, off)) ==
        kernel::Sign::Zero)
      regions.unite(x.triangle, y.triangle);
  });
  // Each region's boundary: each edge with its net count in the region.
  std::vector<std::vector<Edge>> boundary(solid.size());
  std::vector<std::pair<uint32_t, int>> net;  // (region, count) at one edge
  edges.for_each_edge([&](uint32_t first, uint32_t last) {
    net.clear();
    for (uint32_t i = first; i < last; ++i) {
      const uint32_t region = regions.find(edges.entries[i].triangle);
      auto it = std::find_if(net.begin(), net.end(), [&](const auto& e) { return e.first == region; });
      if (it == net.end()) it = net.insert(net.end(), {region, 0});
      it->second += edges.entries[i].forward ? 1 : -1;
    }
    const uint32_t lo = smaller_vertex(first), hi = edges.entries[first].other;
    for (const auto& [region, count] : net)
      for (int c = 0; c < std::abs(count); ++c) boundary[region].push_back(count > 0 ? Edge{lo, hi} : Edge{hi, lo});
  });
  for (std::vector<Edge>& b : boundary)
    if (!b.empty()) {
      std::sort(b.begin(), b.end());
      f.regions.push_back(std::move(b));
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
