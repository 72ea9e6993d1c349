// STL as OpenSCAD 2021.01's export_stl.cc writes it: ASCII "solid OpenSCAD_Model" with one facet
// per triangle and its unit normal to 6 significant digits ("0 0 0" when the corners are
// collinear; the corners to every bit, io/number_text.hpp), or binary with float32 normals and
// corners.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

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

// The text of every vertex, "x y z", formatted in chunks side by side.
class VertexTexts {
 public:
  explicit VertexTexts(const std::vector<Vec3>& points) : chunks_((points.size() >> kShift) + 1) {
    start_.resize(points.size());
    tbb::parallel_for(size_t(0), chunks_.size(), [&](size_t c) {
      std::string& text = chunks_[c];
      const size_t from = c << kShift, to = std::min(points.size(), (c + 1) << kShift);
      text.reserve((to - from) * 60);
      for (size_t v = from; v < to; ++v) {
        start_[v] = uint32_t(text.size());
        const Vec3& p = points[v];
        text.append(NumberText(p.x).view());
        text.push_back(' ');
        text.append(NumberText(p.y).view());
        text.push_back(' ');
        text.append(NumberText(p.z).view());
      }
    });
  }
  std::string_view operator[](size_t v) const {
    const std::string& text = chunks_[v >> kShift];
    const size_t end = (v + 1) & kMask && v + 1 < start_.size() ? start_[v + 1] : text.size();
    return std::string_view(text).substr(start_[v], end - start_[v]);
  }

 private:
  static constexpr size_t kShift = 13, kMask = (size_t(1) << kShift) - 1;
  std::vector<std::string> chunks_;
  std::vector<uint32_t> start_;  // within its chunk
};

// A normal component as OpenSCAD writes it (6 significant digits: only the vertices carry the
// geometry), -0 as 0.
void put_normal_component(std::string& out, double v) {
  if (v == 0) v = 0;
  char buf[32];
  out.append(buf, size_t(std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6).ptr - buf));
}

// Facets [from, to) into `out` (cleared first).
void format_facets(const TriangleMesh& mesh, const VertexTexts& vertices, size_t from, size_t to, std::string& out) {
  out.clear();
  for (size_t i = from; i < to; ++i) {
    const Triangle& t = mesh.triangles[i];
    const Vec3 n = unit_normal(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    out.append("  facet normal ");
    put_normal_component(out, n.x);
    out.push_back(' ');
    put_normal_component(out, n.y);
    out.push_back(' ');
    put_normal_component(out, n.z);
    out.append("\n    outer loop\n");
    for (int k = 0; k < 3; ++k) {
      out.append("      vertex ");
      out.append(vertices[t[k]]);
      out.push_back('\n');
    }
    out.append("    endloop\n  endfacet\n");
  }
}

}  // namespace

void write_ascii_stl(const TriangleMesh& mesh, std::ostream& out) {
  // Each vertex's coordinates are formatted once (a vertex is a corner of about six facets), and
  // the facets in blocks side by side, written in order: the same bytes as one facet after the
  // other, for a third of the numbers' formatting.
  const VertexTexts vertices(mesh.vertices);
  out.write("solid OpenSCAD_Model\n", 21);
  constexpr size_t kBlock = 4096, kWindow = 16;  // facets per block, blocks formatted at a time
  const size_t n = mesh.triangles.size();
  std::vector<std::string> blocks(kWindow);
  for (size_t first = 0; first < n; first += kBlock * kWindow) {
    const size_t count = std::min(kWindow, (n - first + kBlock - 1) / kBlock);
    tbb::parallel_for(size_t(0), count, [&](size_t b) {
      const size_t from = first + b * kBlock;
      format_facets(mesh, vertices, from, std::min(n, from + kBlock), blocks[b]);
    });
    for (size_t b = 0; b < count; ++b) out.write(blocks[b].data(), std::streamsize(blocks[b].size()));
  }
  out.write("endsolid OpenSCAD_Model\n", 24);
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
