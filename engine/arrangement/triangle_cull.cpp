#include "engine/arrangement/triangle_cull.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <mutex>
#include <numeric>

#include "engine/arrangement/face_points.hpp"
#include "engine/arrangement/point_box.hpp"
#include "engine/arrangement/segment_trace.hpp"
#include "engine/arrangement/triangle_box.hpp"
#include "engine/mesh/block_scan.hpp"
#include "engine/mesh/union_find.hpp"
#include "engine/mesh/vertex_bucket_sort.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {

// The start of a trace to point p (approximately) from outside box b: along +x, so that the
// segment's box is thin and meets few triangles; tilted a little more each attempt, so that a
// segment through an edge or a vertex is not met again.
Vec3 ray_start(const Box3& b, Vec3 p, int attempt) {
  double d = 1;
  for (int k = 0; k < 3; ++k) d = std::max(d, b.hi[k] - b.lo[k]);
  const double x = std::max(b.hi[0], p.x) + 0.5 * d + 1;
  const double tilt = attempt == 0 ? 0 : 1e-3 * attempt;
  return Vec3{x, p.y + tilt * 0.7 * (x - p.x), p.z + tilt * 0.3 * (x - p.x)};
}

// The edges of some soup triangles as (low vertex, high vertex, place in the list, side),
// sorted: the listed triangles around each edge.
struct EdgeRecord {
  uint32_t a, b, place, side;
  friend bool operator<(const EdgeRecord& x, const EdgeRecord& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.place < y.place;
  }
};

// Each listed triangle's three edges as ranges of `edges`.
struct EdgeRanges {
  std::vector<EdgeRecord> edges;
  std::vector<uint32_t> first;  // by 3 place + side: the edge's first record
  std::vector<uint32_t> end;    // by 3 place + side: one past its last
};

EdgeRanges edge_ranges(const Soup& soup, std::span<const uint32_t> list) {
  EdgeRanges r;
  const size_t m = list.size();
  r.edges.resize(m * 3);
  tbb::parallel_for(size_t(0), m, [&](size_t i) {
    const auto& v = soup.triangles[list[i]].v;
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t p = v[k], q = v[(k + 1) % 3];
      r.edges[i * 3 + k] = {std::min(p, q), std::max(p, q), uint32_t(i), k};
    }
  });
  tbb::parallel_sort(r.edges.begin(), r.edges.end());
  r.first.resize(m * 3);
  r.end.resize(m * 3);
  const auto same = [&](size_t i, size_t j) { return r.edges[i].a == r.edges[j].a && r.edges[i].b == r.edges[j].b; };
  tbb::parallel_for(size_t(0), r.edges.size(), [&](size_t e) {
    size_t lo = e, hi = e + 1;
    while (lo > 0 && same(lo - 1, e)) --lo;
    while (hi < r.edges.size() && same(hi, e)) ++hi;
    const size_t slot = size_t(r.edges[e].place) * 3 + r.edges[e].side;
    r.first[slot] = uint32_t(lo);
    r.end[slot] = uint32_t(hi);
  });
  return r;
}

constexpr int8_t kFree = 2;

// The formula's value with a few operands' flags set (1, or kFree: either) and every other 0:
// 0, 1 or kFree (a read-once formula not folded to a constant takes both values). Only the
// nodes above the operands set are evaluated again; the others keep their all-zero values.
class SparseFormula {
 public:
  struct Counts {
    int32_t c[3] = {0, 0, 0};  // children (but a difference's or complement's first) by value
    int8_t first = 0;          // a difference's or complement's first child's value
  };
  explicit SparseFormula(const BooleanFormula& f) : nodes_(f.nodes()) {
    using Op = BooleanFormula::Op;
    const size_t m = nodes_.size();
    parent_.assign(m, ~0u);
    first_child_.assign(m, 0);
    zero_.assign(m, 0);
    base_.assign(m, {});
    std::vector<uint32_t> stack;
    for (uint32_t i = 0; i < m; ++i) {
      const BooleanFormula::Node& nd = nodes_[i];
      if (nd.op == Op::kLeaf) {
        if (leaf_of_.size() <= nd.operand) leaf_of_.resize(nd.operand + 1, ~0u);
        leaf_of_[nd.operand] = i;
      } else if (nd.arity > 0) {
        const size_t first = stack.size() - nd.arity;
        first_child_[stack[first]] = 1;
        for (size_t k = first; k < stack.size(); ++k) {
          parent_[stack[k]] = i;
          add(base_[i], nd.op, first_child_[stack[k]] != 0, zero_[stack[k]], 1);
        }
        stack.resize(first);
      }
      zero_[i] = nd.op == Op::kLeaf ? 0 : value_of(nd.op, base_[i]);
      stack.push_back(i);
    }
  }

