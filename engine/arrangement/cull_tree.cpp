#include "engine/arrangement/cull_tree.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>

#include "engine/arrangement/cull_plane.hpp"
#include "engine/arrangement/segment_trace.hpp"
#include "engine/arrangement/triangle_box.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {

// Where a box is split, as a fraction of its side: off the middle, because the middles of a
// symmetric model's boxes lie in its planes of symmetry, where mirrored parts cross (the walls
// of cubes turned by +a and -a meet in x = 0 and y = 0): an intersection segment in a box face
// is a configuration culled co-refinement does not handle (nasty_gear_2 fell back to the full
// arrangement).
constexpr double kOffMiddle = 0.4619397662556434;

// A split along an axis is taken over the one that copies the fewest triangles into both halves
// when it copies at most this share of the box's triangles more (kSplitSlack): the longest such
// axis. Choosing by the count alone, a vertex coordinate inside the box that saves one triangle
// decided the axis again and again, and boxes came out a thousand times longer than wide,
// crossing the envelope of a union that squarer boxes find decided (multi_rot_cube: 44 k
// arrangement faces -> 29 k, 1.00 -> 0.40 s).
constexpr double kSplitSlack = 0.2;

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
  // A coordinate strictly inside (lo, hi), near its middle but off it (kOffMiddle), that no
  // vertex has.
  std::optional<double> split(int k, double lo, double hi) const {
    const double m = lo + kOffMiddle * (hi - lo);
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

bool contains(const Box3& b, Vec3 p) {
  for (int k = 0; k < 3; ++k)
    if (p[k] < b.lo[k] || p[k] > b.hi[k]) return false;
  return true;
}

// A triangle's plane in doubles: its normal and a bound on how far n.(p - a) computed with it
// can be from the exact value, relative to the extent involved.
struct ApproximatePlane {
  Vec3 a, n;
  double scale;  // |b - a| |c - a| (componentwise maxima): the size of n's error terms
};

ApproximatePlane approximate_plane(const Soup& soup, uint32_t t) {
  const Vec3 a = soup.corner(t, 0), u = soup.corner(t, 1) - a, v = soup.corner(t, 2) - a;
  auto inf = [](Vec3 x) { return std::max({std::fabs(x.x), std::fabs(x.y), std::fabs(x.z)}); };
  return {a, cross(u, v), inf(u) * inf(v)};
}

// Conservative: false only when the triangle certainly misses the closed box -- separated by
// an axis, or by its plane with a margin far beyond any rounding (1e-10 relative).
bool overlaps(const ApproximatePlane& plane, const Box3& tb, const Box3& box) {
  if (!boxes_intersect(tb, box)) return false;
  if (box_contains(box, tb)) return true;
  double d = 0, r = 0, reach = 0;
  for (int k = 0; k < 3; ++k) {
    const double centre = 0.5 * (box.lo[k] + box.hi[k]) - plane.a[k], half = 0.5 * (box.hi[k] - box.lo[k]);
    d += plane.n[k] * centre;
    r += std::fabs(plane.n[k]) * half;
    reach = std::max(reach, std::fabs(centre) + half);
  }
  return std::fabs(d) - r <= 1e-10 * 3 * plane.scale * reach;
}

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
  std::unique_ptr<PlaneLeaf> plane;
  bool frontier = false;  // a box at the preview's depth, its task not yet built
};

class Builder {
 public:
  Builder(const Soup& soup, const CullOptions& options) : soup_(soup), options_(options), coordinates_(soup) {
    boxes_.resize(soup.triangles.size());
    planes_.resize(soup.triangles.size());
    flat_axis_.assign(soup.triangles.size(), -1);
    for (uint32_t t = 0; t < boxes_.size(); ++t) {
      boxes_[t] = triangle_box(soup, t);
      planes_[t] = approximate_plane(soup, t);
      flat_axis_[t] = int8_t(flat_axis(boxes_[t]));
    }
  }

