#include "engine/arrangement/cells.hpp"

#include <gmpxx.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "engine/arrangement/nesting.hpp"
#include "engine/arrangement/radial_sort.hpp"
#include "engine/mesh/union_find.hpp"
#include "kernel/interval.hpp"

namespace csgeval::arrangement {

using kernel::Interval;
using kernel::Sign;

namespace {

uint32_t side_index(uint32_t patch, bool front) { return 2 * patch + (front ? 0 : 1); }

// The patch side that faces the +n side of a fan entry (n: the normal of (a, b, c), i.e. the
// face's normal when it runs a -> b).
uint32_t positive_side(const std::vector<ArrangementFace>& faces, const FanEntry& e) {
  const ArrangementFace& f = faces[e.face];
  bool face_front = e.forward;
  return side_index(f.patch, face_front != f.flipped);
}
uint32_t negative_side(const std::vector<ArrangementFace>& faces, const FanEntry& e) {
  return positive_side(faces, e) ^ 1u;
}

// 6 x the signed volume enclosed by each patch in its orientation, relative to `origin`, in
// double precision from the vertices' box centres, with a bound on its error: each face's
// determinant is off by at most 16 eps m^3 (m bounds |p - origin|) plus 7 m^2 w (w bounds the
// boxes' half widths); a sum of n terms adds at most n eps times the sum of their magnitudes.
struct ApproximateVolume {
  double value = 0, error = 0, magnitude = 0;  // magnitude: sum of |terms|
  size_t terms = 0;
  void add(double term, double term_error) {
    value += term;
    error += term_error;
    magnitude += std::fabs(term);
    ++terms;
  }
  double bound() const { return error + double(terms + 1) * 0x1p-52 * magnitude + 0x1p-1070; }
};

// Vertex box centres relative to the origin, and the largest |coordinate| + half width and
// half width of each, gathered once in vertex order: the volume pass then reads 32 bytes per
// face corner instead of a whole lazy point (most of its cost was cache misses).
struct VertexCentres {
  std::vector<Vec3> c;
  std::vector<double> m, w;
  VertexCentres(const Arrangement& arr, Vec3 origin) : c(arr.vertices.size()), m(c.size()), w(c.size()) {
    for (size_t v = 0; v < c.size(); ++v) {
      const auto& box = arr.vertices[v].box();
      double mv = 0, wv = 0;
      for (int k = 0; k < 3; ++k) {
        double half = 0.5 * (box.c[k].hi - box.c[k].lo);
        c[v][k] = box.c[k].mid() - origin[k];
        mv = std::max(mv, std::fabs(c[v][k]) + half);
        wv = std::max(wv, half);
      }
      m[v] = mv;
      w[v] = wv;
    }
  }
};

// Every patch's volume in one pass over the faces in index order (the faces' memory is read
// once, in order; only the small vertex arrays are gathered).
std::vector<ApproximateVolume> patch_volumes(const Arrangement& arr, const VertexCentres& vc) {
  std::vector<ApproximateVolume> v(arr.patches.size());
  for (const ArrangementFace& face : arr.faces) {
    const Vec3 &a = vc.c[face.v[0]], &b = vc.c[face.v[1]], &c = vc.c[face.v[2]];
    double m = std::max({vc.m[face.v[0]], vc.m[face.v[1]], vc.m[face.v[2]]});
    double w = std::max({vc.w[face.v[0]], vc.w[face.v[1]], vc.w[face.v[2]]});
    double det = dot(a, cross(b, c));
    v[face.patch].add(face.flipped ? -det : det, 16 * 0x1p-53 * m * m * m + 7 * m * m * w + 0x1p-1070);
  }
  return v;
}

mpq_class exact_patch_volume(const Arrangement& arr, const Patch& p) {
  mpq_class sum = 0;
  for (uint32_t f : p.faces) {
    const ArrangementFace& face = arr.faces[f];
    mpq_class c[3][3];
    for (int i = 0; i < 3; ++i) {
      const kernel::ExactPoint3& e = arr.vertices[face.v[i]].exact();
      for (int k = 0; k < 3; ++k) c[i][k] = kernel::coordinate(e, k);
    }
    mpq_class det = c[0][0] * (c[1][1] * c[2][2] - c[1][2] * c[2][1]) - c[0][1] * (c[1][0] * c[2][2] - c[1][2] * c[2][0]) +
                    c[0][2] * (c[1][0] * c[2][1] - c[1][1] * c[2][0]);
    sum += face.flipped ? mpq_class(-det) : det;
  }
  return sum;
}

// The unbounded cell of each component: the one whose boundary, oriented away from it,
// encloses negative volume.
std::vector<uint32_t> outer_cells(const Arrangement& arr, uint32_t components) {
  Vec3 origin = arr.soup->vertices.empty() ? Vec3{} : arr.soup->vertices.front();
  std::vector<ApproximateVolume> cell_vol(arr.cells.size());
  std::vector<ApproximateVolume> volumes = patch_volumes(arr, VertexCentres(arr, origin));
  for (size_t p = 0; p < arr.patches.size(); ++p) {
    const Patch& patch = arr.patches[p];
    cell_vol[patch.back_cell].add(volumes[p].value, volumes[p].bound());
    cell_vol[patch.front_cell].add(-volumes[p].value, volumes[p].bound());
  }
  std::vector<std::vector<uint32_t>> cells_of(components);
  for (uint32_t c = 0; c < arr.cells.size(); ++c) cells_of[arr.cells[c].component].push_back(c);
  std::vector<uint32_t> outer(components);
  for (uint32_t comp = 0; comp < components; ++comp) {
    std::vector<uint32_t> negative, undecided;
    for (uint32_t c : cells_of[comp]) {
      double bound = cell_vol[c].bound();
      if (cell_vol[c].value < -bound) negative.push_back(c);
      if (std::fabs(cell_vol[c].value) <= bound) undecided.push_back(c);
    }
    // A bounded cell encloses positive volume, so exactly one cell of the component is
    // negative: when the doubles prove one, the undecided cells are bounded and need no
    // exact volume (thin cells of a large model, whose bound the model's size sets).
    if (negative.empty() && !undecided.empty()) {
      // Exact volumes for the undecided cells of this component.
      std::map<uint32_t, mpq_class> exact;
      for (uint32_t c : undecided) exact[c] = 0;
      for (const Patch& p : arr.patches) {
        bool b = exact.count(p.back_cell), f = exact.count(p.front_cell);
        if (!b && !f) continue;
        mpq_class v = exact_patch_volume(arr, p);
        if (b) exact[p.back_cell] += v;
        if (f) exact[p.front_cell] -= v;
      }
      for (auto& [c, v] : exact)
        if (sgn(v) < 0) negative.push_back(c);
    }
    if (negative.size() != 1) throw ArrangementError("a component without exactly one unbounded cell");
    outer[comp] = negative[0];
  }
  return outer;
}

// A point of a component that lies on no other: an unshared vertex (an input vertex when
// possible, or another at doubles: cheaper predicates), else the centroid of a face (components touch only at
// vertices, never inside a face).
LocatedPoint probe_point(const Arrangement& arr, const std::vector<uint32_t>& faces, const std::vector<char>& shared) {
  std::optional<uint32_t> best;
  for (uint32_t f : faces)
    for (uint32_t v : arr.faces[f].v) {
      if (shared[v]) continue;
      if (!best || (arr.vertices[v].has_doubles() && !arr.vertices[*best].has_doubles())) best = v;
    }
  if (best) return {arr.vertices[*best].box(), arr.vertices[*best].exact()};
  const ArrangementFace& face = arr.faces[faces.front()];
  kernel::ExactPoint3 m = kernel::centroid(arr.vertices[face.v[0]].exact(), arr.vertices[face.v[1]].exact(),
                                           arr.vertices[face.v[2]].exact());
  return {kernel::interval_point(m), m};
}

}  // namespace

void build_cells(Arrangement& arr, const EdgeFans& fans) {
  const uint32_t patch_count = uint32_t(arr.patches.size());
  UnionFind sides(2 * patch_count), components(patch_count);
  std::vector<uint32_t> nonmanifold;  // fans of more than two faces
  for (uint32_t i = 0; i < fans.fans.size(); ++i)
    if (fans.fans[i].end - fans.fans[i].begin > 2) nonmanifold.push_back(i);
  // Sorted side by side (each thread with its own cache of plane normals: the order does not
  // depend on it), the wedges then joined in fan order.
  std::vector<std::vector<FanEntry>> sorted_fans(nonmanifold.size());
  tbb::enumerable_thread_specific<std::optional<PlaneNormals>> normals;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nonmanifold.size(), 64), [&](const tbb::blocked_range<size_t>& r) {
    std::optional<PlaneNormals>& mine = normals.local();
    if (!mine) mine.emplace(*arr.soup);
    for (size_t i = r.begin(); i < r.end(); ++i)
      sorted_fans[i] = radial_sort(*mine, arr.vertices, arr.faces, fans, fans.fans[nonmanifold[i]]);
  });
  for (const std::vector<FanEntry>& sorted : sorted_fans) {
    for (size_t i = 0; i < sorted.size(); ++i) {
      const FanEntry &cur = sorted[i], &next = sorted[(i + 1) % sorted.size()];
      // The wedge from cur (counter-clockwise) to next: cur's +n side, next's -n side.
      sides.unite(positive_side(arr.faces, cur), negative_side(arr.faces, next));
      components.unite(arr.faces[cur.face].patch, arr.faces[next.face].patch);
    }
  }
  arr.stats.nonmanifold_edges = nonmanifold.size();
  std::vector<std::vector<FanEntry>>().swap(sorted_fans);

  // Number components and cells in order of first appearance (deterministic).
  std::vector<uint32_t> component_id(patch_count, ~0u), cell_id(2 * patch_count, ~0u);
  uint32_t next_component = 0;
  arr.cells.clear();
  for (uint32_t p = 0; p < patch_count; ++p) {
    uint32_t root = components.find(p);
    if (component_id[root] == ~0u) component_id[root] = next_component++;
    Patch& patch = arr.patches[p];
    patch.component = component_id[root];
    for (bool front : {true, false}) {
      uint32_t s = sides.find(side_index(p, front));
      if (cell_id[s] == ~0u) {
        cell_id[s] = uint32_t(arr.cells.size());
        arr.cells.push_back({patch.component, {}});
      }
      (front ? patch.front_cell : patch.back_cell) = cell_id[s];
    }
    if (patch.front_cell == patch.back_cell) throw ArrangementError("a patch with the same cell on both sides");
  }
  arr.component_count = next_component;
  arr.stats.components = next_component;
  if (patch_count == 0) return;

  // Winding numbers within each component, from its unbounded cell.
  std::vector<uint32_t> outer = outer_cells(arr, next_component);
  std::vector<std::vector<uint32_t>> cell_patches(arr.cells.size());
  for (uint32_t p = 0; p < patch_count; ++p) {
    cell_patches[arr.patches[p].front_cell].push_back(p);
    cell_patches[arr.patches[p].back_cell].push_back(p);
  }
  std::vector<char> known(arr.cells.size(), 0);
  for (uint32_t comp = 0; comp < next_component; ++comp) {
    std::vector<uint32_t> stack{outer[comp]};
    known[outer[comp]] = 1;
    while (!stack.empty()) {
      uint32_t c = stack.back();
      stack.pop_back();
      for (uint32_t p : cell_patches[c]) {
        const Patch& patch = arr.patches[p];
        bool from_back = patch.back_cell == c;
        uint32_t other = from_back ? patch.front_cell : patch.back_cell;
        WindingVector w = arr.cells[c].winding;
        w.add(patch.jump, from_back ? -1 : 1);  // w(front) = w(back) - jump
        if (known[other]) {
          if (!(arr.cells[other].winding == w)) throw ArrangementError("inconsistent winding numbers");
          continue;
        }
        arr.cells[other].winding = std::move(w);
        known[other] = 1;
        stack.push_back(other);
      }
    }
  }

  // Nesting: each component sees the others' winding numbers at one of its vertices.
  if (next_component < 2) return;
  std::vector<std::vector<uint32_t>> faces_of(next_component);
  for (uint32_t f = 0; f < arr.faces.size(); ++f) faces_of[arr.patches[arr.faces[f].patch].component].push_back(f);
  struct Bounds {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  };
  std::vector<Bounds> bounds(next_component);
  // Vertices on faces of two components (they touch there) cannot locate either.
  std::vector<uint32_t> vertex_component(arr.vertices.size(), ~0u);
  std::vector<char> shared(arr.vertices.size(), 0);
  for (uint32_t comp = 0; comp < next_component; ++comp)
    for (uint32_t f : faces_of[comp])
      for (uint32_t v : arr.faces[f].v) {
        if (vertex_component[v] != ~0u && vertex_component[v] != comp) shared[v] = 1;
        vertex_component[v] = comp;
        const auto& box = arr.vertices[v].box();
        for (int k = 0; k < 3; ++k) {
          bounds[comp].lo[k] = std::min(bounds[comp].lo[k], box.c[k].lo);
          bounds[comp].hi[k] = std::max(bounds[comp].hi[k], box.c[k].hi);
        }
      }
  std::vector<WindingVector> offset(next_component);
  // (Each component's probe traced side by side: thousands of components in a lattice.)
  tbb::parallel_for(uint32_t(0), next_component, [&](uint32_t c) {
    std::optional<LocatedPoint> probe;
    for (uint32_t d = 0; d < next_component; ++d) {
      if (d == c) continue;
      bool overlap = true;
      for (int k = 0; k < 3; ++k) overlap &= bounds[c].hi[k] >= bounds[d].lo[k] && bounds[c].lo[k] <= bounds[d].hi[k];
      if (!overlap) continue;
      if (!probe) probe = probe_point(arr, faces_of[c], shared);
      bool inside_box = true;
      for (int k = 0; k < 3; ++k)
        inside_box &= probe->box.c[k].hi >= bounds[d].lo[k] && probe->box.c[k].lo <= bounds[d].hi[k];
      if (!inside_box) continue;
      offset[c].add(winding_at(arr, *probe, faces_of[d]));
    }
  });
  for (Cell& cell : arr.cells) cell.winding.add(offset[cell.component]);
}

}  // namespace csgeval::arrangement
