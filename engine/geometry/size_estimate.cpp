#include "engine/geometry/size_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <system_error>

#include "engine/geometry/node_support.hpp"

namespace csgeval::geometry {

namespace {

double outline_vertex_count(const Polygon2d& p) {
  double n = 0;
  for (const Outline2d& o : p.outlines) n += double(o.vertices.size());
  return n;
}

// A wall of `steps` bands around every outline (two triangles per edge and band) and two caps.
Estimate swept(const Polygon2d& p, double steps) {
  const double v = outline_vertex_count(p);
  return triangles(2 * v * steps + 2 * v);
}

double bytes_in(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  return ec ? 0 : double(size);
}

std::string head_of(const std::filesystem::path& file, size_t n) {
  std::ifstream f(file, std::ios::binary);
  std::string head(n, '\0');
  f.read(head.data(), std::streamsize(n));
  head.resize(size_t(std::max<std::streamsize>(f.gcount(), 0)));
  return head;
}

uint32_t big_endian(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (size_t k = 0; k < 4; ++k) v = (v << 8) | uint8_t(s[at + k]);
  return v;
}

// Typical file bytes per triangle where the size is all there is to go by (a facet of ASCII STL;
// AMF's XML; 3MF's zipped XML; OFF's vertex and face lines): an estimate, not a bound.
double bytes_per_triangle(const std::string& extension) {
  if (extension == ".stl") return 256;  // ASCII
  if (extension == ".off") return 32;
  if (extension == ".amf") return 128;
  return 16;  // .3mf
}

}  // namespace

std::string describe_call(const Arguments& a, std::initializer_list<std::string_view> names) {
  return describe_call(a, std::vector<std::string_view>(names));
}

std::string describe_call(const Arguments& a, const std::vector<std::string_view>& names) {
  std::string out = a.node().name + "(";
  for (std::string_view n : names) {
    if (!a.defined(n)) continue;
    out += (out.back() == '(' ? "" : ", ") + std::string(n) + " = " + to_echo_string(*a.get(n));
  }
  return out + ")";
}

std::string describe_resolution(const Arguments& a, std::initializer_list<std::string_view> radii) {
  if (a.number("$fn", 0) > 0) return describe_call(a, {"$fn"});
  std::vector<std::string_view> names(radii);
  names.insert(names.end(), {"$fa", "$fs"});
  return describe_call(a, names);
}

Estimate sphere_size(double r, const Resolution& res) {
  if (!(r > 0) || std::isinf(r)) return {};
  const double f = fragments_from_r(r, res), rings = std::floor((f + 1) / 2);
  return triangles(2 * f * (rings - 1) + 2 * (f - 2));
}

Estimate cylinder_size(double r1, double r2, const Resolution& res) {
  const double f = fragments_from_r(std::fmax(r1, r2), res);
  return triangles(4 * f);
}

Estimate circle_size(double r, const Resolution& res) {
  if (!(r > 0) || std::isinf(r)) return {};
  return outline_vertices(fragments_from_r(r, res));
}

Estimate linear_extrude_size(const Polygon2d& polygon, const LinearExtrude& params) {
  if (params.height <= 0) return {};
  return swept(polygon, linear_extrude_slices(polygon, params));
}

Estimate rotate_extrude_size(const Polygon2d& polygon, const RotateExtrude& params) {
  double min_x = 0, max_x = 0;
  for (const Outline2d& o : polygon.outlines)
    for (const Vec2& v : o.vertices) min_x = std::fmin(min_x, v.x), max_x = std::fmax(max_x, v.x);
  const double f = std::fmax(std::floor(fragments_from_r(max_x - min_x, params.res) * std::abs(params.angle) / 360), 1);
  return swept(polygon, f);
}

Estimate import_size(const std::filesystem::path& file) {
  const std::string extension = lower_extension(file);
  const std::string head = head_of(file, 84);
  const double size = bytes_in(file);
  if (extension == ".stl" && !head.starts_with("solid")) return triangles(std::max(size - 84, 0.0) / 50);  // binary
  return triangles(size / bytes_per_triangle(extension));
}

Estimate surface_size(const std::filesystem::path& file) {
  const std::string head = head_of(file, 24);
  // A PNG's IHDR chunk comes first: width and height at bytes 16 and 20, big-endian. A small
  // file can declare a huge image.
  double cells = bytes_in(file) / 4;  // a .dat: a short number and a blank per cell
  if (head.size() == 24 && head.compare(1, 3, "PNG") == 0 && head.compare(12, 4, "IHDR") == 0)
    cells = double(big_endian(head, 16)) * double(big_endian(head, 20));
  return triangles(4 * cells);  // four triangles per cell (the walls and the bottom are fewer)
}

Estimate minkowski_size(const std::vector<std::vector<Vec3>>& a, const std::vector<std::vector<Vec3>>& b) {
  // One pair's sums are held at a time, with their hull; every pair's hull is kept for the union
  // (a hull of the sums of two convex parts: a few triangles per vertex of the two).
  Estimate e{0, "point sums", 0, false};
  double largest = 0, hull_triangles = 0;
  for (const auto& p : a)
    for (const auto& q : b) {
      const double sums = double(p.size()) * double(q.size());
      e.count += sums;
      largest = std::max(largest, sums);
      hull_triangles += std::min(2 * sums, 4 * double(p.size() + q.size()));
    }
  e.bytes = largest * kBytesPerHullPoint + hull_triangles * kBytesPerTriangle;
  return e;
}

Estimate minkowski_2d_size(const std::vector<const Polygon2d*>& operands) {
  double product = 1;
  for (const Polygon2d* p : operands)
    if (p) product *= std::max(outline_vertex_count(*p), 1.0);
  return outline_vertices(operands.size() > 1 ? product : 0);
}

Estimate offset_size(const Polygon2d& polygon, double delta, const Resolution& res) {
  // A round join turns each outline through a full circle at most twice over (convex and
  // reflex corners), in fragments_from_r(|delta|) steps per circle.
  const double steps = fragments_from_r(std::abs(delta), res);
  return outline_vertices(outline_vertex_count(polygon) + 2 * double(polygon.outlines.size()) * steps);
}

Estimate text_size(const std::string& text, double segments) {
  constexpr double kCurvesPerGlyph = 32;  // a typical glyph's quadratic and cubic pieces
  return outline_vertices(double(text.size()) * kCurvesPerGlyph * segments);
}

}  // namespace csgeval::geometry
