#include "engine/arrangement/box_intersection.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/arrangement/morton.hpp"
#include "engine/arrangement/radix_sort.hpp"

namespace csgeval::arrangement {

namespace {

void report(uint32_t i, uint32_t j, PairList& out) { out.push_back({std::min(i, j), std::max(i, j)}); }

}  // namespace

// Slots in Morton (Z-curve) order of the box centres (a radix sort of 64-bit keys), then an
// implicit balanced tree over that order whose leaves hold up to kLeaf consecutive slots
// (Lévy 2.1.1 uses a median split; the curve is as coherent and much cheaper to compute).
// Every pass runs side by side; none depends on how the work was split.
BoxTree::BoxTree(std::span<const Box3> boxes, std::span<const uint32_t> ids) {
  if (boxes.empty()) return;
  const auto centre = [&](size_t i, int k) { return 0.5 * (boxes[i].lo[k] + boxes[i].hi[k]); };
  const Box3 centres = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, boxes.size(), kSplitSlots), Box3{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}},
      [&](const tbb::blocked_range<size_t>& r, Box3 acc) {
        for (size_t i = r.begin(); i < r.end(); ++i)
          for (int k = 0; k < 3; ++k) {
            acc.lo[k] = std::min(acc.lo[k], centre(i, k));
            acc.hi[k] = std::max(acc.hi[k], centre(i, k));
          }
        return acc;
      },
      [](const Box3& a, const Box3& b) { return box_union(a, b); });
  // A grid of about 2^8 cells per box is as fine as the ordering needs, and fewer bits are
  // fewer radix passes (the sort's cost is its scattered writes).
  int bits = 4;
  while (bits < 21 && (size_t(1) << (3 * bits)) < (boxes.size() << 8)) ++bits;
  // (Millions of boxes: hundreds of megabytes of fresh pages, faulted in side by side first.)
  std::vector<std::pair<uint64_t, uint32_t>> keyed;
  resize_with_fresh_pages(keyed, boxes.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, boxes.size(), kSplitSlots), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) {
      uint64_t code = 0;
      for (int k = 0; k < 3; ++k)
        code |= spread_bits(quantize21(centre(i, k), centres.lo[k], centres.hi[k]) >> (21 - bits)) << k;
      keyed[i] = {code, uint32_t(i)};
    }
  });
  radix_sort_by_key(keyed);  // ties stay in index order
  resize_with_fresh_pages(boxes_, boxes.size());
  resize_with_fresh_pages(order_, boxes.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, keyed.size(), kSplitSlots), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) {
      boxes_[i] = boxes[keyed[i].second];
      order_[i] = ids[keyed[i].second];
    }
  });
  // Halving d times leaves ranges of at most kLeaf slots: node indices stay below 2^(d+1).
  size_t depth = 0;
  for (size_t m = boxes_.size(); m > kLeaf; m = (m + 1) / 2) ++depth;
  resize_with_fresh_pages(nodes_, size_t(2) << depth);
  build(1, 0, boxes_.size());
}

void BoxTree::ids_meeting(const Box3& box, std::vector<uint32_t>& out) const {
  if (!empty()) ids_meeting(box, 1, 0, boxes_.size(), out);
}

void BoxTree::ids_meeting(const Box3& box, size_t n, size_t b, size_t e, std::vector<uint32_t>& out) const {
  if (!boxes_intersect(nodes_[n], box)) return;
  if (is_leaf(b, e)) {
    for (size_t i = b; i < e; ++i)
      if (boxes_intersect(boxes_[i], box)) out.push_back(order_[i]);
    return;
  }
  const size_t m = b + (e - b) / 2;
  ids_meeting(box, 2 * n, b, m, out);
  ids_meeting(box, 2 * n + 1, m, e, out);
}