  struct Scratch {
    std::vector<Counts> counts;
    std::vector<int8_t> value;
    std::vector<char> touched;
    std::vector<uint32_t> list;
  };

  // `set`: (operand, 1 or kFree).
  int8_t value(std::span<const std::pair<uint32_t, int8_t>> set, Scratch& s) const {
    const size_t m = nodes_.size();
    if (s.touched.size() != m) {
      s.counts.assign(m, {});
      s.value.assign(m, 0);
      s.touched.assign(m, 0);
    }
    s.list.clear();
    for (auto [op, v] : set) {
      if (op >= leaf_of_.size() || leaf_of_[op] == ~0u) continue;
      const uint32_t leaf = leaf_of_[op];
      s.value[leaf] = v;
      for (uint32_t x = leaf; x != ~0u && !s.touched[x]; x = parent_[x]) {
        s.touched[x] = 1;
        s.list.push_back(x);
        if (x != leaf) s.counts[x] = base_[x];
      }
    }
    std::sort(s.list.begin(), s.list.end());  // postfix: children before their parents
    for (uint32_t x : s.list) {
      if (nodes_[x].op != BooleanFormula::Op::kLeaf) s.value[x] = value_of(nodes_[x].op, s.counts[x]);
      const uint32_t up = parent_[x];
      if (up != ~0u) {
        add(s.counts[up], nodes_[up].op, first_child_[x] != 0, zero_[x], -1);
        add(s.counts[up], nodes_[up].op, first_child_[x] != 0, s.value[x], 1);
      }
    }
    const uint32_t root = uint32_t(m - 1);
    const int8_t result = s.touched[root] ? s.value[root] : zero_[root];
    for (uint32_t x : s.list) {
      s.touched[x] = 0;
      s.value[x] = 0;
    }
    return result;
  }

 private:
  static void add(Counts& c, BooleanFormula::Op op, bool first, int8_t v, int32_t k) {
    using Op = BooleanFormula::Op;
    if (first && (op == Op::kDifference || op == Op::kComplement)) {
      if (k > 0) c.first = v;
      return;
    }
    c.c[v] += k;
  }
  static int8_t value_of(BooleanFormula::Op op, const Counts& c) {
    using Op = BooleanFormula::Op;
    switch (op) {
      case Op::kUnion: return c.c[1] > 0 ? 1 : c.c[kFree] > 0 ? kFree : 0;
      case Op::kIntersection: return c.c[0] > 0 ? 0 : c.c[kFree] > 0 ? kFree : 1;
      case Op::kDifference:
        return c.first == 0 || c.c[1] > 0 ? 0 : c.first == kFree || c.c[kFree] > 0 ? kFree : 1;
      case Op::kComplement: return c.first == kFree ? kFree : int8_t(1 - c.first);
      case Op::kTrue: return 1;
      default: return 0;
    }
  }

  std::vector<BooleanFormula::Node> nodes_;
  std::vector<uint32_t> parent_, leaf_of_;
  std::vector<char> first_child_;
  std::vector<int8_t> zero_;
  std::vector<Counts> base_;
};

struct Winding {
  uint32_t t, operand;
  int32_t w;
};

// A triangle's centroid as a trace's end: its box, and its exact coordinates when asked.
struct TraceEnd {
  kernel::IntervalPoint3 box;
  std::optional<kernel::ExactPoint3> exact;
  std::function<const kernel::ExactPoint3&()> exact_of;
};

}  // namespace

