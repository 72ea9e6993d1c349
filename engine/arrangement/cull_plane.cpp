#include "engine/arrangement/cull_plane.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "engine/arrangement/box_intersection.hpp"
#include "engine/arrangement/segment_trace.hpp"
#include "engine/arrangement/triangle_box.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

int flat_axis(const Box3& b) {
  for (int k = 0; k < 3; ++k)
    if (b.lo[k] == b.hi[k]) return k;
  return -1;
}

bool meets_flat(const Soup& soup, uint32_t t, int k, const Box3& box) {
  const int u = (k + 1) % 3, v = (k + 2) % 3;
  Vec3 c[3] = {soup.corner(t, 0), soup.corner(t, 1), soup.corner(t, 2)};
  const Sign turn = kernel::orient2d(c[0], c[1], c[2], k);
  if (turn == Sign::Zero) return true;
  for (int e = 0; e < 3; ++e) {
    bool outside = true;
    for (int corner = 0; corner < 4 && outside; ++corner) {
      Vec3 q = c[0];
      q[u] = corner & 1 ? box.hi[u] : box.lo[u];
      q[v] = corner & 2 ? box.hi[v] : box.lo[v];
      outside = kernel::orient2d(c[e], c[(e + 1) % 3], q, k) == -turn;
    }
    if (outside) return false;
  }
  return true;
}

std::vector<FlatPlane> flat_planes(const Soup& soup, std::span<const uint32_t> triangles,
                                   const std::vector<int8_t>& flat_axis_of) {
  struct InPlane {
    int axis;
    double h;
    uint32_t operand;
    bool operator<(const InPlane& o) const {
      return axis != o.axis ? axis < o.axis : h != o.h ? h < o.h : operand < o.operand;
    }
  };
  std::vector<InPlane> in_plane;
  for (uint32_t tri : triangles)
    if (const int k = flat_axis_of[tri]; k >= 0) in_plane.push_back({k, soup.corner(tri, 0)[k], soup.triangles[tri].operand});
  std::sort(in_plane.begin(), in_plane.end());
  std::vector<FlatPlane> out;
  for (size_t i = 0; i < in_plane.size();) {
    size_t j = i;
    bool several = false;
    while (j < in_plane.size() && in_plane[j].axis == in_plane[i].axis && in_plane[j].h == in_plane[i].h) {
      several |= in_plane[j].operand != in_plane[i].operand;
      ++j;
    }
    out.push_back({in_plane[i].axis, in_plane[i].h, j - i, several});
    i = j;
  }
  std::stable_sort(out.begin(), out.end(), [](const FlatPlane& a, const FlatPlane& b) {
    return a.stack != b.stack ? a.stack : a.triangles > b.triangles;
  });
  return out;
}

size_t stacked_triangles(const Soup& soup) {
  std::vector<int8_t> axis(soup.triangles.size());
  std::vector<uint32_t> all(soup.triangles.size());
  for (uint32_t t = 0; t < soup.triangles.size(); ++t) {
    axis[t] = int8_t(flat_axis(triangle_box(soup, t)));
    all[t] = t;
  }
  size_t n = 0;
  for (const FlatPlane& p : flat_planes(soup, all, axis)) n += p.stack ? p.triangles : 0;
  return n;
}

std::optional<PlaneReduction> reduce_by_plane(const Soup& soup, std::span<const uint32_t> triangles,
                                              const BooleanFormula& formula, const Box3& box, Vec3 reference,
                                              const WindingVector& winding, int k, double h) {
  if (!(box.lo[k] < h && h < box.hi[k])) return std::nullopt;
  // Per operand (in runs: triangles ascend): whether it reaches below and above P.
  struct Reach {
    uint32_t operand;
    bool below = false, above = false;
  };
  std::vector<Reach> reach;
  for (uint32_t tri : triangles) {
    const uint32_t op = soup.triangles[tri].operand;
    if (reach.empty() || reach.back().operand != op) reach.push_back({op});
    double lo = INFINITY, hi = -INFINITY;
    for (int c = 0; c < 3; ++c) {
      lo = std::min(lo, soup.corner(tri, c)[k]);
      hi = std::max(hi, soup.corner(tri, c)[k]);
    }
    if (lo < h && hi > h) return std::nullopt;  // crosses P
    reach.back().below |= lo < h;
    reach.back().above |= hi > h;
  }
  const auto reach_of = [&](uint32_t op) -> const Reach& {
    return *std::lower_bound(reach.begin(), reach.end(), op,
                             [](const Reach& r, uint32_t o) { return r.operand < o; });
  };
  // The winding numbers at a point on each side, traced from the reference point.
  WindingVector side_winding[2];
  for (int side = 0; side < 2; ++side) {
    Box3 half = box;
    (side == 0 ? half.hi[k] : half.lo[k]) = h;
    bool found = false;
    for (int attempt = 0; attempt < 16 && !found; ++attempt) {
      const std::optional<Vec3> q = point_in_box(half, attempt + 97);
      if (!q) break;
      WindingVector change;
      if (trace_segment(soup, triangles, TracePoint{reference}, TracePoint{*q}, change) != Trace::Counted)
        continue;
      side_winding[side] = winding;
      side_winding[side].add(change);
      found = true;
    }
    if (!found) return std::nullopt;
  }
  const auto inside = [&](int side, uint32_t op) { return side_winding[side][op] != 0; };
  BooleanFormula f[2];
  for (int side = 0; side < 2; ++side) {
    f[side] = formula.fold([&](uint32_t op) {
      const Reach& r = reach_of(op);
      return (side == 0 ? r.below : r.above) ? -1 : int(inside(side, op));
    });
    if (!f[side].is_constant()) return std::nullopt;
  }
  PlaneReduction out;
  if (f[0].constant_value() == f[1].constant_value()) {
    out.formula = f[0];
    out.dropped.assign(triangles.begin(), triangles.end());
    return out;
  }
  // The first operand lying in P throughout the box whose inside flag changes across it.
  std::optional<uint32_t> face;
  for (const Reach& r : reach)
    if (!r.below && !r.above && inside(0, r.operand) != inside(1, r.operand)) {
      face = r.operand;
      break;
    }
  if (!face) return std::nullopt;
  using Node = BooleanFormula::Node;
  std::vector<Node> nodes{Node{BooleanFormula::Op::kLeaf, 0, *face}};
  if (inside(0, *face) != f[0].constant_value()) nodes.push_back(Node{BooleanFormula::Op::kComplement, 1, 0});
  out.formula = BooleanFormula(std::move(nodes));
  for (uint32_t tri : triangles) (soup.triangles[tri].operand == *face ? out.kept : out.dropped).push_back(tri);
  out.winding.add_entry(*face, winding[*face]);
  out.face = face;
  return out;
}

