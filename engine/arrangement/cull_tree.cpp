#include "engine/arrangement/cull_tree.hpp"

#include <tbb/task_group.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "engine/arrangement/segment_trace.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {

// The distinct vertex coordinates on each axis: split planes avoid them.
struct VertexCoordinates {
  std::vector<double> axis[3];
  explicit VertexCoordinates(const Soup& soup) {
    for (int k = 0; k < 3; ++k) {
      axis[k].reserve(soup.vertices.size());
      for (const Vec3& p : soup.vertices) axis[k].push_back(p[k]);
      std::sort(axis[k].begin(), axis[k].end());
      axis[k].erase(std::unique(axis[k].begin(), axis[k].end()), axis[k].end());
    }
  }
  bool is_vertex_coordinate(int k, double c) const { return std::binary_search(axis[k].begin(), axis[k].end(), c); }
  // A coordinate strictly inside (lo, hi), near its middle, that no vertex has.
  std::optional<double> split(int k, double lo, double hi) const {
    const double m = 0.5 * (lo + hi);
    if (!(lo < m && m < hi)) return std::nullopt;
    if (!is_vertex_coordinate(k, m)) return m;
    const auto& a = axis[k];
    const size_t i = size_t(std::lower_bound(a.begin(), a.end(), m) - a.begin());
    for (size_t j : {i + 1, i}) {  // the gap above the middle, then the one below
      if (j == 0 || j >= a.size()) continue;
      const double c = 0.5 * (a[j - 1] + a[j]);
      if (lo < c && c < hi && c != a[j - 1] && c != a[j]) return c;
    }
    return std::nullopt;
  }
};

Box3 triangle_box(const Soup& soup, uint32_t t) {
  Box3 b;
  for (int k = 0; k < 3; ++k) {
    const double x = soup.corner(t, 0)[k], y = soup.corner(t, 1)[k], z = soup.corner(t, 2)[k];
    b.lo[k] = std::min({x, y, z});
    b.hi[k] = std::max({x, y, z});
  }
  return b;
}

bool contains(const Box3& outer, const Box3& inner) {
  for (int k = 0; k < 3; ++k)
    if (inner.lo[k] < outer.lo[k] || inner.hi[k] > outer.hi[k]) return false;
  return true;
}

bool contains(const Box3& b, Vec3 p) {
  for (int k = 0; k < 3; ++k)
    if (p[k] < b.lo[k] || p[k] > b.hi[k]) return false;
  return true;
}

// Conservative: false only when the triangle certainly misses the closed box (separated by an
// axis or by the triangle's plane, decided exactly).
bool overlaps(const Soup& soup, const Box3& tb, uint32_t t, const Box3& box) {
  if (!boxes_intersect(tb, box)) return false;
  if (contains(box, tb)) return true;
  const Vec3 a = soup.corner(t, 0), b = soup.corner(t, 1), c = soup.corner(t, 2);
  bool pos = false, neg = false;
  for (int i = 0; i < 8 && !(pos && neg); ++i) {
    const Vec3 q{(i & 1) ? box.hi[0] : box.lo[0], (i & 2) ? box.hi[1] : box.lo[1], (i & 4) ? box.hi[2] : box.lo[2]};
    const Sign s = kernel::orient3d(a, b, c, q);
    pos |= s != Sign::Negative;
    neg |= s != Sign::Positive;
  }
  return pos && neg;
}

// Points of a low-discrepancy sequence (the plastic number's R3 sequence) strictly inside a box.
std::optional<Vec3> candidate(const Box3& b, int attempt) {
  static constexpr double g[3] = {0.8191725133961645, 0.6710436067037893, 0.5497004779019703};
  Vec3 p;
  for (int k = 0; k < 3; ++k) {
    double f = 0.5 + double(attempt + 1) * g[k];
    f -= std::floor(f);
    f = 0.05 + 0.9 * f;
    p[k] = b.lo[k] + (b.hi[k] - b.lo[k]) * f;
    if (!(b.lo[k] < p[k] && p[k] < b.hi[k])) return std::nullopt;
  }
  return p;
}