bool BoxTree::meets_any(const Box3& box, size_t n, size_t b, size_t e) const {
  if (!boxes_intersect(nodes_[n], box)) return false;
  if (is_leaf(b, e)) {
    for (size_t i = b; i < e; ++i)
      if (boxes_intersect(boxes_[i], box)) return true;
    return false;
  }
  const size_t m = b + (e - b) / 2;
  return meets_any(box, 2 * n, b, m) || meets_any(box, 2 * n + 1, m, e);
}

void BoxTree::build(size_t n, size_t b, size_t e) {
  if (is_leaf(b, e)) {
    Box3 box = boxes_[b];
    for (size_t i = b + 1; i < e; ++i) box = box_union(box, boxes_[i]);
    nodes_[n] = box;
    return;
  }
  size_t m = b + (e - b) / 2;
  if (e - b > kSplitSlots)
    tbb::parallel_invoke([&] { build(2 * n, b, m); }, [&] { build(2 * n + 1, m, e); });
  else {
    build(2 * n, b, m);
    build(2 * n + 1, m, e);
  }
  nodes_[n] = box_union(nodes_[2 * n], nodes_[2 * n + 1]);
}

// Lévy's traversal: visit each unordered pair of slots once (a range entirely before the
// other is the mirror of a pair already visited).
void BoxTree::traverse_self(size_t n1, size_t b1, size_t e1, size_t n2, size_t b2, size_t e2, PairList& out) const {
  if (e2 <= b1) return;
  if (!boxes_intersect(nodes_[n1], nodes_[n2])) return;
  bool leaf1 = is_leaf(b1, e1), leaf2 = is_leaf(b2, e2);
  if (leaf1 && leaf2) {
    // The same leaf, or two disjoint ones with the second after the first.
    for (size_t i = b1; i < e1; ++i)
      for (size_t j = std::max(b2, i + 1); j < e2; ++j)
        if (boxes_intersect(boxes_[i], boxes_[j])) report(order_[i], order_[j], out);
    return;
  }
  if (leaf1 || (!leaf2 && e2 - b2 > e1 - b1)) {
    size_t m2 = b2 + (e2 - b2) / 2;
    traverse_self(n1, b1, e1, 2 * n2, b2, m2, out);
    traverse_self(n1, b1, e1, 2 * n2 + 1, m2, e2, out);
  } else {
    size_t m1 = b1 + (e1 - b1) / 2;
    traverse_self(2 * n1, b1, m1, n2, b2, e2, out);
    traverse_self(2 * n1 + 1, m1, e1, n2, b2, e2, out);
  }
}

void BoxTree::traverse_other(const BoxTree& o, size_t n1, size_t b1, size_t e1, size_t n2, size_t b2, size_t e2,
                             PairList& out, bool ordered) const {
  if (!boxes_intersect(nodes_[n1], o.nodes_[n2])) return;
  bool leaf1 = is_leaf(b1, e1), leaf2 = is_leaf(b2, e2);
  if (leaf1 && leaf2) {
    for (size_t i = b1; i < e1; ++i) {
      if (!boxes_intersect(boxes_[i], o.nodes_[n2])) continue;
      for (size_t j = b2; j < e2; ++j)
        if (boxes_intersect(boxes_[i], o.boxes_[j])) {
          if (ordered)
            out.push_back({order_[i], o.order_[j]});
          else
            report(order_[i], o.order_[j], out);
        }
    }
    return;
  }
  if (leaf1 || (!leaf2 && e2 - b2 > e1 - b1)) {
    size_t m2 = b2 + (e2 - b2) / 2;
    traverse_other(o, n1, b1, e1, 2 * n2, b2, m2, out, ordered);
    traverse_other(o, n1, b1, e1, 2 * n2 + 1, m2, e2, out, ordered);
  } else {
    size_t m1 = b1 + (e1 - b1) / 2;
    traverse_other(o, 2 * n1, b1, m1, n2, b2, e2, out, ordered);
    traverse_other(o, 2 * n1 + 1, m1, e1, n2, b2, e2, out, ordered);
  }
}

void BoxTree::self_pairs(PairList& out) const {
  if (order_.size() > 1) traverse_self(1, 0, order_.size(), 1, 0, order_.size(), out);
}

