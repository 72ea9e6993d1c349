// Soup triangles that lie in one plane, under one name. Co-refinement names a point by the
// triangles whose planes make it (point_key.hpp), so a point on a plane that several triangles
// share -- the two halves of a box's face, translated copies' coplanar faces -- comes under
// several names, one per triangle its pairs happened to meet. Each re-triangulation then
// located the same point again and again through exact zero orientations, and the assembly
// constructed each name exactly to merge them (fractal_sierpinski_spiral: 104 k of its 198 k
// repeated points were an edge crossing two coplanar triangles; multi_rot_cube's were three
// planes named by the two halves of its faces). Renamed after one triangle per plane, they
// are one key.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/arrangement/point_key.hpp"
#include "engine/arrangement/soup.hpp"

namespace csgeval::arrangement {

class PlaneClasses {
 public:
  // Every triangle its own class: renames nothing.
  PlaneClasses() = default;
  // Classes among the triangles flagged in `member` (one flag per soup triangle), in the order
  // of their planes in double arithmetic. A triangle joins the class before it only when its
  // corners lie exactly in that one's plane; triangles of one plane whose planes look
  // different in double arithmetic (slivers), or that another plane within rounding of theirs
  // comes between, stay apart, which costs a repeated name, not a wrong one.
  PlaneClasses(const Soup& soup, const std::vector<char>& member);

  // The smallest triangle of t's class.
  uint32_t of(uint32_t t) const { return t < first_.size() ? first_[t] : t; }
  // The key with its triangles renamed after their classes: the same point.
  PointKey canonical(const PointKey& k) const;

 private:
  std::vector<uint32_t> first_;
};

}  // namespace csgeval::arrangement
