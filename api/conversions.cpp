#include <new>

#include "api/result_data.hpp"
#include "base/version.hpp"
#include "engine/mesh/mesh_checks.hpp"

namespace csgeval {

namespace api {

Mesh to_public(const TriangleMesh& m) {
  Mesh out;
  out.vertices.reserve(m.vertices.size());
  for (const Vec3& v : m.vertices) out.vertices.push_back({v.x, v.y, v.z});
  out.triangles.assign(m.triangles.begin(), m.triangles.end());
  return out;
}

TriangleMesh to_engine(const Mesh& m) {
  TriangleMesh out;
  out.vertices.reserve(m.vertices.size());
  for (const auto& v : m.vertices) out.vertices.push_back({v[0], v[1], v[2]});
  out.triangles.assign(m.triangles.begin(), m.triangles.end());
  return out;
}

Polygons to_public(const geometry::Polygon2d& p) {
  Polygons out;
  for (const geometry::Outline2d& o : p.outlines) {
    Polygons::Outline& q = out.outlines.emplace_back();
    q.positive = o.positive;
    for (const Vec2& v : o.vertices) q.vertices.push_back({v.x, v.y});
  }
  return out;
}

geometry::Polygon2d to_engine(const Polygons& p) {
  geometry::Polygon2d out;
  out.sanitized = true;
  for (const Polygons::Outline& o : p.outlines) {
    geometry::Outline2d& q = out.outlines.emplace_back();
    q.positive = o.positive;
    for (const auto& v : o.vertices) q.vertices.push_back({v[0], v[1]});
  }
  return out;
}

void as_api_errors(const std::function<void()>& body) {
  try {
    body();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw Error("out of memory");
  } catch (const std::exception& e) {
    throw Error(std::string("internal error: ") + e.what());
  }
}

}  // namespace api

std::string version() {
  const std::string s = version_string();  // "csgeval X.Y.Z"
  return s.substr(s.find(' ') + 1);
}

double Mesh::volume() const { return signed_volume(api::to_engine(*this)); }
double Mesh::area() const { return surface_area(api::to_engine(*this)); }

double Polygons::area() const { return geometry::signed_area(api::to_engine(*this)); }

}  // namespace csgeval