namespace {

// The leaves whose closed boxes meet `box`.
void leaves_meeting(const CullTree& tree, const Box3& box, std::vector<uint32_t>& out) {
  out.clear();
  std::vector<uint32_t> stack{0};
  while (!stack.empty()) {
    const CullTree::Node& node = tree.nodes[stack.back()];
    stack.pop_back();
    if (!boxes_intersect(node.box, box)) continue;
    if (node.axis < 0) out.push_back(node.leaf);
    else stack.insert(stack.end(), {node.child[0], node.child[1]});
  }
}

// Whether the leaf keeps a triangle of operand `op` (its triangles ascend; operands are runs).
bool keeps_operand(const Soup& soup, const CullTree::Leaf& leaf, uint32_t op) {
  const auto it = std::lower_bound(leaf.triangles.begin(), leaf.triangles.end(), op,
                                   [&](uint32_t t, uint32_t o) { return soup.triangles[t].operand < o; });
  return it != leaf.triangles.end() && soup.triangles[*it].operand == op;
}

// Moves the triangles of operand `op` that lie in the plane x_axis = h from a reduced leaf's full
// task into the leaf (kept, not in its formula); false when there are none.
bool share_operand(const Soup& soup, CullTree::Leaf& leaf, LeafExtra& extra, int axis, double h, uint32_t op) {
  std::vector<uint32_t> add;
  for (uint32_t t : extra.plane->full.triangles) {
    if (soup.triangles[t].operand != op) continue;
    bool in = true;
    for (int c = 0; c < 3; ++c) in &= soup.corner(t, c)[axis] == h;
    if (in) add.push_back(t);
  }
  if (add.empty()) return false;
  std::sort(add.begin(), add.end());
  std::vector<uint32_t> merged;
  std::merge(leaf.triangles.begin(), leaf.triangles.end(), add.begin(), add.end(), std::back_inserter(merged));
  leaf.triangles = std::move(merged);
  std::erase_if(extra.dropped, [&](uint32_t t) { return std::binary_search(add.begin(), add.end(), t); });
  return true;
}

}  // namespace

void resolve_plane_leaves(const Soup& soup, CullTree& tree, std::vector<LeafExtra>& extras) {
  std::vector<uint32_t> near;
  for (bool changed = true; changed;) {
    changed = false;
    for (uint32_t l = 0; l < tree.leaves.size(); ++l) {
      if (!extras[l].plane) continue;
      const PlaneLeaf& p = *extras[l].plane;
      leaves_meeting(tree, tree.leaves[l].box, near);
      bool settled = true;
      for (uint32_t n : near) {
        const CullTree::Leaf& other = tree.leaves[n];
        if (n == l || other.formula.is_constant()) continue;
        if (!(other.box.lo[p.axis] < p.h && p.h < other.box.hi[p.axis])) continue;
        if (keeps_operand(soup, other, p.operand)) continue;
        if (extras[n].plane && keeps_operand(soup, tree.leaves[l], extras[n].plane->operand)) continue;
        if (extras[n].plane &&
            (share_operand(soup, tree.leaves[l], extras[l], p.axis, p.h, extras[n].plane->operand) ||
             share_operand(soup, tree.leaves[n], extras[n], p.axis, p.h, p.operand))) {
          changed = true;
          continue;
        }
        settled = false;
        break;
      }
      if (settled) continue;
      CullTree::Leaf& leaf = tree.leaves[l];
      PlaneLeaf::Full& full = extras[l].plane->full;
      leaf.triangles = std::move(full.triangles);
      std::sort(leaf.triangles.begin(), leaf.triangles.end());
      leaf.formula = std::move(full.formula);
      leaf.winding = std::move(full.winding);
      extras[l].dropped = std::move(full.dropped);
      extras[l].plane.reset();
      changed = true;
    }
  }
}

}  // namespace csgeval::arrangement
