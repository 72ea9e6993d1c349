// What a Result holds, and the conversions between the public types and the engine's.
#pragma once

#include <functional>

#include "base/diagnostics.hpp"
#include "csgeval/csgeval.hpp"
#include "engine/geometry/polyset.hpp"
#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval {

struct Result::Data {
  Dimension dimension = Dimension::kNone;
  Mesh mesh;
  Polygons polygons;
  std::vector<Warning> warnings;
  std::vector<Source> sources;
  Stats stats;
  std::string name;  // the model as messages name it
};

namespace api {

Mesh to_public(const TriangleMesh& m);
TriangleMesh to_engine(const Mesh& m);
Polygons to_public(const geometry::Polygon2d& p);
geometry::Polygon2d to_engine(const Polygons& p);

// Runs `body`; anything it throws other than csgeval::Error becomes one (out of memory, or an
// internal failure named as such): the API throws nothing else.
void as_api_errors(const std::function<void()>& body);

}  // namespace api
}  // namespace csgeval
