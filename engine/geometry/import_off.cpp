// OFF: vertices and faces as CGAL's Polyhedron reader keeps them (OpenSCAD 2021.01 reads OFF into
// a CGAL polyhedron and back); comments (#) and the optional "OFF" keyword as in the format.
#include <fstream>
#include <sstream>

#include "engine/geometry/imports.hpp"

namespace csgeval::geometry {

PolySet import_off(const std::filesystem::path& file) {
  std::ifstream f(file);
  if (!f.good()) throw MissingFile("Can't open import file '" + file.string() + "'");
  std::stringstream text;
  for (std::string line; std::getline(f, line);) {
    const size_t hash = line.find('#');
    text << (hash == std::string::npos ? line : line.substr(0, hash)) << '\n';
  }
  text.imbue(std::locale::classic());
  std::string word;
  text >> word;
  if (word.empty()) throw ImportFailure("empty OFF file");
  long nv = 0, nf = 0, ne = 0;
  if (word == "OFF") {
    text >> nv >> nf >> ne;
  } else {
    std::istringstream first(word);
    if (!(first >> nv)) throw ImportFailure("not an OFF file (no OFF header)");
    text >> nf >> ne;
  }
  if (!text || nv < 0 || nf < 0) throw ImportFailure("bad OFF header");
  // A vertex takes at least 6 characters ("0 0 0" and a blank): a header that claims more than
  // the file can hold is not believed (nor allocated for).
  const long characters = long(text.str().size());
  if (nv > characters / 6)
    throw ImportFailure("bad OFF header: " + std::to_string(nv) + " vertices cannot fit in " +
                        std::to_string(characters) + " characters");
  std::vector<Vec3> v(nv);
  for (Vec3& p : v)
    if (!(text >> p.x >> p.y >> p.z)) throw ImportFailure("OFF file ends before its vertices");
  PolySet ps;
  for (long i = 0; i < nf; ++i) {
    long n = 0;
    if (!(text >> n) || n < 0) throw ImportFailure("OFF file ends before its faces");
    ps.begin_polygon();
    for (long k = 0; k < n; ++k) {
      long idx = -1;
      if (!(text >> idx) || idx < 0 || idx >= nv)
        throw ImportFailure("OFF face " + std::to_string(i) + " has an index out of range");
      ps.append_vertex(v[idx]);
    }
    std::string rest;
    std::getline(text, rest);  // optional colour
  }
  return ps;
}

}  // namespace csgeval::geometry
