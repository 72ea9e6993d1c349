#include "tools/cli/stats_json.hpp"

#include <sys/resource.h>

#include "engine/mesh/mesh_checks.hpp"
#include "tools/cli/json.hpp"

namespace csgeval::tools {

namespace {

// The process's peak resident set so far (Linux reports ru_maxrss in KiB): what a
// model needed at its worst, which is what has to fit in the machine.
int64_t peak_resident_bytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return -1;
  return int64_t(usage.ru_maxrss) * 1024;
}

}  // namespace

std::string stats_json(const std::string& input, const compile::Model& model, const compile::ModelStats& s,
                       const RunTimes& times, size_t warnings) {
  JsonObject seconds;
  seconds.number("parse", times.parse)
      .number("meshing", s.seconds_meshing)
      .number("arrangement", s.seconds_arrangement)
      .number("extract", s.seconds_extract)
      .number("merge", s.seconds_merge)
      .number("round", s.seconds_round)
      .number("representable", times.representable)
      .number("write", times.write)
      .number("total", times.total);
  const arrangement::ArrangementStats& a = s.top.arrangement;
  JsonObject arr;
  arr.integer("input_triangles", int64_t(a.input_triangles))
      .integer("clean_operands", int64_t(a.clean_operands))
      .boolean("culled", a.culled)
      .boolean("culled_by_triangles", a.culled_by_triangles)
      .boolean("culling_undone", a.culling_undone)
      .integer("cull_leaves", int64_t(a.cull_leaves))
      .integer("cull_dead_leaves", int64_t(a.cull_dead_leaves))
      .integer("cull_plane_leaves", int64_t(a.cull_plane_leaves))
      .integer("kept_incidences", int64_t(a.kept_incidences))
      .integer("culled_triangles", int64_t(a.culled_triangles))
      .integer("wall_segments", int64_t(a.wall_segments))
      .integer("candidate_pairs", int64_t(a.candidate_pairs))
      .integer("intersecting_pairs", int64_t(a.intersecting_pairs))
      .integer("remeshed_triangles", int64_t(a.remeshed_triangles))
      .integer("faces", int64_t(a.faces))
      .integer("nonmanifold_edges", int64_t(a.nonmanifold_edges))
      .integer("components", int64_t(a.components));
  JsonObject phases;  // the top-level arrangement's phases
  phases.number("soup", a.seconds_soup)
      .number("cull", a.seconds_cull)
      .number("corefine", a.seconds_corefine)
      .number("faces", a.seconds_faces)
      .number("fans", a.seconds_fans)
      .number("patches", a.seconds_patches)
      .number("cells", a.seconds_cells);
  arr.object("seconds", phases);
  JsonObject rounding;
  rounding.integer("merged_vertices", int64_t(s.top.rounding.merged_vertices))
      .integer("flips", int64_t(s.top.rounding.flips))
      .integer("repair_passes", int64_t(s.top.rounding.repair_passes));
  JsonObject out;
  out.string("input", input).integer("dimension", int(model.dimension)).object("seconds", seconds);
  out.integer("leaves", int64_t(s.leaves))
      .integer("input_triangles", int64_t(s.input_triangles))
      .integer("boolean_calls", int64_t(s.boolean_calls))
      .integer("dropped_operands", int64_t(s.dropped_operands))
      .integer("same_operands", int64_t(s.same_operands))
      .integer("misoriented_shells", int64_t(s.misoriented_shells))
      .integer("warnings", int64_t(warnings))
      .integer("peak_memory_bytes", peak_resident_bytes())
      .object("arrangement", arr)
      .object("rounding", rounding);
  if (model.dimension == geometry::Dimension::k2) {
    out.integer("outlines", int64_t(model.polygon.outlines.size())).number("area", geometry::signed_area(model.polygon));
  } else {
    out.integer("vertices", int64_t(model.mesh.vertices.size()))
        .integer("triangles", int64_t(model.mesh.triangles.size()))
        .number("volume", signed_volume(model.mesh))
        .number("area", surface_area(model.mesh));
  }
  return out.text();
}

}  // namespace csgeval::tools
