// STL as OpenSCAD 2021.01's export_stl.cc writes it: ASCII "solid OpenSCAD_Model" with one facet
// per triangle and its unit normal ("0 0 0" when the corners are collinear), or binary with
// float32 normals and corners.
#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>

#include "engine/io/number_text.hpp"
#include "engine/io/write_mesh.hpp"

namespace csgeval::io {

namespace {

template <class V>
V unit_normal(const V& a, const V& b, const V& c) {
  const V u{b.x - a.x, b.y - a.y, b.z - a.z}, v{c.x - a.x, c.y - a.y, c.z - a.z};
  V n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
  const auto len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  if (!(len > 0) || !std::isfinite(len)) return V{0, 0, 0};
  return V{n.x / len, n.y / len, n.z / len};
}

struct Vec3f {
  float x, y, z;
};

void put_float(std::ostream& out, float f) {
  unsigned char b[4];
  std::memcpy(b, &f, 4);  // STL is little-endian, as every platform csgeval builds on
  out.write(reinterpret_cast<const char*>(b), 4);
}

void put_vec(std::ostream& out, const Vec3f& v) {
  put_float(out, v.x);
  put_float(out, v.y);
  put_float(out, v.z);
}

void put_u32(std::ostream& out, uint32_t n) {
  const char b[4] = {char(n & 0xff), char((n >> 8) & 0xff), char((n >> 16) & 0xff), char((n >> 24) & 0xff)};
  out.write(b, 4);
}

}  // namespace

void write_ascii_stl(const TriangleMesh& mesh, std::ostream& out) {
  // Facets are formatted into one buffer and written in large blocks: a stream insertion per
  // word cost more than the numbers' formatting.
  std::string buf = "solid OpenSCAD_Model\n";
  buf.reserve(1 << 17);
  auto put = [&](std::string_view text) { buf.append(text); };
  auto put_point = [&](const Vec3& p) {
    put(NumberText(p.x).view());
    buf.push_back(' ');
    put(NumberText(p.y).view());
    buf.push_back(' ');
    put(NumberText(p.z).view());
    buf.push_back('\n');
  };
  for (const Triangle& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    put("  facet normal ");
    put_point(unit_normal(a, b, c));
    put("    outer loop\n");
    for (const Vec3* p : {&a, &b, &c}) {
      put("      vertex ");
      put_point(*p);
    }
    put("    endloop\n  endfacet\n");
    if (buf.size() > (1 << 17) - 512) {
      out.write(buf.data(), std::streamsize(buf.size()));
      buf.clear();
    }
  }
  put("endsolid OpenSCAD_Model\n");
  out.write(buf.data(), std::streamsize(buf.size()));
}

void write_binary_stl(const TriangleMesh& mesh, std::ostream& out) {
  char header[80] = "csgeval Model\n";
  out.write(header, sizeof header);
  put_u32(out, uint32_t(mesh.triangles.size()));
  for (const Triangle& t : mesh.triangles) {
    std::array<Vec3f, 3> p;
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = mesh.vertices[t[k]];
      p[k] = {float(v.x), float(v.y), float(v.z)};
    }
    put_vec(out, unit_normal(p[0], p[1], p[2]));
    for (const Vec3f& v : p) put_vec(out, v);
    out.write("\0\0", 2);
  }
}

}  // namespace csgeval::io
