#include "engine/arrangement/box_intersection.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace csgeval::arrangement {

namespace {

struct Tree {
  std::span<const Box3> boxes;
  std::vector<uint32_t> order;  // leaf slots -> box index
  std::vector<Box3> nodes;      // node n covers slots [b, e); children 2n, 2n+1

  static Box3 merge(const Box3& a, const Box3& b) {
    Box3 r;
    for (int k = 0; k < 3; ++k) {
      r.lo[k] = std::min(a.lo[k], b.lo[k]);
      r.hi[k] = std::max(a.hi[k], b.hi[k]);
    }
    return r;
  }

  // Spatial median split on the longest axis of the slots' centres.
  void sort(size_t b, size_t e) {
    if (e - b <= 1) return;
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = b; i < e; ++i)
      for (int k = 0; k < 3; ++k) {
        double c = boxes[order[i]].lo[k] + boxes[order[i]].hi[k];
        lo[k] = std::min(lo[k], c);
        hi[k] = std::max(hi[k], c);
      }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
    size_t m = b + (e - b) / 2;
    std::nth_element(order.begin() + b, order.begin() + m, order.begin() + e, [&](uint32_t x, uint32_t y) {
      double cx = boxes[x].lo[axis] + boxes[x].hi[axis], cy = boxes[y].lo[axis] + boxes[y].hi[axis];
      return cx < cy || (cx == cy && x < y);
    });
    sort(b, m);
    sort(m, e);
  }

  void build(size_t n, size_t b, size_t e) {
    if (e - b == 1) {
      nodes[n] = boxes[order[b]];
      return;
    }
    size_t m = b + (e - b) / 2;
    build(2 * n, b, m);
    build(2 * n + 1, m, e);
    nodes[n] = merge(nodes[2 * n], nodes[2 * n + 1]);
  }
};

using PairList = std::vector<std::pair<uint32_t, uint32_t>>;

// All intersecting leaf pairs between subtree (n1, [b1, e1)) and subtree (n2, [b2, e2)),
// visiting each unordered pair once (Lévy's traversal).
void traverse(const Tree& t, size_t n1, size_t b1, size_t e1, size_t n2, size_t b2, size_t e2, PairList& out) {
  if (e2 <= b1) return;
  if (!boxes_intersect(t.nodes[n1], t.nodes[n2])) return;
  size_t c1 = e1 - b1, c2 = e2 - b2;
  if (c1 == 1 && c2 == 1) {
    if (b1 != b2) {
      uint32_t i = t.order[b1], j = t.order[b2];
      out.push_back({std::min(i, j), std::max(i, j)});
    }
    return;
  }
  if (c2 > c1) {
    size_t m2 = b2 + c2 / 2;
    traverse(t, n1, b1, e1, 2 * n2, b2, m2, out);
    traverse(t, n1, b1, e1, 2 * n2 + 1, m2, e2, out);
  } else {
    size_t m1 = b1 + c1 / 2;
    traverse(t, 2 * n1, b1, m1, n2, b2, e2, out);
    traverse(t, 2 * n1 + 1, m1, e1, n2, b2, e2, out);
  }
}

// The same traversal, split into parallel tasks while the subtrees are large.
void traverse_parallel(const Tree& t, size_t n1, size_t b1, size_t e1, size_t n2, size_t b2, size_t e2,
                       tbb::enumerable_thread_specific<PairList>& outs, tbb::task_group& tasks) {
  if (e2 <= b1 || !boxes_intersect(t.nodes[n1], t.nodes[n2])) return;
  size_t c1 = e1 - b1, c2 = e2 - b2;
  if (c1 + c2 < 4096) {
    tasks.run([&t, &outs, n1, b1, e1, n2, b2, e2] { traverse(t, n1, b1, e1, n2, b2, e2, outs.local()); });
    return;
  }
  if (c2 > c1) {
    size_t m2 = b2 + c2 / 2;
    traverse_parallel(t, n1, b1, e1, 2 * n2, b2, m2, outs, tasks);
    traverse_parallel(t, n1, b1, e1, 2 * n2 + 1, m2, e2, outs, tasks);
  } else {
    size_t m1 = b1 + c1 / 2;
    traverse_parallel(t, 2 * n1, b1, m1, n2, b2, e2, outs, tasks);
    traverse_parallel(t, 2 * n1 + 1, m1, e1, n2, b2, e2, outs, tasks);
  }
}

}  // namespace

std::vector<std::pair<uint32_t, uint32_t>> intersecting_pairs(std::span<const Box3> boxes) {
  if (boxes.size() < 2) return {};
  Tree tree;
  tree.boxes = boxes;
  tree.order.resize(boxes.size());
  std::iota(tree.order.begin(), tree.order.end(), 0u);
  tree.sort(0, boxes.size());
  size_t leaves = 1;
  while (leaves < boxes.size()) leaves *= 2;
  tree.nodes.resize(2 * leaves);
  tree.build(1, 0, boxes.size());

  tbb::enumerable_thread_specific<PairList> outs;
  tbb::task_group tasks;
  traverse_parallel(tree, 1, 0, boxes.size(), 1, 0, boxes.size(), outs, tasks);
  tasks.wait();
  PairList all;
  for (PairList& p : outs) all.insert(all.end(), p.begin(), p.end());
  tbb::parallel_sort(all.begin(), all.end());
  return all;
}

}  // namespace csgeval::arrangement