const BoxTree& TriangleCull::tree(const Soup& soup, uint32_t b) const {
  LazyTree& lazy = *trees[b];
  std::call_once(lazy.once, [&] {
    const uint32_t first = operand_first[b], count = operand_first[b + 1] - first;
    std::vector<Box3> boxes(count);
    std::vector<uint32_t> ids(count);
    for (uint32_t i = 0; i < count; ++i) {
      ids[i] = first + i;
      boxes[i] = triangle_box(soup, first + i);
    }
    lazy.tree.emplace(boxes, ids);
  });
  return *lazy.tree;
}

namespace {

// The other operands each triangle's candidate pairs reach (bucketed by triangle side by side,
// vertex_bucket_sort.hpp, then each triangle's few sorted and made unique).
void record_met_operands(const Soup& soup, const PairList& pairs, TriangleCull& cull) {
  const uint32_t n = uint32_t(soup.triangles.size());
  VertexBuckets<uint32_t> reach = bucket_by_vertex_parallel<uint32_t>(
      n, pairs.size(),
      [&](size_t first, size_t last, auto emit) {
        for (size_t i = first; i < last; ++i) {
          const auto [t, u] = pairs[i];
          const uint32_t a = soup.triangles[t].operand, b = soup.triangles[u].operand;
          if (a == b) continue;
          emit(t, b);
          emit(u, a);
        }
      },
      std::less<uint32_t>());
  std::vector<uint32_t> kept(n, 0);
  tbb::parallel_for(uint32_t(0), n, [&](uint32_t t) {
    const auto first = reach.items.begin() + reach.start[t], last = reach.items.begin() + reach.start[t + 1];
    kept[t] = uint32_t(std::unique(first, last) - first);
  });
  cull.meets_start.assign(n + 1, 0);
  for (uint32_t t = 0; t < n; ++t) cull.meets_start[t + 1] = cull.meets_start[t] + kept[t];
  cull.meets.resize(cull.meets_start[n]);
  tbb::parallel_for(uint32_t(0), n, [&](uint32_t t) {
    std::copy_n(reach.items.begin() + reach.start[t], kept[t], cull.meets.begin() + cull.meets_start[t]);
  });
}

// Dead: the formula is constant whatever the operands t meets (and its own) are.
void mark_dead(const Soup& soup, const BooleanFormula& formula, TriangleCull& cull) {
  const uint32_t n = uint32_t(soup.triangles.size());
  cull.dead.assign(n, 0);
  const SparseFormula sparse(formula);
  struct Scratch {
    SparseFormula::Scratch formula;
    std::vector<std::pair<uint32_t, int8_t>> set;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, n), [&](const tbb::blocked_range<uint32_t>& r) {
    Scratch& s = scratch.local();
    for (uint32_t t = r.begin(); t < r.end(); ++t) {
      if (!cull.known[t]) continue;
      s.set.clear();
      s.set.push_back({soup.triangles[t].operand, kFree});
      for (uint32_t b : cull.met_by(t)) s.set.push_back({b, kFree});
      for (const WindingVector::Entry& e : cull.winding_of(t)) s.set.push_back({e.first, 1});
      cull.dead[t] = sparse.value(s.set, s.formula) != kFree;
    }
  });
}