  // The task of a box inside `parent` (throws CullingFailed when no reference point is found).
  Task child_task(const Task& parent, const Box3& box, int axis) const {
    Task c;
    c.box = box;
    c.depth = parent.depth + 1;
    // The parent's triangles met by the half: those on its side of the split plane as they
    // are (they met the parent), those across it tested.
    std::vector<uint32_t> inside;
    inside.reserve(parent.triangles.size());
    for (uint32_t t : parent.triangles) {
      const Box3& tb = boxes_[t];
      if (tb.hi[axis] < box.lo[axis] || tb.lo[axis] > box.hi[axis]) continue;
      if ((tb.lo[axis] >= box.lo[axis] && tb.hi[axis] <= box.hi[axis]) || overlaps(planes_[t], tb, box))
        if (flat_axis_[t] < 0 || meets_flat(soup_, t, flat_axis_[t], box)) inside.push_back(t);
    }
    // A reference point inside the box: the parent's when it lies there, else one traced from
    // it through the parent's triangles (the segment stays in the parent's box).
    if (contains(box, parent.reference)) {
      c.reference = parent.reference;
      c.winding = parent.winding;
    } else {
      bool found = false;
      for (int attempt = 0; attempt < 64 && !found; ++attempt) {
        const std::optional<Vec3> p = point_in_box(box, attempt);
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
    // Operands that no longer enter the box are constant there. (Triangles ascend, so operands
    // come in runs.)
    std::vector<uint32_t> entering;
    for (uint32_t t : inside) {
      const uint32_t op = soup_.triangles[t].operand;
      if (entering.empty() || entering.back() != op) entering.push_back(op);
    }
    c.formula = parent.formula.fold([&](uint32_t op) {
      if (std::binary_search(entering.begin(), entering.end(), op)) return -1;
      return c.winding[op] != 0 ? 1 : 0;
    });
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
    if (task.depth >= stop_depth_) {  // left for later, exactly as it would be built now
      auto b = std::make_unique<Built>();
      b->box = task.box;
      b->task = std::move(task);
      b->frontier = true;
      return b;
    }
    // A tree that keeps most triangles in very many boxes (crossing stacks of large coplanar
    // triangles, say) costs more than it saves: given up. (The count only grows, so whichever
    // thread passes the limit, the outcome is the same.)
    if ((work_ += task.triangles.size() + 1) > work_limit_) throw CullingFailed("culling would not pay");
    auto b = std::make_unique<Built>();
    b->box = task.box;
    std::vector<FlatPlane> stacks;
    if (!task.formula.is_constant() && task.formula.operands().size() > 1) {
      stacks = flat_planes(soup_, task.triangles, flat_axis_);
      if (!stacks.empty() && stacks[0].stack)
        if (std::optional<PlaneReduction> r = reduce_by_plane(soup_, task.triangles, task.formula, task.box,
                                                              task.reference, task.winding, stacks[0].axis, stacks[0].h))
          return reduced_leaf(std::move(b), std::move(task), std::move(*r), stacks[0]);
    }
    const bool single = !task.formula.is_constant() && task.formula.operands().size() == 1;
    std::optional<std::pair<int, double>> plane;
    if (!task.formula.is_constant() && !single && task.triangles.size() > options_.leaf_triangles &&
        task.depth < options_.max_depth && task.budget >= 3) {
      plane = split_between(task, stacks);
      // A box whose every triangle lies in or ends on a stack plane is a slab around it: a split
      // along the plane's axis would only make it thinner, the others come to boxes the plane
      // decides.
      if (!plane) plane = split_of(task, !stacks.empty() && stacks[0].stack && slab(task, stacks[0]) ? stacks[0].axis : -1);
      if (!plane) plane = split_of(task);
    }
    if (!plane) {
      b->task = std::move(task);
      return b;
    }
    b->axis = plane->first;
    b->split = plane->second;
    Box3 lo = task.box, hi = task.box;
    lo.hi[b->axis] = b->split;
    hi.lo[b->axis] = b->split;
    Task left = child_task(task, lo, b->axis), right = child_task(task, hi, b->axis);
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

  // A leaf of the plane's reduction; its task as it was is kept for resolve_plane_leaves.
  static std::unique_ptr<Built> reduced_leaf(std::unique_ptr<Built> b, Task task, PlaneReduction r, const FlatPlane& p) {
    b->task.box = task.box;
    b->task.reference = task.reference;
    b->task.depth = task.depth;
    b->task.formula = std::move(r.formula);
    b->task.triangles = std::move(r.kept);
    b->task.dropped = task.dropped;
    b->task.dropped.insert(b->task.dropped.end(), r.dropped.begin(), r.dropped.end());
    b->task.winding = std::move(r.winding);
    if (r.face) {
      b->plane = std::make_unique<PlaneLeaf>();
      b->plane->axis = p.axis;
      b->plane->h = p.h;
      b->plane->operand = *r.face;
      b->plane->full = {std::move(task.triangles), std::move(task.dropped), std::move(task.formula), std::move(task.winding)};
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
  bool slab(const Task& t, const FlatPlane& p) const {
    for (uint32_t tri : t.triangles)
      if (boxes_[tri].lo[p.axis] != p.h && boxes_[tri].hi[p.axis] != p.h) return false;
    return true;
  }

  // Between the two most populated stack planes on one axis when a box holds several (so that
  // boxes come to hold one, as reduce_by_plane needs): a coordinate no vertex has.
  std::optional<std::pair<int, double>> split_between(const Task& t, const std::vector<FlatPlane>& planes) const {
    for (size_t i = 0; i < planes.size() && planes[i].stack; ++i)
      for (size_t j = i + 1; j < planes.size() && planes[j].stack; ++j) {
        if (planes[j].axis != planes[i].axis) continue;
        const int k = planes[i].axis;
        const double lo = std::max(std::min(planes[i].h, planes[j].h), t.box.lo[k]),
                     hi = std::min(std::max(planes[i].h, planes[j].h), t.box.hi[k]);
        // Off the middle: between two parallel planes of a model, the middle is where its
        // symmetric features meet (an intersection segment there would lie in the box's face).
        const double c = lo + (hi - lo) * kOffMiddle;
        if (lo < c && c < hi && !coordinates_.is_vertex_coordinate(k, c)) return std::pair{k, c};
        if (std::optional<double> m = coordinates_.split(k, lo, hi)) return std::pair{k, *m};
      }
    return std::nullopt;
  }

  // The split plane: on each axis near the middle (moved off vertex coordinates); among the
  // axes whose split copies the fewest triangles' boxes into both halves, give or take
  // kSplitSlack (features constant along an axis, like a vertical band, get boxes long along
  // it), the longest side. Triangles lying in an axis plane are not counted: every split across
  // them copies a stack's large faces, which the plane decides (reduce_by_plane, meets_flat), and
  // counting them made the splits of a box around a stack plane go along its axis again and
  // again (nasty_gear_2: slabs 4e-6 thick that were never split across the walls).
  std::optional<std::pair<int, double>> split_of(const Task& task, int excluded_axis = -1) const {
    std::optional<double> cut[3];
    size_t both[3] = {0, 0, 0}, least = SIZE_MAX;
    for (int k = 0; k < 3; ++k) {
      if (k == excluded_axis || !(cut[k] = coordinates_.split(k, task.box.lo[k], task.box.hi[k]))) continue;
      for (uint32_t t : task.triangles)
        both[k] += flat_axis_[t] < 0 && boxes_[t].lo[k] < *cut[k] && boxes_[t].hi[k] > *cut[k];
      least = std::min(least, both[k]);
    }
    std::optional<std::pair<int, double>> best;
    double best_length = -1;
    for (int k = 0; k < 3; ++k) {
      if (!cut[k] || double(both[k]) > double(least) + kSplitSlack * double(task.triangles.size())) continue;
      const double length = task.box.hi[k] - task.box.lo[k];
      if (length > best_length) {
        best = std::pair{k, *cut[k]};
        best_length = length;
      }
    }
    return best;
  }

  const Soup& soup_;
  const CullOptions& options_;
  VertexCoordinates coordinates_;
  std::vector<Box3> boxes_;
  std::vector<ApproximatePlane> planes_;
  std::vector<int8_t> flat_axis_;  // flat_axis() of each triangle's box

 public:
  mutable std::atomic<size_t> work_{0};
  size_t work_limit_ = 0;
  uint32_t stop_depth_ = UINT32_MAX;  // boxes this deep are left as frontier leaves
};

// Builds the subtrees of the frontier leaves under `root` (side by side: they are independent).
void build_frontier(const Builder& builder, std::unique_ptr<Built>& root) {
  std::vector<std::unique_ptr<Built>*> frontier;
  std::vector<std::unique_ptr<Built>*> stack{&root};
  while (!stack.empty()) {
    std::unique_ptr<Built>& b = *stack.back();
    stack.pop_back();
    if (b->frontier) frontier.push_back(&b);
    else if (b->axis >= 0)
      for (auto& c : b->child) stack.push_back(&c);
  }
  tbb::parallel_for(size_t(0), frontier.size(), [&](size_t i) {
    std::unique_ptr<Built>& slot = *frontier[i];
    slot = builder.build(std::move(slot->task));
  });
}

}  // namespace

// The preview of a tree built down to its frontier: per triangle the boxes keeping it, the
// boxes numbered in preorder (so that each triangle's come ascending).
class CullPreviewMaker {
 public:
  static CullPreview make(const Built& root, size_t triangle_count) {
    std::vector<const Built*> boxes;
    std::vector<const Built*> stack{&root};
    while (!stack.empty()) {
      const Built& b = *stack.back();
      stack.pop_back();
      if (b.axis >= 0) {
        stack.push_back(b.child[1].get());
        stack.push_back(b.child[0].get());
      } else {
        boxes.push_back(&b);  // a plane leaf as reduced (resolve_plane_leaves undoes few)
      }
    }
    CullPreview p;
    p.kept_start_.assign(triangle_count + 1, 0);
    for (const Built* b : boxes)
      for (uint32_t t : b->task.triangles) ++p.kept_start_[t + 1];
    for (size_t t = 0; t < triangle_count; ++t) p.kept_start_[t + 1] += p.kept_start_[t];
    p.kept_.resize(p.kept_start_[triangle_count]);
    std::vector<uint32_t> fill(p.kept_start_.begin(), p.kept_start_.end() - 1);
    for (uint32_t i = 0; i < boxes.size(); ++i)
      for (uint32_t t : boxes[i]->task.triangles) p.kept_[fill[t]++] = i;
    return p;
  }
};

namespace {

// The triangles dropped at a node, in preorder; a leaf's are taken from its LeafExtra.
struct Drops {
  Box3 box;
  std::vector<uint32_t> triangles;
  int64_t leaf = -1;
};

// Preorder numbering of the built tree.
void flatten(Built& b, CullTree& tree, std::vector<Drops>& drops, std::vector<LeafExtra>& extras) {
  const uint32_t id = uint32_t(tree.nodes.size());
  tree.nodes.push_back({});
  tree.nodes[id].box = b.box;
  if (b.axis < 0) {
    tree.nodes[id].leaf = uint32_t(tree.leaves.size());
    CullTree::Leaf leaf;
    leaf.box = b.box;
    leaf.triangles = std::move(b.task.triangles);
    std::sort(leaf.triangles.begin(), leaf.triangles.end());
    leaf.formula = std::move(b.task.formula);
    leaf.reference = b.task.reference;
    leaf.winding = std::move(b.task.winding);
    drops.push_back({b.box, {}, int64_t(tree.leaves.size())});
    tree.leaves.push_back(std::move(leaf));
    extras.push_back({std::move(b.task.dropped), std::move(b.plane)});
    return;
  }
  drops.push_back({b.box, std::move(b.task.dropped), -1});
  tree.nodes[id].axis = b.axis;
  tree.nodes[id].split = b.split;
  for (int s = 0; s < 2; ++s) {
    tree.nodes[id].child[s] = uint32_t(tree.nodes.size());
    flatten(*b.child[s], tree, drops, extras);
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

CullOptions CullOptions::from_environment() {
  CullOptions o;
  if (const char* v = std::getenv("CSGEVAL_CULL_LEAF")) o.leaf_triangles = uint32_t(std::atoi(v));
  if (const char* v = std::getenv("CSGEVAL_CULL_BUDGET")) o.nodes_per_triangle = uint32_t(std::atoi(v));
  if (const char* v = std::getenv("CSGEVAL_CULL_WORK")) o.work_per_triangle = uint32_t(std::atoi(v));
  if (const char* v = std::getenv("CSGEVAL_CULL_GAIN")) o.gain = std::atof(v);
  return o;
}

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

CullTree build_cull_tree(const Soup& soup, const BooleanFormula& formula, const CullOptions& options,
                         const CullPreviewCheck& go_on) {
  Builder builder(soup, options);
  builder.work_limit_ = size_t(options.work_per_triangle) * soup.triangles.size() + options.work_bonus + 100000;
  std::unique_ptr<Built> root;
  if (go_on) {
    builder.stop_depth_ = options.preview_depth;
    root = builder.build(builder.root_task(formula));
    if (!go_on(CullPreviewMaker::make(*root, soup.triangles.size())))
      throw CullingFailed("the tree's first levels show that culling would not pay");
    builder.stop_depth_ = UINT32_MAX;
    build_frontier(builder, root);
  } else {
    root = builder.build(builder.root_task(formula));
  }

  CullTree tree;
  std::vector<Drops> dropped_at;
  std::vector<LeafExtra> extras;
  flatten(*root, tree, dropped_at, extras);
  root.reset();
  resolve_plane_leaves(soup, tree, extras);
  std::vector<std::pair<uint32_t, Box3>> drops;
  for (const Drops& d : dropped_at)
    for (uint32_t t : d.leaf < 0 ? d.triangles : extras[size_t(d.leaf)].dropped) drops.push_back({t, d.box});
  for (const LeafExtra& e : extras) tree.stats.plane_leaves += e.plane != nullptr;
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

std::optional<Vec3> point_in_box(const Box3& b, int attempt) {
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

}  // namespace csgeval::arrangement
