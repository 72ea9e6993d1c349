#include "engine/arrangement/soup.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "engine/arrangement/radix_sort.hpp"
#include "engine/mesh/block_scan.hpp"
#include "engine/mesh/fresh_pages.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

namespace {

// -0.0 and 0.0 are the same point.
Vec3 canonical(Vec3 p) { return {p.x + 0.0, p.y + 0.0, p.z + 0.0}; }

// The operand whose items (`base`: where each operand's start, then their total) hold item i.
uint32_t operand_at(const std::vector<size_t>& base, size_t i) {
  return uint32_t(std::upper_bound(base.begin(), base.end(), i) - base.begin() - 1);
}

// f(operand, index within it, index over all) for every item, side by side.
template <class F>
void for_each_in_operands(const std::vector<size_t>& base, F f) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, base.back(), kScanBlock), [&](const tbb::blocked_range<size_t>& r) {
    uint32_t op = operand_at(base, r.begin());
    for (size_t i = r.begin(); i < r.end(); ++i) {
      while (i >= base[op + 1]) ++op;
      f(op, i - base[op], i);
    }
  });
}

}  // namespace

Soup make_soup(std::span<const TriangleMesh> operands) {
  Soup soup;
  soup.operand_count = uint32_t(operands.size());
  // Millions of vertices and triangles: every pass runs side by side, in fixed blocks where it
  // numbers anything (block_scan.hpp), and the large arrays' pages are faulted in side by side
  // first (fresh_pages.hpp).
  std::vector<size_t> vertex_base(operands.size() + 1, 0), triangle_base(operands.size() + 1, 0);
  for (size_t op = 0; op < operands.size(); ++op) {
    vertex_base[op + 1] = vertex_base[op] + operands[op].vertices.size();
    triangle_base[op + 1] = triangle_base[op] + operands[op].triangles.size();
  }
  const size_t vertex_total = vertex_base.back(), triangle_total = triangle_base.back();
  // All vertices, sorted and made unique; remember where each operand's vertices went.
  std::vector<Vec3> all;
  resize_with_fresh_pages(all, vertex_total);
  for_each_in_operands(vertex_base, [&](uint32_t op, size_t local, size_t i) {
    all[i] = canonical(operands[op].vertices[local]);
  });
  // Lexicographic order: a radix sort on x (its bits mapped to an unsigned order), then each
  // run of equal x by (y, z).
  std::vector<std::pair<uint64_t, uint32_t>> keyed;
  resize_with_fresh_pages(keyed, all.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, all.size(), kScanBlock), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) {
      const uint64_t bits = std::bit_cast<uint64_t>(all[i].x);
      keyed[i] = {bits >> 63 ? ~bits : bits | (1ull << 63), uint32_t(i)};
    }
  });
  radix_sort_by_key(keyed);
  const size_t n = keyed.size();
  std::vector<uint32_t> order;
  resize_with_fresh_pages(order, n);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, kScanBlock), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) order[i] = keyed[i].second;
  });
  // Each block sorts the runs that start in it (a run starting before it is its owner's).
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, kScanBlock), [&](const tbb::blocked_range<size_t>& r) {
    size_t i = r.begin();
    while (i > 0 && i < r.end() && keyed[i].first == keyed[i - 1].first) ++i;
    while (i < r.end()) {
      size_t j = i + 1;
      while (j < n && keyed[j].first == keyed[i].first) ++j;
      if (j - i > 1)
        std::sort(order.begin() + i, order.begin() + j, [&](uint32_t a, uint32_t b) { return all[a] < all[b]; });
      i = j;
    }
  });
  std::vector<char> first(n);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, kScanBlock), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) first[i] = i == 0 || all[order[i]] != all[order[i - 1]];
  });
  std::vector<uint32_t> global(n);
  const FlagRanks distinct(first);
  resize_with_fresh_pages(soup.vertices, distinct.total());
  distinct.visit([&](size_t begin, size_t end, size_t rank) {
    for (size_t i = begin; i < end; ++i) {
      if (first[i]) soup.vertices[rank++] = all[order[i]];
      global[order[i]] = uint32_t(rank - 1);
    }
  });
  // The triangles that keep three distinct, non-collinear corners.
  std::vector<char> kept(triangle_total);
  const auto corners = [&](uint32_t op, size_t local) {
    const Triangle& t = operands[op].triangles[local];
    const size_t base = vertex_base[op];
    return std::array<uint32_t, 3>{global[base + t[0]], global[base + t[1]], global[base + t[2]]};
  };
  for_each_in_operands(triangle_base, [&](uint32_t op, size_t local, size_t i) {
    const std::array<uint32_t, 3> v = corners(op, local);
    kept[i] = v[0] != v[1] && v[1] != v[2] && v[2] != v[0] &&
              !kernel::collinear(soup.vertices[v[0]], soup.vertices[v[1]], soup.vertices[v[2]]);
  });
  const FlagRanks kept_ranks(kept);
  resize_with_fresh_pages(soup.triangles, kept_ranks.total());
  kept_ranks.visit([&](size_t begin, size_t end, size_t rank) {
    uint32_t op = operand_at(triangle_base, begin);
    for (size_t i = begin; i < end; ++i) {
      while (i >= triangle_base[op + 1]) ++op;
      if (kept[i]) soup.triangles[rank++] = {corners(op, i - triangle_base[op]), op, uint32_t(i - triangle_base[op])};
    }
  });
  return soup;
}

}  // namespace csgeval::arrangement