// Operand B's winding number at a point of soup triangle t that is off B's surface (t meets B's
// surface at most in corners and edges it shares with B, `marks` being B's vertices): a corner
// B does not share, else the centroid; traced along rays from outside B's box. nullopt when
// every ray met an edge or a vertex.
std::optional<int32_t> winding_at_triangle(const Soup& soup, const TriangleCull& cull, uint32_t B, uint32_t t,
                                           const std::vector<char>& marks, std::vector<uint32_t>& candidates,
                                           std::atomic<size_t>& visits) {
  TraceEnd end;
  int free_corner = -1;
  for (int k = 0; k < 3 && free_corner < 0; ++k)
    if (!marks[soup.triangles[t].v[k]]) free_corner = k;
  TracePoint y;
  if (free_corner >= 0) {
    y.input = soup.corner(t, free_corner);
  } else {
    const Vec3 a = soup.corner(t, 0), b = soup.corner(t, 1), c = soup.corner(t, 2);
    for (int k = 0; k < 3; ++k)
      end.box.c[k] = (kernel::Interval(a[k]) + kernel::Interval(b[k]) + kernel::Interval(c[k])) / kernel::Interval(3.0);
    end.exact_of = [&end, a, b, c]() -> const kernel::ExactPoint3& {
      if (!end.exact)
        end.exact = kernel::weighted_point(kernel::exact_point(a), kernel::exact_point(b), kernel::exact_point(c), 1, 1, 1);
      return *end.exact;
    };
    y.box = &end.box;
    y.exact = &end.exact_of;
  }
  const Vec3 aim = y.box ? Vec3{end.box.c[0].lo, end.box.c[1].lo, end.box.c[2].lo} : y.input;
  for (int attempt = 0; attempt < 16; ++attempt) {
    WindingVector change;
    const Vec3 from = ray_start(cull.operand_box[B], aim, attempt);
    const Box3 reach = box_union(Box3{{from.x, from.y, from.z}, {from.x, from.y, from.z}},
                                 y.box ? box_of(*y.box) : Box3{{aim.x, aim.y, aim.z}, {aim.x, aim.y, aim.z}});
    candidates.clear();
    cull.tree(soup, B).ids_meeting(reach, candidates);
    visits += candidates.size();
    if (trace_segment(soup, candidates, TracePoint{from}, y, change) == Trace::Counted) return change[B];
  }
  return std::nullopt;
}

}  // namespace

