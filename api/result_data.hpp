// What a Result holds, the conversions between the public types and the engine's, and what
// every entry point of the API does around the engine (thread limit, error types).
#pragma once

#include <tbb/global_control.h>

#include <functional>
#include <optional>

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

// The engine's threads for one call (Options::threads; 0: no limit), process-wide while it runs,
// as TBB's limits are.
struct ThreadLimit {
  std::optional<tbb::global_control> control;
  explicit ThreadLimit(unsigned n) {
    if (n > 0) control.emplace(tbb::global_control::max_allowed_parallelism, size_t(n));
  }
};

// Runs `body`; anything it throws other than csgeval::Error becomes one (out of memory, or an
// internal failure named as such): the API throws nothing else.
void as_api_errors(const std::function<void()>& body);

}  // namespace api
}  // namespace csgeval
