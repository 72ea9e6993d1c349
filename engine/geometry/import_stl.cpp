// STL as OpenSCAD 2021.01's import_stl.cc: binary when the size matches the facet count, else
// ASCII "solid" with one triangle per three vertex lines; a malformed vertex line is an error.
#include <cstdint>
#include <cstring>
#include <fstream>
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

// boost::lexical_cast<double>: the whole token must be a number (one stream per thread: making
// a stream and its locale per token cost more than the rest of the parse).
bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  thread_local std::istringstream in = [] {
    std::istringstream i;
    i.imbue(std::locale::classic());
    return i;
  }();
  in.clear();
  in.str(s);
  in >> out;
  return !in.fail() && in.peek() == std::char_traits<char>::eof();
}

// What the regular expressions OpenSCAD matches lines with find, written out (std::regex took
// half of an import's time). \s is the classic locale's space class.
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }

bool contains(const std::string& line, const char* word) { return line.find(word) != std::string::npos; }

// regex_search(line, "\s*vertex\s+([^\s]+)\s+([^\s]+)\s+([^\s]+)"): the first "vertex" that
// spaces and three tokens follow (a token is a maximal run of non-spaces, so the match at a
// given "vertex" is the only one there, and the leftmost match is at the first such "vertex").
bool vertex_tokens(const std::string& line, std::string (&token)[3]) {
  const size_t n = line.size();
  for (size_t p = line.find("vertex"); p != std::string::npos; p = line.find("vertex", p + 1)) {
    size_t q = p + 6;
    bool ok = true;
    for (int k = 0; ok && k < 3; ++k) {
      const size_t spaces = q;
      while (q < n && is_space(line[q])) ++q;
      const size_t start = q;
      while (q < n && !is_space(line[q])) ++q;
      ok = q > start && start > spaces;
      if (ok) token[k].assign(line, start, q - start);
    }
    if (ok) return true;
  }
  return false;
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
    std::string line, token[3];
    std::getline(f, line);
    int i = 0, lineno = 1;
    double v[3][3];
    while (std::getline(f, line)) {
      ++lineno;
      line = trim(line);
      if (line.empty() || contains(line, "solid") || contains(line, "facet") || contains(line, "endloop")) continue;
      if (contains(line, "outer loop")) {
        i = 0;
        continue;
      }
      if (i >= 3) throw ImportFailure("STL line " + std::to_string(lineno) + ", extra vertex line '" + line + "'");
      if (!vertex_tokens(line, token)) continue;
      for (int k = 0; k < 3; ++k)
        if (!parse_double(token[k], v[i][k]))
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
