// The public API's evaluations: a model's text or file -> Ast -> the model's evaluation
// (engine/model) -> a Result, on a large stack, with the engine's threads limited as asked.
#include <chrono>

#include "api/result_data.hpp"
#include "api/scad_source.hpp"
#include "base/large_stack.hpp"
#include "engine/compile/provenance.hpp"
#include "engine/geometry/unknown_variables.hpp"
#include "engine/model/evaluate_model.hpp"
#include "frontend/openscad_conversion.hpp"
#include "parser/parse.hpp"

namespace csgeval {

namespace {

using Clock = std::chrono::steady_clock;

Stats stats_of(const compile::ModelStats& s) {
  Stats out;
  out.seconds_meshing = s.seconds_meshing;
  out.seconds_booleans = s.seconds_arrangement + s.seconds_extract + s.seconds_merge + s.seconds_round;
  out.leaves = s.leaves;
  out.input_triangles = s.input_triangles;
  out.boolean_calls = s.boolean_calls;
  out.dropped_operands = s.dropped_operands;
  out.same_operands = s.same_operands;
  out.arrangement_faces = s.top.arrangement.faces;
  return out;
}

std::vector<Source> sources_of(const compile::Model& model) {
  std::vector<Source> out;
  for (const compile::Provenance* p : compile::face_provenance(model.mesh, model.compiled)) {
    Source& s = out.emplace_back();
    if (!p) continue;
    s.node = p->node;
    s.line = p->location.line;
    s.column = p->location.column;
    s.color = p->color;
  }
  return out;
}

Dimension dimension_of(geometry::Dimension d) {
  return d == geometry::Dimension::k3 ? Dimension::k3 : d == geometry::Dimension::k2 ? Dimension::k2 : Dimension::kNone;
}

// How the model's tree is read from its text or file, given the warnings to fill.
using ReadAst = std::function<parser::Ast(Warnings&)>;

// Reads and evaluates the model on a large stack; `folder` and `name` as Options' for the model.
Result evaluate(const ReadAst& read, Options options, bool through_openscad) {
  const auto t0 = Clock::now();
  const api::ThreadLimit threads(options.threads);
  auto data = std::make_shared<Result::Data>();
  data->name = options.name;
  Warnings warnings;
  api::as_api_errors([&] {
    run_with_large_stack([&] {
      const parser::Ast ast = read(warnings);
      compile::ModelOptions m;
      m.geometry.snap_to_grid = options.snap_to_grid;
      m.geometry.strict = options.strict;
      // For a .scad, openscad checked the ranges itself while converting it.
      m.geometry.range_check = options.range_check && !through_openscad;
      m.face_provenance = options.provenance;
      compile::ModelStats stats;
      const compile::Model model = compile::evaluate_model(ast, options.folder, warnings, m, &stats);
      data->dimension = dimension_of(model.dimension);
      if (model.dimension == geometry::Dimension::k3) data->mesh = api::to_public(model.mesh);
      if (model.dimension == geometry::Dimension::k2) data->polygons = api::to_public(model.polygon);
      if (options.provenance && model.dimension == geometry::Dimension::k3) data->sources = sources_of(model);
      data->stats = stats_of(stats);
    });
  });
  data->warnings = warnings.entries();
  data->stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return Result(std::move(data));
}

bool through_openscad(const Options& options) { return options.frontend == Options::Frontend::kOpenscad; }

// A .csg read directly: `inf` and `nan` are unknown variables, as OpenSCAD reads them.
parser::Ast csg_ast(parser::Ast ast, Warnings& warnings) {
  geometry::undefine_unknown_variables(ast, warnings);
  return ast;
}

}  // namespace

Result evaluate_csg(std::string_view text, const Options& options) {
  return evaluate([&](Warnings& w) { return csg_ast(parser::parse(text, options.name), w); }, options, false);
}

Result evaluate_scad(std::string_view text, const Options& options) {
  // The front ends find a text's relative files beside the file it is named as.
  const std::string name = options.folder == "." ? options.name : (options.folder / options.name).string();
  const api::ScadInput input{"", std::string(text), name};
  return evaluate([&](Warnings& w) { return api::scad_to_ast(input, options, w); }, options, through_openscad(options));
}

Result evaluate_file(const std::filesystem::path& file, const Options& options) {
  Options o = options;
  o.name = file.string();
  o.folder = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  if (frontend::is_scad_file(file.string())) {
    const api::ScadInput input{file.string(), "", o.name};
    return evaluate([&](Warnings& w) { return api::scad_to_ast(input, o, w); }, o, through_openscad(o));
  }
  return evaluate([&](Warnings& w) { return csg_ast(parser::parse_file(file.string()), w); }, o, false);
}

}  // namespace csgeval