std::optional<TriangleCull> cull_triangles(const Soup& soup, const BooleanFormula& formula, const PairList& pairs,
                                           size_t trace_budget) {
  const uint32_t n = uint32_t(soup.triangles.size()), ops = soup.operand_count;
  TriangleCull cull;
  cull.operand_first.assign(ops + 1, 0);
  for (uint32_t t = 0; t < n; ++t) ++cull.operand_first[soup.triangles[t].operand + 1];
  for (uint32_t i = 0; i < ops; ++i) cull.operand_first[i + 1] += cull.operand_first[i];
  for (uint32_t t = 1; t < n; ++t)
    if (soup.triangles[t].operand < soup.triangles[t - 1].operand) return std::nullopt;  // not by operand

  record_met_operands(soup, pairs, cull);
  const auto meets = [&](uint32_t t, uint32_t b) {
    const std::span<const uint32_t> m = cull.met_by(t);
    return std::binary_search(m.begin(), m.end(), b);
  };

  // Only triangles with candidate pairs are culled: dropping one without pairs spares no pair.
  std::vector<char> involved(n, 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, pairs.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i)
      for (uint32_t t : {pairs[i].first, pairs[i].second}) std::atomic_ref<char>(involved[t]).store(1, std::memory_order_relaxed);
  });
  std::vector<uint32_t> list = pack_flagged(involved, [](size_t t) { return uint32_t(t); });  // ascending
  cull.known.swap(involved);
  std::vector<Box3> boxes(list.size());
  tbb::parallel_for(size_t(0), list.size(), [&](size_t i) { boxes[i] = triangle_box(soup, list[i]); });
  std::vector<Box3>& operand_box = cull.operand_box;
  operand_box.resize(ops);
  std::vector<uint32_t> live_ops;
  for (uint32_t b = 0; b < ops; ++b)
    if (cull.operand_first[b] < cull.operand_first[b + 1]) live_ops.push_back(b);
  tbb::parallel_for(size_t(0), live_ops.size(), [&](size_t i) {
    const uint32_t b = live_ops[i];
    Box3 box = triangle_box(soup, cull.operand_first[b]);
    for (uint32_t t = cull.operand_first[b] + 1; t < cull.operand_first[b + 1]; ++t) box = box_union(box, triangle_box(soup, t));
    operand_box[b] = box;
  });
  cull.trees.resize(ops);
  for (auto& tree : cull.trees) tree = std::make_unique<TriangleCull::LazyTree>();
  // (operand, involved triangle of another operand) whose boxes meet: where the operand's
  // winding number may not be zero.
  PairList region;
  {
    std::vector<Box3> live_boxes;
    for (uint32_t b : live_ops) live_boxes.push_back(operand_box[b]);
    std::vector<uint32_t> places(list.size());
    std::iota(places.begin(), places.end(), 0u);
    const BoxTree op_tree(live_boxes, live_ops), tri_tree(boxes, places);
    region = op_tree.parallel_pairs_with(tri_tree, true);  // (operand, place)
  }
  // A triangle that does not meet B and reaches out of B's box is outside B: only those within
  // B's box need B's winding number found.
  {
    std::vector<char> within(region.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, region.size(), 4096), [&](const tbb::blocked_range<size_t>& rs) {
      for (size_t i = rs.begin(); i < rs.end(); ++i) {
        const auto [b, place] = region[i];
        const uint32_t t = list[place];
        within[i] = soup.triangles[t].operand != b && !meets(t, b) && box_contains(operand_box[b], boxes[place]);
      }
    });
    region = pack_flagged(within, [&](size_t i) { return region[i]; });
  }
  // By operand (counted and placed; the order within an operand does not matter).
  std::vector<size_t> region_start(ops + 1, 0);
  for (auto [b, t] : region) ++region_start[b + 1];
  for (uint32_t b = 0; b < ops; ++b) region_start[b + 1] += region_start[b];
  std::vector<uint32_t> region_places(region.size());
  {
    std::vector<size_t> fill(region_start.begin(), region_start.end() - 1);
    for (auto [b, i] : region) region_places[fill[b]++] = i;
    PairList().swap(region);
  }
  // Each listed triangle's neighbour across each edge (by place): the one other listed triangle
  // there, kNone, or kSeveral (then the edge's records are read).
  constexpr uint32_t kNone = ~0u, kSeveral = ~0u - 1;
  const EdgeRanges ranges = edge_ranges(soup, list);
  const std::vector<EdgeRecord>& edges = ranges.edges;
  std::vector<uint32_t> neighbour(list.size() * 3);
  tbb::parallel_for(size_t(0), neighbour.size(), [&](size_t slot) {
    const uint32_t first = ranges.first[slot], end = ranges.end[slot];
    neighbour[slot] = end - first == 1 ? kNone : end - first == 2 ? edges[first].place + edges[first + 1].place - uint32_t(slot / 3) : kSeveral;
  });
  std::atomic<size_t> visits{0};
  std::atomic<bool> failed{false};
  tbb::enumerable_thread_specific<std::vector<Winding>> found;
  tbb::enumerable_thread_specific<std::vector<char>> vertex_marks([&] { return std::vector<char>(soup.vertices.size(), 0); });
  tbb::enumerable_thread_specific<std::vector<uint32_t>> local_candidates;
  tbb::enumerable_thread_specific<std::vector<uint32_t>> local_index([&] { return std::vector<uint32_t>(list.size(), ~0u); });
  tbb::parallel_for(size_t(0), live_ops.size(), [&](size_t i) {
    const uint32_t B = live_ops[i];
    const size_t r0 = region_start[B], r1 = region_start[B + 1];
    if (r0 == r1 || failed.load(std::memory_order_relaxed)) return;
    const uint32_t b_first = cull.operand_first[B], b_end = cull.operand_first[B + 1];
    const size_t m = r1 - r0;
    std::vector<uint32_t>& index = local_index.local();  // listed place -> its place in B's region, else ~0
    for (size_t j = 0; j < m; ++j) index[region_places[r0 + j]] = uint32_t(j);
    std::vector<char>& marks = vertex_marks.local();  // B's vertices
    for (uint32_t t = b_first; t < b_end; ++t)
      for (uint32_t v : soup.triangles[t].v) marks[v] = 1;
    UnionFind groups(m);
    std::vector<char> outside(m, 0);
    const auto join = [&](size_t j, uint32_t other) {
      const uint32_t js = index[other];
      if (js != ~0u) groups.unite(uint32_t(j), js);
      else if (soup.triangles[list[other]].operand != B && !meets(list[other], B) &&
               !box_contains(operand_box[B], boxes[other]))
        outside[j] = 1;  // the neighbour is outside B
    };
    for (size_t j = 0; j < m; ++j) {
      const uint32_t i = region_places[r0 + j];
      const auto& v = soup.triangles[list[i]].v;
      for (int k = 0; k < 3; ++k) {
        // An edge whose ends are both B's vertices may be B's: its sides may differ in B.
        if (marks[v[k]] && marks[v[(k + 1) % 3]]) continue;
        const size_t slot = size_t(i) * 3 + k;
        if (neighbour[slot] == kNone) continue;
        if (neighbour[slot] != kSeveral) {
          join(j, neighbour[slot]);
          continue;
        }
        for (size_t e = ranges.first[slot]; e < ranges.end[slot]; ++e)
          if (edges[e].place != i) join(j, edges[e].place);
      }
    }
    for (size_t j = 0; j < m; ++j) index[region_places[r0 + j]] = ~0u;
    std::vector<char> group_outside(m, 0);
    for (size_t j = 0; j < m; ++j)
      if (outside[j]) group_outside[groups.find(uint32_t(j))] = 1;
    std::vector<int32_t> group_winding(m, 0);
    std::vector<char> group_done(m, 0);
    std::vector<Winding>& out = found.local();
    for (size_t j = 0; j < m && !failed.load(std::memory_order_relaxed); ++j) {
      const uint32_t g = groups.find(uint32_t(j));
      if (group_outside[g]) continue;
      if (!group_done[g]) {
        // Trace from outside B's box to a point of this triangle off B's surface.
        const std::optional<int32_t> w =
            winding_at_triangle(soup, cull, B, list[region_places[r0 + j]], marks, local_candidates.local(), visits);
        if (w) group_winding[g] = *w;
        const bool counted = w.has_value();
        if (!counted || visits.load(std::memory_order_relaxed) > trace_budget) {
          failed = true;
          break;
        }
        group_done[g] = 1;
      }
      if (group_winding[g] != 0) out.push_back({list[region_places[r0 + j]], B, group_winding[g]});
    }
    for (uint32_t t = b_first; t < b_end; ++t)
      for (uint32_t v : soup.triangles[t].v) marks[v] = 0;
  });
  if (failed) return std::nullopt;

  std::vector<Winding> windings;
  for (const std::vector<Winding>& f : found) windings.insert(windings.end(), f.begin(), f.end());
  tbb::parallel_sort(windings.begin(), windings.end(), [](const Winding& a, const Winding& b) {
    return a.t != b.t ? a.t < b.t : a.operand < b.operand;
  });
  // Where each triangle's windings start: entry i starts every triangle after the previous
  // entry's up to its own (each written once, side by side).
  cull.windings_start.assign(n + 1, uint32_t(windings.size()));
  cull.windings.resize(windings.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, windings.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) {
      const uint32_t previous = i == 0 ? 0 : windings[i - 1].t + 1;
      for (uint32_t t = previous; t <= windings[i].t; ++t) cull.windings_start[t] = uint32_t(i);
      cull.windings[i] = {windings[i].operand, windings[i].w};
    }
  });

  mark_dead(soup, formula, cull);
  cull.dead_count = size_t(std::count(cull.dead.begin(), cull.dead.end(), 1));
  return cull;
}