// Operands whose triangles in a box all lie in one plane P (Trettner et al. handle coplanar
// stacks by their classification; here they simplify the formula): such an operand's
// multiplicity on P within the box is constant (its edges there cancel within P), so its
// winding number takes one value on each side of P -- a constant when both are inside or both
// outside, else P's half-space or its complement.
struct PlanarOperands {
  struct Entry {
    uint32_t op;
    int8_t constant;   // 0 / 1, or -1
    uint32_t cls;      // the plane's class (when not constant)
    bool polarity;     // inside on the reference point's side of the plane
  };
  std::vector<Entry> entries;  // by operand
  const Entry* find(uint32_t op) const {
    auto it = std::lower_bound(entries.begin(), entries.end(), op, [](const Entry& e, uint32_t o) { return e.op < o; });
    return it != entries.end() && it->op == op ? &*it : nullptr;
  }
  int8_t constant_of(uint32_t op) const {
    const Entry* e = find(op);
    return e ? e->constant : -1;
  }
  std::pair<uint32_t, bool> class_of(uint32_t op) const {
    const Entry* e = find(op);
    if (!e || e->constant >= 0) return {UINT32_MAX, false};
    return {e->cls, e->polarity};
  }
};

// A box of the recursion and what it inherits.
struct Task {
  Box3 box;
  std::vector<uint32_t> triangles;  // kept here (overlapping, of the formula's operands)
  std::vector<uint32_t> dropped;    // overlapping, of operands the function no longer depends on
  BooleanFormula formula;
  Vec3 reference;
  WindingVector winding;
  uint32_t depth = 0;
  uint32_t stale = 0;   // splits in a row that changed neither the triangles nor the formula
  double budget = 0;    // nodes this box's subtree may still make
};

struct Built {
  Box3 box;
  int axis = -1;
  double split = 0;
  std::unique_ptr<Built> child[2];
  Task task;  // a leaf's data; inner nodes keep only `dropped`
};

class Builder {
 public:
  Builder(const Soup& soup, const CullOptions& options) : soup_(soup), options_(options), coordinates_(soup) {
    boxes_.resize(soup.triangles.size());
    for (uint32_t t = 0; t < boxes_.size(); ++t) boxes_[t] = triangle_box(soup, t);
  }

  // The task of a box inside `parent` (throws CullingFailed when no reference point is found).
  Task child_task(const Task& parent, const Box3& box) const {
    Task c;
    c.box = box;
    c.depth = parent.depth + 1;
    std::vector<uint32_t> inside;
    for (uint32_t t : parent.triangles)
      if (overlaps(soup_, boxes_[t], t, box)) inside.push_back(t);
    // A reference point inside the box: the parent's when it lies there, else one traced from
    // it through the parent's triangles (the segment stays in the parent's box).
    if (contains(box, parent.reference)) {
      c.reference = parent.reference;
      c.winding = parent.winding;
    } else {
      bool found = false;
      for (int attempt = 0; attempt < 64 && !found; ++attempt) {
        const std::optional<Vec3> p = candidate(box, attempt);
        if (!p) break;
        WindingVector change;
        if (trace_segment(soup_, parent.triangles, TracePoint{parent.reference}, TracePoint{*p}, change) !=
            Trace::Counted)
          continue;
        c.reference = *p;
        c.winding = parent.winding;
        c.winding.add(change);
        found = true;
      }
      if (!found) throw CullingFailed("no reference point found for a culling box");
    }
    // Operands that no longer enter the box are constant there; so are those whose triangles
    // there lie in one plane and cancel; operands whose triangles there lie in one plane and
    // do not cancel are that plane's half-space (or its complement), equal to each other.
    std::vector<uint32_t> entering;
    for (uint32_t t : inside) entering.push_back(soup_.triangles[t].operand);
    std::sort(entering.begin(), entering.end());
    entering.erase(std::unique(entering.begin(), entering.end()), entering.end());
    const PlanarOperands planar = planar_operands(c, inside, entering);
    c.formula = parent.formula
                    .fold([&](uint32_t op) {
                      if (const int8_t k = planar.constant_of(op); k >= 0) return int(k);
                      if (std::binary_search(entering.begin(), entering.end(), op)) return -1;
                      return c.winding[op] != 0 ? 1 : 0;
                    })
                    .merge_equivalent_siblings([&](uint32_t op) { return planar.class_of(op); });
    std::vector<uint32_t> depends = c.formula.is_constant() ? std::vector<uint32_t>{} : c.formula.operands();
    std::sort(depends.begin(), depends.end());
    for (uint32_t t : inside)
      (std::binary_search(depends.begin(), depends.end(), soup_.triangles[t].operand) ? c.triangles : c.dropped)
          .push_back(t);
    WindingVector kept;
    for (const auto& [op, value] : c.winding.entries())
      if (std::binary_search(depends.begin(), depends.end(), op)) kept.add_entry(op, value);
    c.winding = std::move(kept);
    return c;
  }

