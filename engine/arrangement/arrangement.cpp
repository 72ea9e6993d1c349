#include "engine/arrangement/arrangement.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <chrono>
#include <algorithm>
#include <functional>
#include <cstdlib>
#include <optional>
#include <string>

#include "engine/arrangement/cells.hpp"
#include "engine/arrangement/corefine.hpp"
#include "engine/arrangement/cull_plane.hpp"
#include "engine/arrangement/cull_tree.hpp"
#include "engine/arrangement/culled_corefine.hpp"
#include "engine/arrangement/edge_fans.hpp"
#include "engine/arrangement/face_merge.hpp"
#include "engine/arrangement/operand_checks.hpp"
#include "engine/arrangement/patch_classification.hpp"
#include "engine/arrangement/patches.hpp"
#include "engine/arrangement/triangle_cull.hpp"

namespace csgeval::arrangement {

namespace {

// Nor when it dropped fewer than this share of the triangles anywhere (fractal_tree's 63
// arrangements: under 7%, culling gave back under 0.5% of the pairs; where it pays, as in gear,
// pirateship or beams, it drops 30-80%).
constexpr double kTouchedShare = 0.1;
// Nor, before the tree is built, when the full arrangement has fewer candidate pairs than this
// per triangle (pairs the broad phase's sieve kept, pair_filter.hpp: about two per intersecting
// pair): operands that cross only at their surfaces leave culling little to remove, and the tree
// alone then costs about what co-refining everything does. Measured one thread, whole models,
// 6 against 24: YAF_body4grommet (9.4 per triangle) 19.0 -> 6.7 s, Wheels_2 (7.4) 3.0 -> 1.3 s,
// vase_v2 (12.4) 1.7 -> 1.0 s; Round_Ducting (6.6, declined after its tree) 5.0 -> 5.7 s.
constexpr double kPairsPerTriangle = 6;
// Unless culling by whole triangles, declined there, still found part of the triangles' pairs
// decided (it keeps under kTreeAfterTrianglesShare of them) and the operands cross more than at
// their surfaces (over kTreePairsPerTriangle): the tree, which parts boxes finer than triangles,
// may then find much more, and its preview declines it where not. Measured one thread, whole
// models, each run beside the rule without this: Wheels_7 (3.7 pairs per triangle, whole
// triangles keep 0.73 of the pairs; the tree 0.26) 2.85 -> 2.20 s, Lego_Head_V3 (2.7, 0.52)
// 1.53 -> 1.34, Lego_Head_V4 (3.8, 0.53) 0.91 -> 0.68 (Manifold 0.41 s in the same run); declined
// by the preview at 0.03-0.1 s each: vase_v1 (5.6, 0.63), coin (3.6, 0.66), and without the
// second bound fibo_sphere_20 (1.3, 0.53), ball_joint (0.7, 0.60), fibo_bunny_difference_lowres
// (1.6, 0.63), hollow_ball_bunny (1.4, 0.73). Over the share (15 models: getriebe_07 1.00,
// motorcycle 0.91, flying_saucer_v3 0.83) no tree paid, and previews would cost 1.3 s in all.
constexpr double kTreeAfterTrianglesShare = 0.75;
constexpr double kTreePairsPerTriangle = 2.5;
// Nor for arrangements of fewer triangles than this: the tree's fixed costs outweigh what it can
// save (OpenSCAD/tree.csg's 64 nested unions of ~1200 triangles: 1.4 s of trees, all declined).
constexpr size_t kMinCulledTriangles = 2000;
// Unless they cross much in coplanar stacks (this share of the triangles lie in planes of
// several operands' faces): multi_rot_cube's 70 rotated cubes (840 triangles, 253 pairs per
// triangle, a third of them in their tops' and bottoms' planes) 3.0 -> 0.9 s culled;
// multi_rot_cube_rand20's 20 (240 triangles, 56 pairs per triangle) 0.18 -> 0.08 s, nasty_gear_0
// 0.48 -> 0.16 s, ujoint (1332 triangles, 13 pairs per triangle) 0.103 -> 0.087 s. Culling by
// whole triangles is taken first there when it pays (multi_rot_cube_rand20_inter: 0.07 s, the
// tree 0.09 s).
constexpr double kSmallPairsPerTriangle = 12;
constexpr double kStackedShare = 0.1;
constexpr size_t kMinStackedTriangles = 200;
// With coplanar stacks the full arrangement also overlays the stacks' faces, which the pairs do
// not count: a tree keeping up to this share of the full pairs together (not CullOptions::gain)
// still pays there (nasty_gear_2: 40 %, 1.08 -> 0.52 s; 14_LightSaber 0.43 -> 0.24 s; tape_dispenser,
// example022, madcat_arm a little; block, 0.07 s, a little slower).
constexpr double kStackedGain = 0.5;
// Nor when the tree's first 12 levels (CullOptions::preview_depth) still keep more than this
// share of the full pairs together: finishing a tree parted at most 2.7x more of them in the
// corpus (seven_sins_3 0.35 -> 0.13; gear 0.56 -> 0.24, the highest share among the 14 culled
// models), not enough to come under the gain. Trees declined or given up had cost 10 s over the
// corpus (one thread); 33 of the 58 models with such trees are over this share at 12 levels
// (camel 1.00, dragonbas 0.99, fractal_sierpinski_spiral 0.98, Round_Ducting 0.87, 50x50 0.83),
// and take 51.2 -> 47.2 s with the preview, outputs byte-identical.
constexpr double kPreviewTogether = 0.8;
// Culling by whole triangles (triangle_cull.hpp) is taken before the tree when it keeps fewer
// candidate pairs than kTriangleCullFirst of the full arrangement's, and where the tree declines
// when fewer than kTriangleCullGain; it is given up when tracing its groups' winding numbers
// would visit more triangles than kTraceVisitsPerPair per candidate pair and triangle.
constexpr double kTriangleCullGain = 0.5;
constexpr double kTriangleCullFirst = 0.25;
constexpr size_t kTraceVisitsPerPair = 16;

// Seconds since `t`, which is then reset to now.
double lap(std::chrono::steady_clock::time_point& t) {
  auto now = std::chrono::steady_clock::now();
  double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

// The soup and what is known of its operands. `claimed`: operands the caller says are clean;
// the others are clean when proven so.
struct Prepared {
  std::unique_ptr<Soup> soup;
  std::vector<bool> clean;
  bool all_closed = true;
  ArrangementStats stats;
  double seconds_pairs = 0;  // the full arrangement's candidate pairs, found deciding on culling
};

Prepared prepare(std::span<const TriangleMesh> operands, const std::vector<bool>& claimed) {
  Prepared p;
  auto t = std::chrono::steady_clock::now();
  p.soup = std::make_unique<Soup>(make_soup(operands));
  p.stats.input_triangles = p.soup->triangles.size();
  const std::vector<OperandFacts> facts = check_operands(*p.soup);
  p.clean.resize(facts.size());
  for (size_t i = 0; i < facts.size(); ++i) {
    p.clean[i] = facts[i].clean || (i < claimed.size() && claimed[i]);
    p.stats.clean_operands += p.clean[i];
    p.all_closed &= facts[i].closed;
  }
  p.stats.seconds_soup = lap(t);
  return p;
}

void take_corefinement(Arrangement& arr, Corefinement co, std::chrono::steady_clock::time_point& t) {
  arr.stats.seconds_corefine = lap(t);
  arr.stats.candidate_pairs = co.stats.candidate_pairs;
  arr.stats.intersecting_pairs = co.stats.intersecting_pairs;
  arr.stats.remeshed_triangles = co.stats.remeshed_triangles;
  arr.vertices = std::move(co.vertices);
  arr.faces = merge_faces(co.faces, uint32_t(arr.vertices.size()));
  arr.stats.faces = arr.faces.size();
  arr.stats.seconds_faces = lap(t);
}

// The full arrangement: closed surfaces, cells and winding numbers (Zhou 5).
Arrangement build_full(Prepared p, const PairList* pairs) {
  Arrangement arr;
  arr.stats = p.stats;
  arr.soup = std::move(p.soup);
  auto t = std::chrono::steady_clock::now();
  take_corefinement(arr, corefine(*arr.soup, p.clean, pairs), t);  // its faces go on return
  arr.stats.seconds_corefine += p.seconds_pairs;
  EdgeFans fans = build_edge_fans(arr.faces, uint32_t(arr.vertices.size()));
  check_closed(fans, arr.faces);
  arr.stats.seconds_fans = lap(t);
  arr.patches = build_patches(arr.faces, fans);
  arr.stats.seconds_patches = lap(t);
  build_cells(arr, fans);
  arr.stats.seconds_cells = lap(t);
  return arr;
}

// Culling by whole triangles, decided (triangle_cull.hpp): what it drops and the pairs it keeps.
struct TrianglePlan {
  TriangleCull cull;
  PairList kept;
  double share = 1;  // of the full arrangement's candidate pairs kept
};

std::optional<TrianglePlan> plan_triangle_culling(Prepared& p, const BooleanFormula& formula, const PairList& full_pairs) {
  auto t = std::chrono::steady_clock::now();
  const size_t budget = kTraceVisitsPerPair * (full_pairs.size() + p.soup->triangles.size());
  std::optional<TriangleCull> cull = cull_triangles(*p.soup, formula, full_pairs, budget);
  std::optional<TrianglePlan> plan;
  if (cull) {
    plan.emplace();
    plan->kept = kept_pairs(full_pairs, *cull);
    plan->share = double(plan->kept.size()) / double(std::max<size_t>(full_pairs.size(), 1));
    plan->cull = std::move(*cull);
  }
  p.stats.seconds_cull += lap(t);
  return plan;
}

// The arrangement culled by whole triangles, or nullopt when a patch cannot be classified;
// `p.soup` is then as it was.
std::optional<Arrangement> build_triangle_culled(Prepared& p, TrianglePlan plan, const BooleanFormula& formula) {
  auto t = std::chrono::steady_clock::now();
  Arrangement arr;
  arr.stats = p.stats;
  arr.stats.seconds_cull += p.seconds_pairs;
  take_corefinement(arr, corefine(*p.soup, p.clean, &plan.kept, &plan.cull.dead), t);
  PairList().swap(plan.kept);
  EdgeFans fans = build_edge_fans(arr.faces, uint32_t(arr.vertices.size()));
  arr.stats.seconds_fans = lap(t);
  arr.soup = std::move(p.soup);
  arr.patches = build_patches(arr.faces, fans, true);
  arr.stats.seconds_patches = lap(t);
  try {
    classify_culled_patches(arr, plan.cull, formula);
  } catch (const CullingFailed&) {
    p.soup = std::move(arr.soup);
    p.stats.seconds_cull += arr.stats.seconds_corefine + arr.stats.seconds_faces + arr.stats.seconds_fans +
                            arr.stats.seconds_patches + lap(t);
    return std::nullopt;
  }
  arr.stats.seconds_cells = lap(t);
  arr.stats.culled = arr.stats.culled_by_triangles = true;
  arr.stats.culled_triangles = plan.cull.dead_count;
  p.seconds_pairs = 0;
  return arr;
}

// The culled arrangement (cull_tree.hpp), or nullopt when culling would not pay (few pairs per
// triangle, or it leaves most of them: `full_pairs` then holds them) or meets a configuration it
// does not handle; `p.soup` is then as it was.
std::optional<Arrangement> try_culled(Prepared& p, const BooleanFormula& formula, const ArrangementOptions& options,
                                      PairList& full_pairs) {
  Soup& soup = *p.soup;
  const size_t triangles = soup.triangles.size(), vertices = soup.vertices.size();
  auto t = std::chrono::steady_clock::now();
  CullOptions cull = options.cull;
  // Culling by whole triangles is taken first when it keeps few pairs, and where the tree
  // declines when it keeps fewer than kTriangleCullGain of them.
  std::optional<TrianglePlan> plan;
  const auto by_triangles = [&](double gain) -> std::optional<Arrangement> {
    if (!plan || !(plan->share < gain || options.triangle_culling == TriangleCulling::kAlways)) return std::nullopt;
    std::optional<Arrangement> culled = build_triangle_culled(p, std::move(*plan), formula);
    plan.reset();
    if (culled) PairList().swap(full_pairs);
    return culled;
  };
  if (!options.always_cull) {
    full_pairs = candidate_pairs(soup, p.clean);
    p.seconds_pairs = lap(t);
    if (options.triangle_culling != TriangleCulling::kNever) plan = plan_triangle_culling(p, formula, full_pairs);
    if (std::optional<Arrangement> culled = by_triangles(kTriangleCullFirst)) return culled;
    t = std::chrono::steady_clock::now();
    const double per_triangle = double(full_pairs.size()) / double(std::max<size_t>(triangles, 1));
    if (per_triangle < kPairsPerTriangle) {
      if (std::optional<Arrangement> culled = by_triangles(kTriangleCullGain)) return culled;
      if (!plan || !(plan->share < kTreeAfterTrianglesShare) || per_triangle < kTreePairsPerTriangle)
        return std::nullopt;
    }
    // Coplanar stacks: the tree decides boxes by their planes (cull_plane.hpp), which pays
    // where the full arrangement would overlay them all.
    const bool stacked =
        triangles >= kMinStackedTriangles && double(stacked_triangles(soup)) >= kStackedShare * double(triangles);
    if (triangles < kMinCulledTriangles) {
      if (std::optional<Arrangement> culled = by_triangles(kTriangleCullGain)) return culled;
      if (!(stacked && per_triangle >= kSmallPairsPerTriangle)) return std::nullopt;
    }
    // The tree may then visit about as many (box, triangle) pairs as co-refining everything
    // tests, and keep more of them together (kStackedGain).
    if (stacked) {
      cull.work_bonus = full_pairs.size();
      cull.gain = std::max(cull.gain, kStackedGain);
    }
  }
  const auto cull_start = t;
  const auto culling_seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - cull_start).count();
  };
  Arrangement arr;
  arr.stats = p.stats;
  // Declined after the tree was built: the soup without the tree's wall triangles and vertices;
  // the time spent on the tree is still culling's.
  const auto decline = [&] {
    p.stats.seconds_cull += culling_seconds();
    soup.triangles.resize(triangles);
    soup.vertices.resize(vertices);
    return by_triangles(kTriangleCullGain);
  };
  try {
    const auto count_together = [&](const auto& tree) {
      return tbb::parallel_reduce(
          tbb::blocked_range<size_t>(0, full_pairs.size()), size_t(0),
          [&](const tbb::blocked_range<size_t>& r, size_t n) {
            for (size_t i = r.begin(); i < r.end(); ++i) n += tree.kept_together(full_pairs[i].first, full_pairs[i].second);
            return n;
          },
          std::plus<>());
    };
    // The tree's first levels keep pairs together that its finished leaves will part; but when
    // they part only a few, the finished tree will not part enough (kPreviewTogether).
    CullPreviewCheck go_on;
    if (!options.always_cull)
      go_on = [&](const CullPreview& preview) {
        const size_t together = count_together(preview);
        return double(together) <= kPreviewTogether * double(full_pairs.size());
      };
    const CullTree tree = build_cull_tree(soup, formula, cull, go_on);
    arr.stats.cull_leaves = tree.stats.leaves;
    arr.stats.cull_dead_leaves = tree.stats.dead_leaves;
    arr.stats.cull_plane_leaves = tree.stats.plane_leaves;
    arr.stats.kept_incidences = tree.stats.kept_incidences;
    arr.stats.culled_triangles = tree.stats.dropped_triangles;
    // Culling can remove only pairs with a triangle it dropped somewhere: when it touched few,
    // it would leave most pairs, and finding its pairs costs more than the full ones.
    size_t touched = 0;
    for (uint32_t tri = 0; tri < triangles; ++tri)
      touched += !tree.dropped_boxes(tri).empty() || tree.kept_leaves(tri).empty();
    if (!options.always_cull && double(touched) < kTouchedShare * double(triangles)) return decline();
    // The full pairs whose triangles some leaf keeps together bound the culled ones from above
    // (found for a fraction of what finding those costs): when even they are too many, stop.
    if (!options.always_cull) {
      const size_t together = count_together(tree);
      if (!(double(together) < cull.gain * double(full_pairs.size()))) return decline();
    }
    CulledCorefineStats cs;
    const auto worth_it = [&](size_t culled_pairs) {
      return options.always_cull || double(culled_pairs) < cull.gain * double(full_pairs.size());
    };
    // Culled: the full pairs were found to decide on culling, and are not needed further.
    arr.stats.seconds_cull = p.stats.seconds_cull + p.seconds_pairs + culling_seconds();
    t = std::chrono::steady_clock::now();
    std::optional<Corefinement> co = corefine_culled(soup, tree, p.clean, worth_it, &cs);
    if (!co) return decline();
    p.seconds_pairs = 0;
    PairList().swap(full_pairs);
    arr.stats.wall_segments = cs.wall_segments;
    take_corefinement(arr, std::move(*co), t);
    co.reset();
    EdgeFans fans = build_edge_fans(arr.faces, uint32_t(arr.vertices.size()));
    arr.stats.seconds_fans = lap(t);
    arr.soup = std::move(p.soup);
    arr.patches = build_patches(arr.faces, fans, true);
    arr.stats.seconds_patches = lap(t);
    classify_patches(arr, tree);
    arr.stats.seconds_cells = lap(t);
  } catch (const CullingFailed&) {
    p.stats.seconds_cull += culling_seconds();
    if (!p.soup) p.soup = std::move(arr.soup);
    p.soup->triangles.resize(triangles);
    p.soup->vertices.resize(vertices);
    // `full_pairs` were found on the soup as it is again (or were given up once culling went
    // ahead: then empty), so the full arrangement takes them as the declined paths do; the
    // triangles' plan was made on that soup too.
    return by_triangles(kTriangleCullGain);
  }
  arr.stats.culled = true;
  return arr;
}

// The caller's pairs (ArrangementOptions::only_pairs) as pairs of soup triangles, in the order
// corefine takes; pairs with a triangle the soup left out (degenerate) go.
PairList soup_pairs(const Soup& soup, std::span<const TriangleMesh> operands, const PairList& given) {
  std::vector<size_t> offset(operands.size() + 1, 0);
  for (size_t i = 0; i < operands.size(); ++i) offset[i + 1] = offset[i] + operands[i].triangles.size();
  std::vector<uint32_t> soup_of(offset.back(), ~0u);
  for (uint32_t s = 0; s < soup.triangles.size(); ++s)
    soup_of[offset[soup.triangles[s].operand] + soup.triangles[s].source] = s;
  PairList pairs;
  pairs.reserve(given.size());
  for (auto [a, b] : given) {
    const uint32_t t = soup_of.at(a), u = soup_of.at(b);
    if (t != ~0u && u != ~0u && t != u) pairs.push_back({std::min(t, u), std::max(t, u)});
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace

bool always_cull_from_environment() { return std::getenv("CSGEVAL_CULL_ALWAYS") != nullptr; }

TriangleCulling triangle_culling_from_environment() {
  const char* v = std::getenv("CSGEVAL_TRIANGLE_CULL");
  if (!v) return TriangleCulling::kAuto;
  const std::string s(v);
  return s == "always" ? TriangleCulling::kAlways : s == "never" ? TriangleCulling::kNever : TriangleCulling::kAuto;
}

Arrangement build_arrangement(std::span<const TriangleMesh> operands, const ArrangementOptions& options) {
  bool trusting = false;
  for (bool c : options.clean_operands) trusting |= c;
  try {
    Prepared p = prepare(operands, options.clean_operands);
    if (options.only_pairs) {
      const PairList given = soup_pairs(*p.soup, operands, *options.only_pairs);
      return build_full(std::move(p), &given);
    }
    PairList pairs;
    if (options.formula && !options.formula->is_constant() && p.all_closed && !std::getenv("CSGEVAL_NO_CULL"))
      if (std::optional<Arrangement> culled = try_culled(p, *options.formula, options, pairs))
        return std::move(*culled);
    return build_full(std::move(p), pairs.empty() ? nullptr : &pairs);
  } catch (const NotClosedError&) {
    if (!trusting) throw;
  } catch (const ArrangementError&) {
    if (!trusting) throw;
  }
  // An operand claimed clean was not (it had self-intersections or T-junctions): only what is
  // proven now.
  return build_full(prepare(operands, {}), nullptr);
}

}  // namespace csgeval::arrangement