PairList kept_pairs(const PairList& pairs, const TriangleCull& cull) {
  PairList kept;
  kept.reserve(pairs.size());
  for (auto [t, u] : pairs)
    if (!cull.dead[t] && !cull.dead[u]) kept.push_back({t, u});
  return kept;
}

namespace {

// The box of the segment from x to the point in box q.
Box3 segment_box(Vec3 x, const kernel::IntervalPoint3& q) { return box_union(Box3{{x.x, x.y, x.z}, {x.x, x.y, x.z}}, box_of(q)); }

// A point off every operand's box to trace face f from, and the side of f it is on (Positive:
// the front): along the axis of the largest component of f's parent's normal (input doubles,
// reliable where f is a sliver), so that the segment's box is thin; tilted a little more each
// attempt, and from the back on odd attempts after the first four. nullopt: x in f's plane.
std::optional<std::pair<Vec3, Sign>> trace_start(const Arrangement& arr, const ArrangementFace& f, FaceExact& fx,
                                                 const Box3& all, int attempt) {
  const Soup& soup = *arr.soup;
  const Vec3 n = cross(soup.corner(f.parent, 1) - soup.corner(f.parent, 0), soup.corner(f.parent, 2) - soup.corner(f.parent, 0));
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(n[k]) > std::abs(n[axis])) axis = k;
  Vec3 c{};
  for (int k = 0; k < 3; ++k) {
    const kernel::IntervalPoint3& b = arr.vertices[f.v[k]].box();
    c = c + (1.0 / 6) * Vec3{b.c[0].lo + b.c[0].hi, b.c[1].lo + b.c[1].hi, b.c[2].lo + b.c[2].hi};
  }
  double size = 1;
  for (int k = 0; k < 3; ++k) size = std::max(size, all.hi[k] - all.lo[k]);
  const bool up = (n[axis] > 0) != (attempt >= 4 && attempt % 2 == 1);
  Vec3 x = c;
  x[axis] = up ? all.hi[axis] + 0.5 * size + 1 : all.lo[axis] - 0.5 * size - 1;
  const double run = std::abs(x[axis] - c[axis]), tilt = attempt == 0 ? 0 : 1e-3 * attempt;
  x[(axis + 1) % 3] += tilt * 0.7 * run;
  x[(axis + 2) % 3] += tilt * 0.3 * run;
  const Sign side = fx.side(x);
  if (side == Sign::Zero) return std::nullopt;
  return std::pair<Vec3, Sign>{x, side};
}

