#include <cmath>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/primitives.hpp"

namespace csgeval::geometry {

void generate_circle(double r, int fragments, std::vector<Vec2>& out) {
  out.resize(fragments);
  for (int i = 0; i < fragments; ++i) {
    const double phi = (360.0 * i) / fragments;
    out[i] = {r * cos_degrees(phi), r * sin_degrees(phi)};
  }
}

// (fragments+1)/2 rings at polar angles 180*(i+0.5)/rings; a top polygon, triangle bands that
// zip neighbouring rings, and a bottom polygon (OpenSCAD's primitives.cc, SPHERE).
PolySet mesh_sphere(double r, const Resolution& res) {
  PolySet p;
  p.convex = Convexity::kConvex;
  if (!(r > 0) || std::isinf(r)) return p;
  const int fragments = get_fragments_from_r(r, res);
  const int rings = (fragments + 1) / 2;
  std::vector<std::vector<Vec2>> ring(rings);
  std::vector<double> ring_z(rings);
  for (int i = 0; i < rings; ++i) {
    const double phi = (180.0 * (i + 0.5)) / rings;
    const double rr = r * sin_degrees(phi);
    ring_z[i] = r * cos_degrees(phi);
    generate_circle(rr, fragments, ring[i]);
  }
  auto at = [&](int ri, int k) { return Vec3{ring[ri][k].x, ring[ri][k].y, ring_z[ri]}; };
  // Two polygons of `fragments` vertices and 2 * fragments triangles per band, sized exactly:
  // a model's spheres are all held until they become boolean operands.
  const size_t band_triangles = size_t(rings - 1) * 2 * size_t(fragments);
  p.points.reserve(2 * size_t(fragments) + 3 * band_triangles);
  p.offsets.reserve(3 + band_triangles);

  p.begin_polygon();
  for (int i = 0; i < fragments; ++i) p.append_vertex(at(0, i));

  for (int i = 0; i < rings - 1; ++i) {
    int r1i = 0, r2i = 0;
    while (r1i < fragments || r2i < fragments) {
      // Advance on the ring that is behind (ties go to the second ring), as OpenSCAD's gotos.
      const bool next_r1 = r2i >= fragments ||
                           (r1i < fragments && (double)r1i / fragments < (double)r2i / fragments);
      p.begin_polygon();
      if (next_r1) {
        const int r1j = (r1i + 1) % fragments;
        p.insert_vertex(at(i, r1i));
        p.insert_vertex(at(i, r1j));
        p.insert_vertex(at(i + 1, r2i % fragments));
        r1i++;
      } else {
        const int r2j = (r2i + 1) % fragments;
        p.append_vertex(at(i + 1, r2i));
        p.append_vertex(at(i + 1, r2j));
        p.append_vertex(at(i, r1i % fragments));
        r2i++;
      }
    }
  }

  p.begin_polygon();
  for (int i = 0; i < fragments; ++i) p.insert_vertex(at(rings - 1, i));
  return p;
}

}  // namespace csgeval::geometry
