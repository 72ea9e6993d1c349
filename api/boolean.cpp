// The public variadic boolean: N meshes, one winding-number function, one call of the engine.
#include "api/result_data.hpp"
#include "engine/evaluate.hpp"
#include "engine/extract/boolean_functions.hpp"

namespace csgeval {

WindingFunction WindingFunction::union_of() { return {}; }

WindingFunction WindingFunction::intersection_of() {
  WindingFunction f;
  f.kind_ = Kind::kIntersection;
  return f;
}

WindingFunction WindingFunction::difference_of() {
  WindingFunction f;
  f.kind_ = Kind::kDifference;
  return f;
}

WindingFunction WindingFunction::at_least(uint32_t k) {
  WindingFunction f;
  f.kind_ = Kind::kAtLeast;
  f.k_ = k;
  return f;
}

WindingFunction WindingFunction::predicate(std::function<bool(std::span<const int32_t>)> inside) {
  if (!inside) throw Error("WindingFunction::predicate: an empty function");
  WindingFunction f;
  f.kind_ = Kind::kPredicate;
  f.inside_ = std::move(inside);
  return f;
}

namespace {

extract::InsideFunction inside_function(const WindingFunction& f, uint32_t n) {
  switch (f.kind()) {
    case WindingFunction::Kind::kUnion: return extract::union_of();
    case WindingFunction::Kind::kIntersection: return extract::intersection_of(n);
    case WindingFunction::Kind::kDifference: return extract::difference_of();
    case WindingFunction::Kind::kAtLeast: return extract::at_least(f.k());
    case WindingFunction::Kind::kPredicate: break;
  }
  // The sparse winding vector made dense for the user's predicate (one scratch per thread).
  return [inside = f.inside(), n](const arrangement::WindingVector& w) {
    thread_local std::vector<int32_t> dense;
    dense.assign(n, 0);
    for (const auto& [operand, value] : w.entries())
      if (operand < n) dense[operand] = value;
    return inside(std::span<const int32_t>(dense));
  };
}

std::string operand_list(const std::vector<uint32_t>& operands) {
  std::string s;
  for (uint32_t op : operands) s += (s.empty() ? "" : ", ") + std::to_string(op);
  return s;
}

}  // namespace

Mesh boolean(std::span<const Mesh> operands, const WindingFunction& f, unsigned threads) {
  Mesh result;
  api::as_api_errors([&] {
    const api::ThreadLimit limit(threads);
    std::vector<TriangleMesh> meshes;
    meshes.reserve(operands.size());
    for (const Mesh& m : operands) {
      for (const auto& t : m.triangles)
        for (uint32_t v : t)
          if (v >= m.vertices.size())
            throw Error("boolean: operand " + std::to_string(meshes.size()) + " has a triangle with vertex index " +
                        std::to_string(v) + " of " + std::to_string(m.vertices.size()) + " vertices");
      meshes.push_back(api::to_engine(m));
    }
    try {
      result = api::to_public(evaluate_boolean(meshes, inside_function(f, uint32_t(meshes.size()))));
    } catch (const arrangement::NotClosedError& e) {
      throw Error("boolean: operand(s) " + operand_list(e.operands()) +
                  " not closed (their edges do not cancel): not the boundary of a solid");
    }
  });
  return result;
}

}  // namespace csgeval
