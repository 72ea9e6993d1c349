#include "engine/arrangement/patches.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <functional>
#include <numeric>

#include "engine/mesh/block_scan.hpp"
#include "engine/mesh/vertex_bucket_sort.hpp"

namespace csgeval::arrangement {

namespace {

// Disjoint sets of faces whose links carry a parity: whether a face is oriented opposite to
// its parent. Roots are the smallest face of their set (union by index: deterministic), and
// a sequential pass over the edges touches only these two small arrays, not the faces.
class OrientedSets {
 public:
  explicit OrientedSets(size_t n) : parent_(n), parity_(n, 0) { std::iota(parent_.begin(), parent_.end(), 0u); }

  // The root of x, and x's orientation relative to it; compresses the path.
  uint32_t find(uint32_t x, uint8_t& parity) {
    uint32_t r = x;
    uint8_t p = 0;
    while (parent_[r] != r) {
      p ^= parity_[r];
      r = parent_[r];
    }
    for (uint32_t y = x, py = p; parent_[y] != y;) {
      uint32_t next = parent_[y];
      uint8_t pn = uint8_t(py ^ parity_[y]);
      parent_[y] = r;
      parity_[y] = uint8_t(py);
      y = next;
      py = pn;
    }
    parity = p;
    return r;
  }
  // The same without compressing (read side by side once every join is made).
  uint32_t root(uint32_t x, uint8_t& parity) const {
    uint8_t p = 0;
    while (parent_[x] != x) {
      p ^= parity_[x];
      x = parent_[x];
    }
    parity = p;
    return x;
  }
  // Joins a and b with b's orientation = a's xor `relative`; false when they are joined
  // already with the other orientation (a non-orientable patch).
  bool join(uint32_t a, uint32_t b, uint8_t relative) {
    uint8_t pa, pb;
    uint32_t ra = find(a, pa), rb = find(b, pb);
    if (ra == rb) return (pa ^ pb) == relative;
    uint8_t link = uint8_t(pa ^ pb ^ relative);
    if (ra < rb) {
      parent_[rb] = ra;
      parity_[rb] = link;
    } else {
      parent_[ra] = rb;
      parity_[ra] = link;
    }
    return true;
  }

 private:
  std::vector<uint32_t> parent_;
  std::vector<uint8_t> parity_;
};

}  // namespace

std::vector<Patch> build_patches(std::vector<ArrangementFace>& faces, const EdgeFans& fans, bool open) {
  const uint32_t n = uint32_t(faces.size());
  OrientedSets sets(n);
  for (const EdgeFan& fan : fans.fans) {
    if (fan.end - fan.begin != 2) continue;
    const FanEntry &x = fans.entries[fan.begin], &y = fans.entries[fan.begin + 1];
    // Surfaces ending in the edge (culled ones) leave two faces that are not one surface.
    if (open && !faces[x.face].jump.cancels(faces[y.face].jump, x.forward == y.forward)) continue;
    // Consistent orientation runs the shared edge in opposite directions.
    if (!sets.join(x.face, y.face, x.forward == y.forward ? 1 : 0)) throw ArrangementError("non-orientable patch");
  }
  // Patches numbered by their smallest face, which keeps its orientation (as a flood fill
  // from it would) and is its set's root: roots numbered in index order. Faces listed in index
  // order. (Side by side: millions of faces.)
  std::vector<uint32_t> root(n);
  std::vector<char> is_root(n);
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, n, 4096), [&](const tbb::blocked_range<uint32_t>& r) {
    for (uint32_t f = r.begin(); f < r.end(); ++f) {
      uint8_t parity;
      root[f] = sets.root(f, parity);
      faces[f].flipped = parity != 0;
      is_root[f] = root[f] == f;
    }
  });
  std::vector<uint32_t> patch_of_root(n);
  const size_t patch_count = scan_flags(is_root, [&](size_t begin, size_t end, size_t rank) {
    for (size_t f = begin; f < end; ++f)
      if (is_root[f]) patch_of_root[f] = uint32_t(rank++);
  });
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, n, 4096), [&](const tbb::blocked_range<uint32_t>& r) {
    for (uint32_t f = r.begin(); f < r.end(); ++f) faces[f].patch = patch_of_root[root[f]];
  });
  const VertexBuckets<uint32_t> members = bucket_by_vertex_parallel<uint32_t>(
      uint32_t(patch_count), n,
      [&](size_t first, size_t last, auto emit) {
        for (size_t f = first; f < last; ++f) emit(faces[f].patch, uint32_t(f));
      },
      std::less<uint32_t>());
  std::vector<Patch> patches(patch_count);
  std::atomic<bool> varies{false};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, patch_count, 256), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t p = r.begin(); p < r.end(); ++p) {
      Patch& patch = patches[p];
      patch.faces.assign(members.items.begin() + members.start[p], members.items.begin() + members.start[p + 1]);
      patch.jump = faces[patch.faces.front()].jump;  // the root: not flipped
      // The jump, negated when flipped, equals the patch's.
      for (uint32_t f : patch.faces)
        if (!faces[f].jump.cancels(patch.jump, faces[f].flipped)) varies = true;
    }
  });
  if (varies) throw ArrangementError("winding jump varies within a patch");
  return patches;
}

}  // namespace csgeval::arrangement
