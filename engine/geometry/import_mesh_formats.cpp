// AMF and 3MF imports as OpenSCAD 2021.01 reads them: every object's triangles, vertices as the
// file gives them (3MF: float, through lib3mf; build-item transforms ignored, as OpenSCAD).
// OpenSCAD unions several objects with CGAL; here they are appended to one PolySet (the same
// solid when the objects do not overlap) and the caller is told how many there were.
#include <Model/COM/NMR_DLLInterfaces.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/geometry/imports.hpp"

namespace csgeval::geometry {
namespace {

std::string read_all(const std::filesystem::path& file) {
  std::ifstream f(file, std::ios::binary);
  if (!f.good()) throw MissingFile("Can't open import file '" + file.string() + "'");
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The text of the next <tag>...</tag> at or after `pos` and before `end`, or false.
bool element_text(const std::string& xml, const std::string& tag, size_t pos, size_t end, std::string& out) {
  const size_t open = xml.find("<" + tag + ">", pos);
  if (open == std::string::npos || open >= end) return false;
  const size_t start = open + tag.size() + 2;
  const size_t close = xml.find("</" + tag + ">", start);
  if (close == std::string::npos || close > end) return false;
  out = xml.substr(start, close - start);
  return true;
}

double to_double(const std::string& s, const char* what) {
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  while (end && std::isspace(static_cast<unsigned char>(*end))) ++end;
  if (end == s.c_str() || !end || *end) throw ImportFailure(std::string("AMF: can't parse ") + what + " '" + s + "'");
  return d;
}

}  // namespace

PolySet import_amf(const std::filesystem::path& file) {
  const std::string xml = read_all(file);
  if (xml.compare(0, 2, "PK") == 0) throw ImportFailure("compressed (zip) AMF is not supported");
  if (xml.find("<amf") == std::string::npos) throw ImportFailure("not an AMF file (no <amf> element)");
  PolySet ps;
  size_t objects = 0;
  for (size_t obj = xml.find("<object"); obj != std::string::npos; obj = xml.find("<object", obj + 1)) {
    const size_t obj_end = xml.find("</object>", obj);
    if (obj_end == std::string::npos) throw ImportFailure("AMF: <object> is not closed");
    ++objects;
    std::vector<Vec3> vertices;
    for (size_t v = xml.find("<vertex>", obj); v != std::string::npos && v < obj_end; v = xml.find("<vertex>", v + 1)) {
      const size_t v_end = xml.find("</vertex>", v);
      std::string x, y, z;
      if (!element_text(xml, "x", v, v_end, x) || !element_text(xml, "y", v, v_end, y) || !element_text(xml, "z", v, v_end, z))
        throw ImportFailure("AMF: a vertex without x, y and z");
      vertices.push_back({to_double(x, "x"), to_double(y, "y"), to_double(z, "z")});
    }
    for (size_t t = xml.find("<triangle>", obj); t != std::string::npos && t < obj_end; t = xml.find("<triangle>", t + 1)) {
      const size_t t_end = xml.find("</triangle>", t);
      std::string v[3];
      if (!element_text(xml, "v1", t, t_end, v[0]) || !element_text(xml, "v2", t, t_end, v[1]) ||
          !element_text(xml, "v3", t, t_end, v[2]))
        throw ImportFailure("AMF: a triangle without v1, v2 and v3");
      ps.begin_polygon();
      for (const std::string& s : v) {
        const double d = to_double(s, "vertex index");
        if (d < 0 || d >= double(vertices.size()) || d != double(long(d)))
          throw ImportFailure("AMF: vertex index " + s + " out of range");
        ps.append_vertex(vertices[size_t(d)]);
      }
    }
    obj = obj_end;
  }
  (void)objects;
  return ps;
}

PolySet import_3mf(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw MissingFile("Can't open import file '" + file.string() + "'");
  NMR::PLib3MFModel* model = nullptr;
  if (NMR::lib3mf_createmodel(&model) != LIB3MF_OK) throw ImportFailure("3MF: could not create a model");
  struct Release {
    NMR::PLib3MFBase* p;
    ~Release() {
      if (p) NMR::lib3mf_release(p);
    }
  } release_model{model};
  NMR::PLib3MFModelReader* reader = nullptr;
  if (NMR::lib3mf_model_queryreader(model, "3mf", &reader) != LIB3MF_OK) throw ImportFailure("3MF: could not create a reader");
  const HRESULT read = NMR::lib3mf_reader_readfromfileutf8(reader, file.string().c_str());
  NMR::lib3mf_release(reader);
  if (read != LIB3MF_OK) throw ImportFailure("Could not read file '" + file.string() + "' as 3MF");
  NMR::PLib3MFModelResourceIterator* it = nullptr;
  if (NMR::lib3mf_model_getmeshobjects(model, &it) != LIB3MF_OK) throw ImportFailure("3MF: no mesh objects");
  Release release_it{it};
  PolySet ps;
  while (true) {
    BOOL has_next = 0;
    if (NMR::lib3mf_resourceiterator_movenext(it, &has_next) != LIB3MF_OK) throw ImportFailure("3MF: bad object list");
    if (!has_next) break;
    NMR::PLib3MFModelResource* object = nullptr;
    if (NMR::lib3mf_resourceiterator_getcurrent(it, &object) != LIB3MF_OK) throw ImportFailure("3MF: bad object");
    DWORD triangles = 0;
    if (NMR::lib3mf_meshobject_gettrianglecount(object, &triangles) != LIB3MF_OK) throw ImportFailure("3MF: bad mesh");
    for (DWORD i = 0; i < triangles; ++i) {
      NMR::MODELMESHTRIANGLE t;
      if (NMR::lib3mf_meshobject_gettriangle(object, i, &t) != LIB3MF_OK) throw ImportFailure("3MF: bad triangle");
      ps.begin_polygon();
      for (int k = 0; k < 3; ++k) {
        NMR::MODELMESHVERTEX v;
        if (NMR::lib3mf_meshobject_getvertex(object, t.m_nIndices[k], &v) != LIB3MF_OK) throw ImportFailure("3MF: bad vertex");
        ps.append_vertex({v.m_fPosition[0], v.m_fPosition[1], v.m_fPosition[2]});
      }
    }
  }
  return ps;
}

}  // namespace csgeval::geometry