  std::unique_ptr<Built> build(Task task) const {
    auto b = std::make_unique<Built>();
    b->box = task.box;
    const bool single = !task.formula.is_constant() && task.formula.operands().size() == 1;
    std::optional<std::pair<int, double>> plane;
    if (!task.formula.is_constant() && !single && task.triangles.size() > options_.leaf_triangles &&
        task.depth < options_.max_depth && task.budget >= 3)
      plane = split_of(task);
    if (!plane) {
      b->task = std::move(task);
      return b;
    }
    b->axis = plane->first;
    b->split = plane->second;
    Box3 lo = task.box, hi = task.box;
    lo.hi[b->axis] = b->split;
    hi.lo[b->axis] = b->split;
    Task left = child_task(task, lo), right = child_task(task, hi);
    // Splits that change nothing (coincident stacks of triangles, the fan around a vertex) gain
    // nothing: after one round over the axes without change the box stays a leaf. The node
    // budget is shared out by triangle counts (deterministic: no global counter).
    for (Task* c : {&left, &right}) {
      const bool same = c->triangles == task.triangles && c->formula.nodes().size() == task.formula.nodes().size();
      c->stale = same ? task.stale + 1 : 0;
    }
    if (left.stale > 3 && right.stale > 3) {
      b->axis = -1;
      b->task = std::move(task);
      return b;
    }
    const double total = double(left.triangles.size() + right.triangles.size()) + 1e-9;
    left.budget = (task.budget - 1) * (double(left.triangles.size()) / total);
    right.budget = (task.budget - 1) - left.budget;
    b->task.dropped = std::move(task.dropped);
    if (left.triangles.size() + right.triangles.size() > 4096) {
      tbb::task_group g;
      g.run([&] { b->child[0] = build(std::move(left)); });
      b->child[1] = build(std::move(right));
      g.wait();
    } else {
      b->child[0] = build(std::move(left));
      b->child[1] = build(std::move(right));
    }
    return b;
  }

