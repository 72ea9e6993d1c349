#include "engine/compile/same_boolean.hpp"

#include <bit>

namespace csgeval::compile {

namespace {

// One 64-bit word into the running hash (splitmix64's finalizer: every input bit reaches every
// output bit).
uint64_t mix(uint64_t h, uint64_t word) {
  uint64_t x = h ^ word;
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

uint64_t bits(double x) { return std::bit_cast<uint64_t>(x); }

uint64_t expression_hash(uint64_t h, const Expression& e) {
  h = mix(h, uint64_t(e.kind) << 32 | e.leaf);
  h = mix(h, e.operands.size());
  for (const Expression& o : e.operands) h = expression_hash(h, o);
  return h;
}

bool same_expression(const Expression& a, const Expression& b) {
  if (a.kind != b.kind || a.leaf != b.leaf || a.operands.size() != b.operands.size()) return false;
  for (size_t i = 0; i < a.operands.size(); ++i)
    if (!same_expression(a.operands[i], b.operands[i])) return false;
  return true;
}

bool same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
  if (a.vertices.size() != b.vertices.size() || a.triangles.size() != b.triangles.size()) return false;
  // Bit for bit (-0 is not 0 here: nothing to prove about how the engine treats the two).
  for (size_t v = 0; v < a.vertices.size(); ++v)
    for (int k = 0; k < 3; ++k)
      if (bits(a.vertices[v][k]) != bits(b.vertices[v][k])) return false;
  return a.triangles == b.triangles;
}

}  // namespace

uint64_t boolean_hash(const Compiled& c) {
  uint64_t h = mix(uint64_t(c.dimension), c.through_cgal);
  h = expression_hash(h, c.expression);
  h = mix(h, c.meshes.size());
  for (const TriangleMesh& m : c.meshes) {
    h = mix(h, m.vertices.size());
    for (const Vec3& p : m.vertices) h = mix(mix(mix(h, bits(p.x)), bits(p.y)), bits(p.z));
    h = mix(h, m.triangles.size());
    for (const Triangle& t : m.triangles) h = mix(mix(h, uint64_t(t[0]) << 32 | t[1]), t[2]);
  }
  return h;
}

bool same_boolean(const Compiled& a, const Compiled& b) {
  if (a.dimension != b.dimension || a.through_cgal != b.through_cgal || a.meshes.size() != b.meshes.size() ||
      !same_expression(a.expression, b.expression))
    return false;
  for (size_t i = 0; i < a.meshes.size(); ++i)
    if (!same_mesh(a.meshes[i], b.meshes[i])) return false;
  return true;
}

size_t leaf_triangles(const Compiled& c) {
  size_t n = 0;
  for (const TriangleMesh& m : c.meshes) n += m.triangles.size();
  return n;
}

}  // namespace csgeval::compile
