#include "engine/arrangement/corefine.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <numeric>
#include <optional>
#include <set>
#include <span>
#include <unordered_map>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/corefine_parts.hpp"
#include "engine/arrangement/pair_filter.hpp"
#include "engine/arrangement/triangle_box.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

// Candidate pairs: one box tree per operand; operands whose bounds meet are traversed against
// each other, and each operand against itself unless it is known clean. Built and traversed side
// by side, a large tree's traversal split again (a model may be one operand of a million
// triangles); the pairs are sorted at the end, so nothing depends on the split.
PairList candidate_pairs(const Soup& soup, const std::vector<bool>& clean_operands) {
  const std::vector<Box3> boxes = triangle_boxes(soup);
  const uint32_t n = uint32_t(soup.triangles.size()), ops = soup.operand_count;
  auto clean = [&](uint32_t op) { return op < clean_operands.size() && clean_operands[op]; };
  // Each operand's triangles, in soup order (counted, then placed).
  std::vector<uint32_t> first(ops + 1, 0);
  for (uint32_t t = 0; t < n; ++t) ++first[soup.triangles[t].operand + 1];
  for (uint32_t op = 0; op < ops; ++op) first[op + 1] += first[op];
  std::vector<uint32_t> by_operand(n);
  {
    std::vector<uint32_t> fill(first.begin(), first.end() - 1);
    for (uint32_t t = 0; t < n; ++t) by_operand[fill[soup.triangles[t].operand]++] = t;
  }
  const auto triangles_of = [&](uint32_t op) {
    return std::span<const uint32_t>(by_operand.data() + first[op], first[op + 1] - first[op]);
  };
  // Each operand's bounds; a clean operand's tree needs only its boxes that meet another's.
  std::vector<Box3> operand_bounds(ops, Box3{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}});
  tbb::parallel_for(uint32_t(0), ops, [&](uint32_t op) {
    for (uint32_t t : triangles_of(op)) operand_bounds[op] = box_union(operand_bounds[op], boxes[t]);
  });
  const PairList operand_pairs = intersecting_pairs(operand_bounds);  // operands whose bounds meet
  std::vector<std::vector<uint32_t>> neighbours(ops);
  for (auto [i, j] : operand_pairs) {
    neighbours[i].push_back(j);
    neighbours[j].push_back(i);
  }
  auto needed = [&](uint32_t t) {
    uint32_t op = soup.triangles[t].operand;
    if (!clean(op) || neighbours[op].size() > 8) return true;  // (many neighbours: not worth testing)
    for (uint32_t j : neighbours[op])
      if (boxes_intersect(boxes[t], operand_bounds[j])) return true;
    return false;
  };
  std::vector<std::optional<BoxTree>> trees(ops);
  tbb::parallel_for(uint32_t(0), ops, [&](uint32_t op) {
    std::vector<uint32_t> members;
    std::vector<Box3> b;
    for (uint32_t t : triangles_of(op))
      if (needed(t)) {
        members.push_back(t);
        b.push_back(boxes[t]);
      }
    if (!members.empty()) trees[op].emplace(b, members);
  });
  std::vector<std::pair<uint32_t, uint32_t>> tasks;  // (i, i): self; (i, j): i against j
  for (uint32_t op = 0; op < ops; ++op)
    if (trees[op] && !clean(op)) tasks.push_back({op, op});
  // Trees of operands whose bounds meet (a traversal stops at once when the trees' do not).
  for (auto [i, j] : operand_pairs)
    if (trees[i] && trees[j]) tasks.push_back({i, j});
  constexpr size_t kLargeTree = size_t(1) << 15;  // its traversal and sieve split again
  std::vector<PairList> lists(tasks.size());
  tbb::parallel_for(size_t(0), tasks.size(), [&](size_t k) {
    const auto [i, j] = tasks[k];
    const BoxTree &a = *trees[i], &b = *trees[j];
    PairList& list = lists[k];
    if (first[i + 1] - first[i] < kLargeTree) {
      if (i == j)
        a.self_pairs(list);
      else
        a.pairs_with(b, list);
    } else {
      list = i == j ? a.parallel_self_pairs() : a.parallel_pairs_with(b);
    }
    list = sieve_pairs(soup, std::move(list));
  });
  PairList all;
  for (PairList& l : lists) {
    all.insert(all.end(), l.begin(), l.end());
    PairList().swap(l);
  }
  tbb::parallel_sort(all.begin(), all.end());
  return all;
}

Corefinement corefine(const Soup& soup, const std::vector<bool>& clean_operands, const PairList* given,
                      const std::vector<char>* dropped) {
  const PairList pairs = given ? *given : candidate_pairs(soup, clean_operands);
  const std::vector<TriangleIntersection> hits = detail::intersect_pairs(soup, pairs);
  const uint32_t n = uint32_t(soup.triangles.size());
  detail::RemeshPlan plan(soup, n, pairs, hits);
  size_t intersecting = 0;
  // Each pair's contribution is found side by side, a chunk of pairs at a time (bounded
  // memory), then added to the plan in pair order (the inputs come out as a serial pass makes
  // them).
  constexpr size_t kChunk = size_t(1) << 16;
  std::vector<detail::RemeshPlan::Contribution> found(std::min(kChunk, pairs.size()));
  tbb::enumerable_thread_specific<std::vector<PointKey>> local_keys;  // (no allocation per pair)
  for (size_t chunk = 0; chunk < pairs.size(); chunk += kChunk) {
    const size_t end = std::min(pairs.size(), chunk + kChunk);
    tbb::parallel_for(tbb::blocked_range<size_t>(chunk, end, 256), [&](const tbb::blocked_range<size_t>& range) {
      std::vector<PointKey>& keys = local_keys.local();
      for (size_t i = range.begin(); i < range.end(); ++i) {
        const TriangleIntersection& r = hits[i];
        const auto [t, u] = pairs[i];
        if (r.points.empty() || (r.coplanar && plan.same_group(t, u))) continue;
        keys.clear();
        for (const IntersectionPoint& ip : r.points) keys.push_back(detail::key_of(soup, t, u, ip, r.coplanar));
        plan.contribution(t, u, r, keys, found[i - chunk]);
      }
    });
    for (size_t i = chunk; i < end; ++i) {
      const TriangleIntersection& r = hits[i];
      if (r.points.empty()) continue;
      auto [t, u] = pairs[i];
      // Within a group, every triangle's edges are constraints and their crossings are created
      // by the triangulation: the pair's own points and segments would repeat them.
      if (r.coplanar && plan.same_group(t, u)) {
        ++intersecting;
        continue;
      }
      intersecting += plan.add(t, u, found[i - chunk]);
    }
  }
  const std::vector<RemeshOutput> outputs = remesh_all(soup, plan.inputs());
  Corefinement result =
      detail::assemble(soup, n, plan, outputs, [&](uint32_t t) { return !dropped || !(*dropped)[t]; });
  result.stats.candidate_pairs = pairs.size();
  result.stats.intersecting_pairs = intersecting;
  for (const RemeshInput& in : plan.inputs()) {
    result.stats.remeshed_triangles += in.triangles.size();
    result.stats.coplanar_groups += in.triangles.size() > 1;
  }
  return result;
}

}  // namespace csgeval::arrangement