// Whether q, a point in soup triangle t's plane, lies strictly inside t.
bool strictly_inside(const Soup& soup, uint32_t t, const kernel::IntervalPoint3& q,
                     const std::function<const kernel::ExactPoint3&()>& q_exact) {
  const Vec3 c[3] = {soup.corner(t, 0), soup.corner(t, 1), soup.corner(t, 2)};
  const auto orient = [&](int axis, int k, const kernel::IntervalPoint3* p) {
    const Vec3 a = c[k], b = c[(k + 1) % 3];
    const kernel::IntervalPoint3 third = p ? *p : kernel::interval_point(c[(k + 2) % 3]);
    const Sign s = kernel::orient2d(kernel::interval_point(a), kernel::interval_point(b), third, axis);
    if (s != Sign::Zero) return s;
    return kernel::orient2d(kernel::exact_point(a), kernel::exact_point(b),
                            p ? q_exact() : kernel::exact_point(c[(k + 2) % 3]), axis);
  };
  for (int axis = 0; axis < 3; ++axis) {
    const Sign o = orient(axis, 0, nullptr);
    if (o == Sign::Zero) continue;
    for (int k = 0; k < 3; ++k)
      if (orient(axis, k, &q) != o) return false;
    return true;
  }
  return false;
}

}  // namespace

