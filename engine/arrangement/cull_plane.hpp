// Coplanar stacks in the culling tree (cull_tree.hpp). 2.5D models put the faces of many operands
// in one plane (the tops of extruded parts, rotated copies of a plate): each such operand enters
// every box that plane crosses, so the tree alone keeps them all there and the arrangement
// overlays them all. In a box that an axis plane P crosses, where no kept triangle crosses P,
// an operand is constant on each side of P that none of its triangles reaches; when that makes
// the function constant on both sides, the box holds nothing of the result (equal values) or
// exactly P (different values), and there the faces of one operand lying in P throughout the
// box stand for it: the box's function becomes that operand's inside (or outside), and only its
// faces in P are kept. Neighbouring boxes must then share its cuts (resolve_plane_leaves).
//
// Every classification is exact: the sides' winding numbers are traced from the box's
// reference point through the box's kept triangles, and an operand's faces in P cover the box's
// part of P exactly where it has no other triangle in the box (it is closed).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "engine/arrangement/boolean_formula.hpp"
#include "engine/arrangement/cull_tree.hpp"
#include "engine/arrangement/soup.hpp"
#include "engine/arrangement/winding_vector.hpp"

namespace csgeval::arrangement {

// The axis a box of zero extent along it is flat on (a triangle lying in an axis plane), or -1.
int flat_axis(const Box3& triangle_box);

// Whether triangle t, which lies in an axis plane normal to `axis`, meets the closed box (that
// the plane crosses): not when the box's rectangle lies strictly outside one of its edges (exact
// orientations of the rectangle's corners). A plane test cannot separate the triangles of a
// stack, which would otherwise enter every box their bounding boxes meet.
bool meets_flat(const Soup& soup, uint32_t t, int axis, const Box3& box);

// The axis planes that triangles lie in, with how many do: stacks (of at least two operands'
// triangles) first, the most populated first, then the planes of one operand.
struct FlatPlane {
  int axis;
  double h;
  size_t triangles;
  bool stack;
};
std::vector<FlatPlane> flat_planes(const Soup& soup, std::span<const uint32_t> triangles,
                                   const std::vector<int8_t>& flat_axis_of);

// How many of the soup's triangles lie in stack planes (what reduce_by_plane may decide).
size_t stacked_triangles(const Soup& soup);

// A box's function decided by the plane x_axis = h: constant (`face` empty: every triangle
// dropped), or the inside or outside of operand `face`, whose triangles (all in the plane) are
// the only ones kept.
struct PlaneReduction {
  BooleanFormula formula;
  std::vector<uint32_t> kept, dropped;
  WindingVector winding;  // at the reference point, of the formula's operand
  std::optional<uint32_t> face;
};
// `triangles`: every triangle of the formula's operands that may meet `box` (ascending);
// `winding`: theirs at `reference`. nullopt when the plane does not decide the box.
std::optional<PlaneReduction> reduce_by_plane(const Soup& soup, std::span<const uint32_t> triangles,
                                              const BooleanFormula& formula, const Box3& box, Vec3 reference,
                                              const WindingVector& winding, int axis, double h);

// A leaf of the tree as it was before its reduction, and the reduction's plane and face operand.
struct PlaneLeaf {
  int axis = -1;
  double h = 0;
  uint32_t operand = 0;
  struct Full {
    std::vector<uint32_t> triangles, dropped;
    BooleanFormula formula;
    WindingVector winding;
  } full;
};

// A leaf's dropped triangles (recorded once its reduction is settled) and its reduction, if any.
struct LeafExtra {
  std::vector<uint32_t> dropped;
  std::unique_ptr<PlaneLeaf> plane;
};

// A reduced leaf keeps only its face operand's triangles in the plane; a neighbour across the
// plane that keeps other triangles there cuts them along the shared box face, and those cuts must
// be in the face operand's triangulation too (else the vertices on either side of the cut would
// differ). They are when the neighbour keeps the face operand as well (co-refined with its own
// there), or when both keep one of their face operands (kept outside the formula by the leaf it
// does not stand for). A leaf with a neighbour for which neither can be had gets its full task
// back. Deterministic: leaves in order, until nothing changes.
void resolve_plane_leaves(const Soup& soup, CullTree& tree, std::vector<LeafExtra>& extras);

}  // namespace csgeval::arrangement
