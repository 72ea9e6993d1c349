#include "engine/arrangement/patch_classification.hpp"

#include <tbb/parallel_for.h>

#include <array>
#include <cmath>
#include <functional>
#include <optional>

#include "engine/arrangement/face_points.hpp"
#include "engine/arrangement/segment_trace.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

using kernel::Sign;

namespace {

// The winding numbers on both sides of face f at its point of weights `w` (in the operands the
// leaf holding it depends on), or nullopt when that point's tracing is degenerate.
struct Sides {
  WindingVector front, back;
  uint32_t leaf;
};

std::optional<Sides> trace_face_point(const Arrangement& arr, const CullTree& tree, const ArrangementFace& f,
                                      FaceExact& fx, const std::array<unsigned, 3>& w) {
  const LazyPoint &a = arr.vertices[f.v[0]], &b = arr.vertices[f.v[1]], &c = arr.vertices[f.v[2]];
  const kernel::IntervalPoint3 qbox = face_point_box(a, b, c, w);
  std::optional<kernel::ExactPoint3> q;
  const std::function<const kernel::ExactPoint3&()> q_exact = [&]() -> const kernel::ExactPoint3& {
    if (!q) q = kernel::weighted_point(fx.vertex(0), fx.vertex(1), fx.vertex(2), w[0], w[1], w[2]);
    return *q;
  };
  const uint32_t l = tree.locate(qbox, q_exact);
  const CullTree::Leaf& leaf = tree.leaves[l];
  if (leaf.formula.is_constant()) return std::nullopt;
  const TracePoint end{{}, &qbox, &q_exact};
  TraceOptions options;
  options.end_plane = f.parent;
  // From the leaf's reference point, or, when that lies in the face's plane, from a point off
  // it whose winding numbers are traced first.
  Vec3 from = leaf.reference;
  WindingVector w_from = leaf.winding;
  Sign side = fx.side(from);
  for (int attempt = 0; side == Sign::Zero && attempt < 32; ++attempt) {
    const std::optional<Vec3> y = point_in_box(leaf.box, attempt + 211);
    if (!y) break;
    WindingVector change;
    if (trace_segment(*arr.soup, leaf.triangles, TracePoint{leaf.reference}, TracePoint{*y}, change) != Trace::Counted)
      continue;
    const Sign s = fx.side(*y);
    if (s == Sign::Zero) continue;
    from = *y;
    w_from = leaf.winding;
    w_from.add(change);
    side = s;
  }
  if (side == Sign::Zero) return std::nullopt;
  WindingVector change;
  if (trace_segment(*arr.soup, leaf.triangles, TracePoint{from}, end, change, options) != Trace::Counted)
    return std::nullopt;
  Sides s;
  s.leaf = l;
  WindingVector at = w_from;
  at.add(change);
  // jump = w(back) - w(front); the traced side is the reference point's.
  if (side == Sign::Positive) {
    s.front = at;
    s.back = std::move(at);
    s.back.add(f.jump);
  } else {
    s.back = at;
    s.front = std::move(at);
    s.front.add(f.jump, -1);
  }
  return s;
}

}  // namespace

void classify_patches(Arrangement& arr, const CullTree& tree) {
  std::vector<char> failed(arr.patches.size(), 0);
  tbb::parallel_for(size_t(0), arr.patches.size(), [&](size_t p) {
    Patch& patch = arr.patches[p];
    for (size_t i = 0; i < patch.faces.size() && i < 8; ++i) {
      const ArrangementFace& f = arr.faces[patch.faces[i]];
      FaceExact fx(arr, f);
      for (const auto& w : kFacePointWeights) {
        const std::optional<Sides> s = trace_face_point(arr, tree, f, fx, w);
        if (!s) continue;
        const BooleanFormula& formula = tree.leaves[s->leaf].formula;
        const bool front = formula.evaluate(s->front), back = formula.evaluate(s->back);
        // The face's sides in the patch's orientation.
        patch.front_inside = f.flipped ? back : front;
        patch.back_inside = f.flipped ? front : back;
        return;
      }
    }
    failed[p] = 1;
  });
  for (char f : failed)
    if (f) throw CullingFailed("a patch of the culled arrangement could not be classified");
  arr.classified = true;
}

}  // namespace csgeval::arrangement
