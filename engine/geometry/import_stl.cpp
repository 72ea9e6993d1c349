// STL as OpenSCAD 2021.01's import_stl.cc: binary when the size matches the facet count, else
// ASCII "solid" with one triangle per three vertex lines; a malformed vertex line is an error.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/geometry/imports.hpp"

namespace csgeval::geometry {
namespace {

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n\f\v");
  if (b == std::string::npos) return {};
  const size_t e = s.find_last_not_of(" \t\r\n\f\v");
  return s.substr(b, e - b + 1);
}

// boost::lexical_cast<double>: the whole token must be a number.
bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  std::istringstream in(s);
  in.imbue(std::locale::classic());
  in >> out;
  return !in.fail() && in.peek() == std::char_traits<char>::eof();
}

}  // namespace

PolySet import_stl(const std::filesystem::path& file) {
  std::ifstream f(file, std::ios::in | std::ios::binary | std::ios::ate);
  if (!f.good()) throw MissingFile("Can't open import file '" + file.string() + "'");
  PolySet p;
  const std::streamoff size = f.tellg();
  bool binary = false;
  f.seekg(80);
  if (f.good() && !f.eof()) {
    uint32_t facets = 0;
    f.read(reinterpret_cast<char*>(&facets), 4);
    if (f.good() && size == std::streamoff(80 + 4 + 50 * std::streamoff(facets))) binary = true;
  }
  f.clear();
  f.seekg(0);
  char head[5] = {};
  f.read(head, 5);
  if (!binary && f.good() && std::memcmp(head, "solid", 5) == 0) {
    static const std::regex sfe("solid|facet|endloop"), outer("outer loop");
    static const std::regex vertex(R"(\s*vertex\s+([^\s]+)\s+([^\s]+)\s+([^\s]+))");
    std::string line;
    std::getline(f, line);
    int i = 0, lineno = 1;
    double v[3][3];
    while (std::getline(f, line)) {
      ++lineno;
      line = trim(line);
      if (line.empty() || std::regex_search(line, sfe)) continue;
      if (std::regex_search(line, outer)) {
        i = 0;
        continue;
      }
      if (i >= 3) throw ImportFailure("STL line " + std::to_string(lineno) + ", extra vertex line '" + line + "'");
      std::smatch m;
      if (!std::regex_search(line, m, vertex)) continue;
      for (int k = 0; k < 3; ++k)
        if (!parse_double(m[k + 1].str(), v[i][k]))
          throw ImportFailure("STL line " + std::to_string(lineno) + ", can't parse vertex line '" + line + "'");
      if (++i == 3) {
        p.begin_polygon();
        for (auto& w : v) p.append_vertex({w[0], w[1], w[2]});
      }
    }
  } else if (binary) {
    f.clear();
    f.seekg(84);
    unsigned char facet[50];
    while (f.read(reinterpret_cast<char*>(facet), 50)) {
      float c[12];
      std::memcpy(c, facet, sizeof c);  // little-endian file, as on x86
      p.begin_polygon();
      for (int k = 1; k < 4; ++k) p.append_vertex({c[3 * k], c[3 * k + 1], c[3 * k + 2]});
    }
  } else if (size > 0) {
    throw ImportFailure("not an STL file: neither binary (size " + std::to_string(size) +
                        " does not match the facet count) nor ASCII (no 'solid' header)");
  }
  return p;
}

}  // namespace csgeval::geometry