void BoxTree::pairs_with(const BoxTree& other, PairList& out, bool ordered) const {
  if (!empty() && !other.empty()) traverse_other(other, 1, 0, order_.size(), 1, 0, other.order_.size(), out, ordered);
}

PairList BoxTree::parallel_self_pairs() const {
  if (order_.size() < 2) return {};
  // The self traversal's own splits, taken until both ranges hold about a 64th of the slots:
  // every pair lies in exactly one of the node pairs left.
  struct Task {
    size_t n1, b1, e1, n2, b2, e2;
  };
  const size_t all = order_.size(), small = std::max<size_t>(all / 64, kLeaf);
  std::vector<Task> tasks, next{{1, 0, all, 1, 0, all}};
  while (!next.empty()) {
    const Task s = next.back();
    next.pop_back();
    if (s.e2 <= s.b1 || !boxes_intersect(nodes_[s.n1], nodes_[s.n2])) continue;
    const bool leaf1 = is_leaf(s.b1, s.e1), leaf2 = is_leaf(s.b2, s.e2);
    if ((leaf1 && leaf2) || std::max(s.e1 - s.b1, s.e2 - s.b2) <= small) {
      tasks.push_back(s);
    } else if (leaf1 || (!leaf2 && s.e2 - s.b2 > s.e1 - s.b1)) {
      const size_t m2 = s.b2 + (s.e2 - s.b2) / 2;
      next.push_back({s.n1, s.b1, s.e1, 2 * s.n2, s.b2, m2});
      next.push_back({s.n1, s.b1, s.e1, 2 * s.n2 + 1, m2, s.e2});
    } else {
      const size_t m1 = s.b1 + (s.e1 - s.b1) / 2;
      next.push_back({2 * s.n1, s.b1, m1, s.n2, s.b2, s.e2});
      next.push_back({2 * s.n1 + 1, m1, s.e1, s.n2, s.b2, s.e2});
    }
  }
  std::vector<PairList> found(tasks.size());
  tbb::parallel_for(size_t(0), tasks.size(), [&](size_t i) {
    const Task& s = tasks[i];
    traverse_self(s.n1, s.b1, s.e1, s.n2, s.b2, s.e2, found[i]);
  });
  PairList out;
  for (const PairList& f : found) out.insert(out.end(), f.begin(), f.end());
  return out;
}

PairList BoxTree::parallel_pairs_with(const BoxTree& other, bool ordered) const {
  if (empty() || other.empty()) return {};
  // Subtrees of about a 64th of the slots each: every pair lies in exactly one of them.
  struct Subtree {
    size_t n, b, e;
  };
  std::vector<Subtree> tops, next{{1, 0, order_.size()}};
  const size_t small = std::max<size_t>(order_.size() / 64, kLeaf);
  while (!next.empty()) {
    Subtree s = next.back();
    next.pop_back();
    if (is_leaf(s.b, s.e) || s.e - s.b <= small) {
      tops.push_back(s);
      continue;
    }
    const size_t m = s.b + (s.e - s.b) / 2;
    next.push_back({2 * s.n, s.b, m});
    next.push_back({2 * s.n + 1, m, s.e});
  }
  std::vector<PairList> found(tops.size());
  tbb::parallel_for(size_t(0), tops.size(), [&](size_t i) {
    traverse_other(other, tops[i].n, tops[i].b, tops[i].e, 1, 0, other.order_.size(), found[i], ordered);
  });
  PairList all;
  for (const PairList& f : found) all.insert(all.end(), f.begin(), f.end());
  return all;
}

PairList intersecting_pairs(std::span<const Box3> boxes) {
  if (boxes.size() < 2) return {};
  std::vector<uint32_t> ids(boxes.size());
  std::iota(ids.begin(), ids.end(), 0u);
  PairList all = BoxTree(boxes, ids).parallel_self_pairs();
  tbb::parallel_sort(all.begin(), all.end());
  return all;
}

}  // namespace csgeval::arrangement