  Task root_task(const BooleanFormula& formula) const {
    Task r;
    r.budget = double(options_.nodes_per_triangle) * double(soup_.triangles.size()) + 1024;
    Box3 bounds{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
    for (const Vec3& p : soup_.vertices)
      for (int k = 0; k < 3; ++k) {
        bounds.lo[k] = std::min(bounds.lo[k], p[k]);
        bounds.hi[k] = std::max(bounds.hi[k], p[k]);
      }
    if (soup_.vertices.empty()) bounds = Box3{{0, 0, 0}, {1, 1, 1}};
    // A margin beyond every vertex: the root's faces are no vertex's coordinates, and its
    // reference point, in the margin, is outside every operand (winding numbers zero).
    for (int k = 0; k < 3; ++k) {
      const double pad = std::max({bounds.hi[k] - bounds.lo[k], std::fabs(bounds.lo[k]), std::fabs(bounds.hi[k]), 1.0}) *
                         0x1p-6;
      r.box.lo[k] = bounds.lo[k] - pad;
      r.box.hi[k] = bounds.hi[k] + pad;
      r.reference[k] = bounds.lo[k] - 0.5 * pad;
      if (!(r.box.lo[k] < r.reference[k] && r.reference[k] < bounds.lo[k]))
        throw CullingFailed("coordinates too large for culling");
    }
    std::vector<char> present(soup_.operand_count, 0);
    for (const SoupTriangle& t : soup_.triangles) present[t.operand] = 1;
    r.formula = formula.fold([&](uint32_t op) { return op < present.size() && present[op] ? -1 : 0; });
    std::vector<char> depends(soup_.operand_count, 0);
    if (!r.formula.is_constant())
      for (uint32_t op : r.formula.operands())
        if (op < depends.size()) depends[op] = 1;
    for (uint32_t t = 0; t < soup_.triangles.size(); ++t)
      (depends[soup_.triangles[t].operand] ? r.triangles : r.dropped).push_back(t);
    return r;
  }

 private:
  bool coplanar_with(uint32_t t, uint32_t plane) const {
    const Vec3 a = soup_.corner(plane, 0), b = soup_.corner(plane, 1), c = soup_.corner(plane, 2);
    for (int k = 0; k < 3; ++k)
      if (kernel::orient3d(a, b, c, soup_.corner(t, k)) != Sign::Zero) return false;
    return true;
  }

  // The planar operands of box task `c` (its reference point set) among `entering`.
  PlanarOperands planar_operands(const Task& c, const std::vector<uint32_t>& inside,
                                 const std::vector<uint32_t>& entering) const {
    PlanarOperands out;
    if (entering.size() < 2) return out;
    // Each entering operand's triangles, and whether they share the first one's plane.
    std::vector<std::vector<uint32_t>> of(entering.size());
    for (uint32_t t : inside)
      of[size_t(std::lower_bound(entering.begin(), entering.end(), soup_.triangles[t].operand) - entering.begin())]
          .push_back(t);
    struct Plane {
      uint32_t triangle;                 // a triangle of it
      std::vector<size_t> members;       // indices into `entering`
    };
    std::vector<Plane> planes;
    for (size_t i = 0; i < entering.size(); ++i) {
      bool planar = true;
      for (size_t j = 1; j < of[i].size() && planar; ++j) planar = coplanar_with(of[i][j], of[i][0]);
      if (!planar) continue;
      bool placed = false;
      for (Plane& p : planes)
        if (coplanar_with(of[i][0], p.triangle)) {
          p.members.push_back(i);
          placed = true;
          break;
        }
      if (!placed) planes.push_back({of[i][0], {i}});
    }
    for (uint32_t cls = 0; cls < planes.size(); ++cls) {
      const Plane& p = planes[cls];
      // A point across the plane from the reference point, and the members' winding numbers
      // there, traced through their own triangles (they are all the box holds of them).
      const Vec3 a = soup_.corner(p.triangle, 0), b = soup_.corner(p.triangle, 1), cc = soup_.corner(p.triangle, 2);
      const Sign side = kernel::orient3d(a, b, cc, c.reference);
      if (side == Sign::Zero) continue;
      std::vector<uint32_t> ts;
      for (size_t i : p.members) ts.insert(ts.end(), of[i].begin(), of[i].end());
      std::optional<WindingVector> across;
      for (int attempt = 0; attempt < 64 && !across; ++attempt) {
        const std::optional<Vec3> y = candidate(c.box, attempt + 101);
        if (!y) break;
        if (kernel::orient3d(a, b, cc, *y) != (side == Sign::Positive ? Sign::Negative : Sign::Positive)) continue;
        WindingVector change;
        if (trace_segment(soup_, ts, TracePoint{c.reference}, TracePoint{*y}, change) != Trace::Counted) continue;
        across = c.winding;
        across->add(change);
      }
      if (!across) continue;
      for (size_t i : p.members) {
        const uint32_t op = entering[i];
        const bool here = c.winding[op] != 0, there = (*across)[op] != 0;
        out.entries.push_back({op, here == there ? int8_t(here) : int8_t(-1), cls, here});
      }
    }
    std::sort(out.entries.begin(), out.entries.end(), [](const auto& x, const auto& y) { return x.op < y.op; });
    return out;
  }

  // The split plane: on each axis the middle (moved off vertex coordinates); the axis whose
  // split copies the fewest triangles' boxes into both halves (features constant along an axis,
  // like a vertical band, get boxes long along it), ties to the longest side.
  std::optional<std::pair<int, double>> split_of(const Task& task) const {
    std::optional<std::pair<int, double>> best;
    size_t best_cost = SIZE_MAX;
    double best_length = 0;
    for (int k = 0; k < 3; ++k) {
      const std::optional<double> c = coordinates_.split(k, task.box.lo[k], task.box.hi[k]);
      if (!c) continue;
      size_t both = 0;
      for (uint32_t t : task.triangles) both += boxes_[t].lo[k] < *c && boxes_[t].hi[k] > *c;
      const double length = task.box.hi[k] - task.box.lo[k];
      if (both < best_cost || (both == best_cost && length > best_length)) {
        best = std::pair{k, *c};
        best_cost = both;
        best_length = length;
      }
    }
    return best;
  }

  const Soup& soup_;
  const CullOptions& options_;
  VertexCoordinates coordinates_;
  std::vector<Box3> boxes_;
};

// Preorder numbering of the built tree.
void flatten(Built& b, CullTree& tree, std::vector<std::pair<uint32_t, Box3>>& drops) {
  const uint32_t id = uint32_t(tree.nodes.size());
  tree.nodes.push_back({});
  tree.nodes[id].box = b.box;
  for (uint32_t t : b.task.dropped) drops.push_back({t, b.box});
  if (b.axis < 0) {
    tree.nodes[id].leaf = uint32_t(tree.leaves.size());
    CullTree::Leaf leaf;
    leaf.box = b.box;
    leaf.triangles = std::move(b.task.triangles);
    std::sort(leaf.triangles.begin(), leaf.triangles.end());
    leaf.formula = std::move(b.task.formula);
    leaf.reference = b.task.reference;
    leaf.winding = std::move(b.task.winding);
    tree.leaves.push_back(std::move(leaf));
    return;
  }
  tree.nodes[id].axis = b.axis;
  tree.nodes[id].split = b.split;
  for (int s = 0; s < 2; ++s) {
    tree.nodes[id].child[s] = uint32_t(tree.nodes.size());
    flatten(*b.child[s], tree, drops);
  }
}

// sign(p_k - c) for the point with box `box` and exact coordinates `exact`.
Sign compare_with(const kernel::IntervalPoint3& box, const kernel::ExactPoint3* exact, int k, double c) {
  if (box.c[k].hi < c) return Sign::Negative;
  if (box.c[k].lo > c) return Sign::Positive;
  if (box.c[k].lo == c && box.c[k].hi == c) return Sign::Zero;
  if (!exact) throw CullingFailed("point location without exact coordinates");
  Vec3 q{0, 0, 0};
  q[k] = c;
  return kernel::compare_coordinate(*exact, kernel::exact_point(q), k);
}

}  // namespace

