// surface() from a .dat or PNG heightmap as OpenSCAD 2021.01's surface.cc: four triangles per
// cell around the cell's mean height, side walls down to min - 1, one bottom polygon.
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "engine/geometry/imports.hpp"

namespace csgeval::geometry {

namespace {

// read_dat: rows of numbers, '#' comment lines skipped.
std::map<std::pair<int, int>, double> dat_heightmap(const std::string& bytes, const std::string& name) {
  std::istringstream stream(bytes);
  std::map<std::pair<int, int>, double> data;
  int lines = 0;
  std::string line;
  bool stop = false;
  while (!stop && !stream.eof()) {
    line.clear();
    while (!stream.eof() && (line.empty() || line[0] == '#')) {
      std::getline(stream, line);
      const size_t b = line.find_first_not_of(" \t\r\n");
      line = b == std::string::npos ? std::string() : line.substr(b, line.find_last_not_of(" \t\r\n") - b + 1);
    }
    if (line.empty() && stream.eof()) break;
    std::istringstream tokens(line);
    tokens.imbue(std::locale::classic());
    int col = 0;
    for (std::string tok; tokens >> tok;) {
      std::istringstream num(tok);
      num.imbue(std::locale::classic());
      double v;
      if (!(num >> v) || num.peek() != std::char_traits<char>::eof()) {
        if (!stream.eof())
          throw ImportFailure("Illegal value in '" + name + "': '" + tok + "' in line " + std::to_string(lines + 1));
        stop = true;
        break;
      }
      data[{lines, col++}] = v;
    }
    lines++;
  }
  return data;
}

}  // namespace

PolySet import_surface(const std::filesystem::path& file, bool center, bool invert, int convexity) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream.good()) throw MissingFile("Can't open DAT file '" + file.string() + "'");
  const std::string bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  const std::string name = std::filesystem::absolute(file).lexically_normal().string();
  std::map<std::pair<int, int>, double> data = is_png(bytes) ? png_heightmap(bytes, invert, name) : dat_heightmap(bytes, name);
  PolySet p;
  p.convexity = convexity;
  int rows = 0, columns = 0;
  double min_val = 0;
  for (const auto& [key, v] : data) {
    rows = std::max(rows, key.first + 1);
    columns = std::max(columns, key.second + 1);
    min_val = std::min(v - 1, min_val);
  }
  auto at = [&](int i, int j) { return data[{i, j}]; };  // missing cells read as 0 (std::map [])
  const double ox = center ? -(columns - 1) / 2.0 : 0;
  const double oy = center ? -(rows - 1) / 2.0 : 0;
  auto tri = [&](Vec3 a, Vec3 b, Vec3 c) {
    p.begin_polygon();
    p.append_vertex(a), p.append_vertex(b), p.append_vertex(c);
  };
  for (int i = 1; i < rows; ++i)
    for (int j = 1; j < columns; ++j) {
      const double v1 = at(i - 1, j - 1), v2 = at(i - 1, j), v3 = at(i, j - 1), v4 = at(i, j);
      const double vx = (v1 + v2 + v3 + v4) / 4;
      const Vec3 mid{ox + j - 0.5, oy + i - 0.5, vx};
      tri({ox + j - 1, oy + i - 1, v1}, {ox + j, oy + i - 1, v2}, mid);
      tri({ox + j, oy + i - 1, v2}, {ox + j, oy + i, v4}, mid);
      tri({ox + j, oy + i, v4}, {ox + j - 1, oy + i, v3}, mid);
      tri({ox + j - 1, oy + i, v3}, {ox + j - 1, oy + i - 1, v1}, mid);
    }
  auto quad = [&](bool insert, Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
    p.begin_polygon();
    for (const Vec3& v : {a, b, c, d}) insert ? p.insert_vertex(v) : p.append_vertex(v);
  };
  for (int i = 1; i < rows; ++i) {
    quad(false, {ox + 0, oy + i - 1, min_val}, {ox + 0, oy + i - 1, at(i - 1, 0)}, {ox + 0, oy + i, at(i, 0)},
         {ox + 0, oy + i, min_val});
    quad(true, {ox + columns - 1, oy + i - 1, min_val}, {ox + columns - 1, oy + i - 1, at(i - 1, columns - 1)},
         {ox + columns - 1, oy + i, at(i, columns - 1)}, {ox + columns - 1, oy + i, min_val});
  }
  for (int i = 1; i < columns; ++i) {
    quad(true, {ox + i - 1, oy + 0, min_val}, {ox + i - 1, oy + 0, at(0, i - 1)}, {ox + i, oy + 0, at(0, i)},
         {ox + i, oy + 0, min_val});
    quad(false, {ox + i - 1, oy + rows - 1, min_val}, {ox + i - 1, oy + rows - 1, at(rows - 1, i - 1)},
         {ox + i, oy + rows - 1, at(rows - 1, i)}, {ox + i, oy + rows - 1, min_val});
  }
  if (columns > 1 && rows > 1) {
    p.begin_polygon();
    for (int i = 0; i < columns - 1; ++i) p.insert_vertex({ox + i, oy + 0, min_val});
    for (int i = 0; i < rows - 1; ++i) p.insert_vertex({ox + columns - 1, oy + i, min_val});
    for (int i = columns - 1; i > 0; i--) p.insert_vertex({ox + i, oy + rows - 1, min_val});
    for (int i = rows - 1; i > 0; i--) p.insert_vertex({ox + 0, oy + i, min_val});
  }
  return p;
}

}  // namespace csgeval::geometry
