// 3MF through lib3mf 1.8, as export_3mf.cc: one mesh object "OpenSCAD Model", one build item.
// lib3mf stores float coordinates and writes them with 6 decimals (representable.hpp rounds for
// that). The zip writer seeks, so
// `out` must be seekable (a file or a string stream).
#include <Model/COM/NMR_DLLInterfaces.h>

#include <stdexcept>
#include <vector>

#include "engine/io/write_mesh.hpp"

namespace csgeval::io {

namespace {

uint32_t write_callback(const char* data, uint32_t bytes, std::ostream* out) {
  out->write(data, bytes);
  return !*out;
}

uint32_t seek_callback(uint64_t pos, std::ostream* out) {
  out->seekp(std::streamoff(pos));
  return !*out;
}

// Releases lib3mf objects on every path.
class Released {
 public:
  ~Released() {
    for (auto it = held_.rbegin(); it != held_.rend(); ++it) NMR::lib3mf_release(*it);
  }
  template <class T>
  T* hold(T* p) {
    if (p) held_.push_back(p);
    return p;
  }

 private:
  std::vector<NMR::PLib3MFBase*> held_;
};

void check(HRESULT r, const char* what) {
  if (r != LIB3MF_OK) throw std::runtime_error(std::string("3MF: ") + what);
}

}  // namespace

void write_3mf(const TriangleMesh& mesh, std::ostream& out) {
  Released r;
  NMR::PLib3MFModel* model = nullptr;
  check(NMR::lib3mf_createmodel(&model), "cannot create a model");
  r.hold(model);
  NMR::PLib3MFModelMeshObject* object = nullptr;
  check(NMR::lib3mf_model_addmeshobject(model, &object), "cannot add a mesh");
  r.hold(object);
  check(NMR::lib3mf_object_setnameutf8(object, "OpenSCAD Model"), "cannot name the mesh");
  std::vector<NMR::MODELMESHVERTEX> vertices;
  vertices.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) vertices.push_back({{float(v.x), float(v.y), float(v.z)}});
  std::vector<NMR::MODELMESHTRIANGLE> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) triangles.push_back({{t[0], t[1], t[2]}});
  check(NMR::lib3mf_meshobject_setgeometry(object, vertices.data(), DWORD(vertices.size()), triangles.data(),
                                           DWORD(triangles.size())),
        "cannot set the mesh");
  NMR::PLib3MFModelBuildItem* item = nullptr;
  check(NMR::lib3mf_model_addbuilditem(model, object, nullptr, &item), "cannot add a build item");
  r.hold(item);
  NMR::PLib3MFModelWriter* writer = nullptr;
  check(NMR::lib3mf_model_querywriter(model, "3mf", &writer), "cannot create a writer");
  r.hold(writer);
  check(NMR::lib3mf_writer_writetocallback(writer, reinterpret_cast<void*>(&write_callback),
                                           reinterpret_cast<void*>(&seek_callback), &out),
        "cannot write the model");
  out.flush();
}

}  // namespace csgeval::io
