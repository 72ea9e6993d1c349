#include "engine/arrangement/corefine.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <unordered_map>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/corefine_parts.hpp"
#include "engine/arrangement/pair_filter.hpp"
#include "engine/arrangement/triangle_box.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

// Candidate pairs: one box tree per operand; operands whose bounds meet are traversed against
// each other, and each operand against itself unless it is known clean.
PairList candidate_pairs(const Soup& soup, const std::vector<bool>& clean_operands) {
  std::vector<Box3> boxes = triangle_boxes(soup);
  auto clean = [&](uint32_t op) { return op < clean_operands.size() && clean_operands[op]; };
  // Each operand's bounds; a clean operand's tree needs only its boxes that meet another's.
  std::vector<Box3> operand_bounds(soup.operand_count, Box3{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}});
  for (uint32_t t = 0; t < soup.triangles.size(); ++t) {
    Box3& b = operand_bounds[soup.triangles[t].operand];
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], boxes[t].lo[k]);
      b.hi[k] = std::max(b.hi[k], boxes[t].hi[k]);
    }
  }
  const PairList operand_pairs = intersecting_pairs(operand_bounds);  // operands whose bounds meet
  std::vector<std::vector<uint32_t>> neighbours(soup.operand_count);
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
  std::vector<std::vector<uint32_t>> members(soup.operand_count);
  for (uint32_t t = 0; t < soup.triangles.size(); ++t)
    if (needed(t)) members[soup.triangles[t].operand].push_back(t);
  std::vector<BoxTree> trees;
  std::vector<uint32_t> tree_of(soup.operand_count, ~0u);
  std::vector<std::pair<uint32_t, uint32_t>> tasks;  // (i, i): self; (i, j): i against j
  for (uint32_t op = 0; op < members.size(); ++op) {
    if (members[op].empty()) continue;
    std::vector<Box3> b;
    b.reserve(members[op].size());
    for (uint32_t t : members[op]) b.push_back(boxes[t]);
    tree_of[op] = uint32_t(trees.size());
    if (!clean(op)) tasks.push_back({tree_of[op], tree_of[op]});
    trees.emplace_back(b, members[op]);
  }
  // Trees of operands whose bounds meet (a traversal stops at once when the trees' do not).
  for (auto [i, j] : operand_pairs)
    if (tree_of[i] != ~0u && tree_of[j] != ~0u) tasks.push_back({tree_of[i], tree_of[j]});
  tbb::enumerable_thread_specific<PairList> lists;
  tbb::parallel_for(size_t(0), tasks.size(), [&](size_t k) {
    auto [i, j] = tasks[k];
    PairList& list = lists.local();
    const size_t first = list.size();
    if (i == j)
      trees[i].self_pairs(list);
    else
      trees[i].pairs_with(trees[j], list);
    list.erase(std::remove_if(list.begin() + first, list.end(),
                              [&](const std::pair<uint32_t, uint32_t>& p) { return certainly_apart(soup, p.first, p.second); }),
               list.end());
  });
  PairList all;
  for (PairList& l : lists) all.insert(all.end(), l.begin(), l.end());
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
  std::vector<PointKey> keys;  // scratch, reused across pairs (no allocation per pair)
  for (size_t i = 0; i < pairs.size(); ++i) {
    const TriangleIntersection& r = hits[i];
    if (r.points.empty()) continue;
    auto [t, u] = pairs[i];
    // Within a group, every triangle's edges are constraints and their crossings are created
    // by the triangulation: the pair's own points and segments would repeat them.
    if (r.coplanar && plan.same_group(t, u)) {
      ++intersecting;
      continue;
    }
    keys.clear();
    for (const IntersectionPoint& ip : r.points) keys.push_back(detail::key_of(soup, t, u, ip, r.coplanar));
    intersecting += plan.add_pair(t, u, r, keys);
  }
  std::vector<RemeshOutput> outputs(plan.inputs().size());
  tbb::parallel_for(size_t(0), outputs.size(), [&](size_t i) { outputs[i] = remesh(soup, plan.inputs()[i]); });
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