bool CullTree::keeps(uint32_t leaf, uint32_t t) const {
  const std::vector<uint32_t>& ts = leaves[leaf].triangles;
  return std::binary_search(ts.begin(), ts.end(), t);
}

uint32_t CullTree::locate(const kernel::IntervalPoint3& box, const kernel::ExactPoint3* exact) const {
  uint32_t n = 0;
  while (nodes[n].axis >= 0) {
    const Node& node = nodes[n];
    n = node.child[compare_with(box, exact, node.axis, node.split) == Sign::Positive ? 1 : 0];
  }
  return nodes[n].leaf;
}

uint32_t CullTree::locate(const kernel::IntervalPoint3& box,
                          const std::function<const kernel::ExactPoint3&()>& exact) const {
  uint32_t n = 0;
  while (nodes[n].axis >= 0) {
    const Node& node = nodes[n];
    const kernel::Interval& x = box.c[node.axis];
    Sign s = x.hi < node.split ? Sign::Negative : x.lo > node.split ? Sign::Positive : Sign::Zero;
    if (s == Sign::Zero && !(x.lo == node.split && x.hi == node.split))
      s = compare_with(box, &exact(), node.axis, node.split);
    n = node.child[s == Sign::Positive ? 1 : 0];
  }
  return nodes[n].leaf;
}

