#include "engine/arrangement/soup.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

#include "engine/arrangement/radix_sort.hpp"
#include "engine/mesh/fresh_pages.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

namespace {

// -0.0 and 0.0 are the same point.
Vec3 canonical(Vec3 p) { return {p.x + 0.0, p.y + 0.0, p.z + 0.0}; }

}  // namespace

Soup make_soup(std::span<const TriangleMesh> operands) {
  Soup soup;
  soup.operand_count = uint32_t(operands.size());
  // All vertices, sorted and made unique; remember where each operand's vertices went.
  // (Millions of vertices and triangles: the large arrays' pages are faulted in side by side
  // first, fresh_pages.hpp.)
  size_t vertex_total = 0, triangle_total = 0;
  for (const TriangleMesh& m : operands) {
    vertex_total += m.vertices.size();
    triangle_total += m.triangles.size();
  }
  std::vector<Vec3> all;
  all.reserve(vertex_total);
  fault_in_pages(all.data(), vertex_total * sizeof(Vec3));
  for (const TriangleMesh& m : operands)
    for (Vec3 p : m.vertices) all.push_back(canonical(p));
  // Lexicographic order: a radix sort on x (its bits mapped to an unsigned order), then each
  // run of equal x by (y, z).
  std::vector<std::pair<uint64_t, uint32_t>> keyed;
  resize_with_fresh_pages(keyed, all.size());
  for (uint32_t i = 0; i < all.size(); ++i) {
    uint64_t bits = std::bit_cast<uint64_t>(all[i].x);
    keyed[i] = {bits >> 63 ? ~bits : bits | (1ull << 63), i};
  }
  radix_sort_by_key(keyed);
  std::vector<uint32_t> order(all.size());
  for (size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  for (size_t i = 0; i < keyed.size();) {
    size_t j = i + 1;
    while (j < keyed.size() && keyed[j].first == keyed[i].first) ++j;
    if (j - i > 1)
      std::sort(order.begin() + i, order.begin() + j, [&](uint32_t a, uint32_t b) { return all[a] < all[b]; });
    i = j;
  }
  std::vector<uint32_t> global(all.size());
  for (size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || all[order[i]] != all[order[i - 1]]) soup.vertices.push_back(all[order[i]]);
    global[order[i]] = uint32_t(soup.vertices.size() - 1);
  }
  soup.triangles.reserve(triangle_total);
  fault_in_pages(soup.triangles.data(), triangle_total * sizeof(SoupTriangle));
  size_t base = 0;
  for (uint32_t op = 0; op < operands.size(); ++op) {
    const TriangleMesh& m = operands[op];
    for (uint32_t ti = 0; ti < m.triangles.size(); ++ti) {
      const Triangle& t = m.triangles[ti];
      std::array<uint32_t, 3> v{global[base + t[0]], global[base + t[1]], global[base + t[2]]};
      if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;
      if (kernel::collinear(soup.vertices[v[0]], soup.vertices[v[1]], soup.vertices[v[2]])) continue;
      soup.triangles.push_back({v, op, ti});
    }
    base += m.vertices.size();
  }
  return soup;
}

}  // namespace csgeval::arrangement