void classify_culled_patches(Arrangement& arr, const TriangleCull& cull, const BooleanFormula& formula) {
  const Soup& soup = *arr.soup;
  // Every operand's box: traces start outside it.
  Box3 all{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
  for (uint32_t op = 0; op < soup.operand_count; ++op)
    if (cull.operand_first[op] < cull.operand_first[op + 1]) all = box_union(all, cull.operand_box[op]);
  const SparseFormula sparse(formula);
  struct Scratch {
    std::vector<uint32_t> order, candidates;
    std::vector<std::pair<uint32_t, int8_t>> set;
    SparseFormula::Scratch formula;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  std::vector<char> failed(arr.patches.size(), 0);
  tbb::parallel_for(size_t(0), arr.patches.size(), [&](size_t pi) {
    Patch& patch = arr.patches[pi];
    Scratch& s = scratch.local();
    int attempt = 0;
    for (size_t i = 0; i < patch.faces.size() && i < 8; ++i) {
      const ArrangementFace& f = arr.faces[patch.faces[i]];
      const uint32_t t = f.parent;
      FaceExact fx(arr, f);
      const LazyPoint &a = arr.vertices[f.v[0]], &b = arr.vertices[f.v[1]], &c = arr.vertices[f.v[2]];
      for (const auto& w : kFacePointWeights) {
        const std::optional<std::pair<Vec3, Sign>> start = trace_start(arr, f, fx, all, attempt++);
        if (!start) continue;
        const Vec3 x = start->first;
        // The other side's winding numbers are the traced side's plus `other` times the face's
        // jump, w(back) - w(front).
        const int32_t other = start->second == Sign::Positive ? 1 : -1;
        const kernel::IntervalPoint3 qbox = face_point_box(a, b, c, w);
        std::optional<kernel::ExactPoint3> q;
        const std::function<const kernel::ExactPoint3&()> q_exact = [&]() -> const kernel::ExactPoint3& {
          if (!q) q = kernel::weighted_point(fx.vertex(0), fx.vertex(1), fx.vertex(2), w[0], w[1], w[2]);
          return *q;
        };
        const TracePoint end{{}, &qbox, &q_exact};
        TraceOptions options;
        options.end_plane = t;
        // The traced side's winding numbers: inside the face's parent triangle, traced for its
        // operand and those it meets and known for the others; elsewhere (the parent of a
        // coplanar group's faces is one of the group's triangles), or where the parent's are not
        // known (it has no pairs), traced for every operand around. The operands whose
        // boundaries the face carries go first; tracing stops once the function is decided on
        // both sides whatever the operands not yet traced are.
        const bool in_parent = cull.known[t] && strictly_inside(soup, t, qbox, q_exact);
        std::span<const WindingVector::Entry> known;
        s.order.clear();
        for (const WindingVector::Entry& e : f.jump.entries()) s.order.push_back(e.first);
        if (in_parent) {
          known = cull.winding_of(t);
          s.order.push_back(soup.triangles[t].operand);
          for (uint32_t op : cull.met_by(t)) s.order.push_back(op);
        } else {
          for (uint32_t op = 0; op < soup.operand_count; ++op)
            if (cull.operand_first[op] < cull.operand_first[op + 1] && boxes_intersect(cull.operand_box[op], box_of(qbox)))
              s.order.push_back(op);
        }
        // Unique, the face's own operands still first.
        const size_t own = f.jump.entries().size();
        std::sort(s.order.begin() + own, s.order.end());
        s.order.erase(std::unique(s.order.begin() + own, s.order.end()), s.order.end());
        s.order.erase(std::remove_if(s.order.begin() + own, s.order.end(),
                                     [&](uint32_t op) { return f.jump[op] != 0; }),
                      s.order.end());
        WindingVector at;  // the traced side's
        bool counted = true;
        std::optional<std::pair<bool, bool>> decided;  // (front, back)
        const Box3 reach = segment_box(x, qbox);
        for (size_t k = 0; k < s.order.size() && counted; ++k) {
          s.candidates.clear();
          cull.tree(soup, s.order[k]).ids_meeting(reach, s.candidates);
          counted = trace_segment(soup, s.candidates, TracePoint{x}, end, at, options) == Trace::Counted;
          // Decided already? (checked after 1, 2, 4, ... traces)
          if (counted && k + 1 < s.order.size() && ((k + 1) & k) == 0) {
            const auto side = [&](int32_t jump_scale) {
              s.set.clear();
              for (const WindingVector::Entry& e : known) s.set.push_back({e.first, 1});
              for (size_t j = 0; j <= k; ++j) {
                const uint32_t op = s.order[j];
                if (at[op] + jump_scale * f.jump[op] != 0) s.set.push_back({op, 1});
              }
              for (size_t j = k + 1; j < s.order.size(); ++j) s.set.push_back({s.order[j], kFree});
              return sparse.value(s.set, s.formula);
            };
            const int8_t traced = side(0), beyond = side(other);
            if (traced != kFree && beyond != kFree)
              decided = other == 1 ? std::pair<bool, bool>{traced == 1, beyond == 1}
                                   : std::pair<bool, bool>{beyond == 1, traced == 1};
            if (decided) break;
          }
        }
        if (!counted) continue;
        bool in_front, in_back;
        if (decided) {
          in_front = decided->first;
          in_back = decided->second;
        } else {
          for (const WindingVector::Entry& e : known) at.add_entry(e.first, e.second);
          WindingVector beyond = at;
          beyond.add(f.jump, other);
          in_front = formula.evaluate(other == 1 ? at : beyond);
          in_back = formula.evaluate(other == 1 ? beyond : at);
        }
        patch.front_inside = f.flipped ? in_back : in_front;
        patch.back_inside = f.flipped ? in_front : in_back;
        return;
      }
    }
    failed[pi] = 1;
  });
  for (char f : failed)
    if (f) throw CullingFailed("a patch of the culled arrangement could not be classified");
  arr.classified = true;
}

}  // namespace csgeval::arrangement