void CullTree::leaves_containing(const kernel::IntervalPoint3& box, const kernel::ExactPoint3& exact,
                                 std::vector<uint32_t>& out) const {
  std::vector<uint32_t> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes[stack.back()];
    stack.pop_back();
    if (node.axis < 0) {
      out.push_back(node.leaf);
      continue;
    }
    const Sign s = compare_with(box, &exact, node.axis, node.split);
    if (s != Sign::Positive) stack.push_back(node.child[0]);
    if (s != Sign::Negative) stack.push_back(node.child[1]);
  }
  std::sort(out.begin(), out.end());
}

CullTree build_cull_tree(const Soup& soup, const BooleanFormula& formula, const CullOptions& options) {
  const Builder builder(soup, options);
  std::unique_ptr<Built> root = builder.build(builder.root_task(formula));
  CullTree tree;
  std::vector<std::pair<uint32_t, Box3>> drops;
  flatten(*root, tree, drops);
  root.reset();
  // Per triangle: its kept leaves (ascending, as leaves are visited in order) and drop boxes.
  const size_t n = soup.triangles.size();
  tree.kept_start_.assign(n + 1, 0);
  for (const CullTree::Leaf& leaf : tree.leaves)
    for (uint32_t t : leaf.triangles) ++tree.kept_start_[t + 1];
  for (size_t t = 0; t < n; ++t) tree.kept_start_[t + 1] += tree.kept_start_[t];
  tree.kept_.resize(tree.kept_start_[n]);
  std::vector<uint32_t> fill(tree.kept_start_.begin(), tree.kept_start_.end() - 1);
  for (uint32_t l = 0; l < tree.leaves.size(); ++l)
    for (uint32_t t : tree.leaves[l].triangles) tree.kept_[fill[t]++] = l;
  tree.dropped_start_.assign(n + 1, 0);
  for (const auto& [t, box] : drops) ++tree.dropped_start_[t + 1];
  for (size_t t = 0; t < n; ++t) tree.dropped_start_[t + 1] += tree.dropped_start_[t];
  tree.dropped_.resize(tree.dropped_start_[n]);
  fill.assign(tree.dropped_start_.begin(), tree.dropped_start_.end() - 1);
  for (const auto& [t, box] : drops) tree.dropped_[fill[t]++] = box;
  // Statistics.
  tree.stats.nodes = tree.nodes.size();
  tree.stats.leaves = tree.leaves.size();
  for (const CullTree::Leaf& leaf : tree.leaves) {
    tree.stats.dead_leaves += leaf.formula.is_constant();
    tree.stats.kept_incidences += leaf.triangles.size();
  }
  for (size_t t = 0; t < n; ++t) tree.stats.dropped_triangles += tree.kept_start_[t + 1] == tree.kept_start_[t];
  return tree;
}

}  // namespace csgeval::arrangement
