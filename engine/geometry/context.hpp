// What every geometry function needs to know about where it runs: the input file (for
// messages), the folder imports are relative to, where warnings go, options, and the seam to the
// boolean engine for 3D subtrees whose result is a boolean.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"
#include "parser/ast.hpp"
#include "base/diagnostics.hpp"

namespace csgeval::geometry {

struct Options {
  // OpenSCAD 2021.01 snaps every boolean operand to a 2^-20 grid; off = exact input coordinates.
  bool snap_to_grid = true;
  // Where OpenSCAD 2021.01 prints a WARNING or an ERROR and goes on (a missing import file, an
  // argument it cannot use: the node empty or defaulted), csgeval does the same unless strict,
  // when it stops with that message as an error (--strict, --hardwarnings).
  bool strict = false;
  // --check-parameter-ranges=true: OpenSCAD's range warnings ("sphere(r=-1)"), off by default
  // as OpenSCAD::rangeCheck is.
  bool range_check = false;
  // The most memory the run may use, in bytes (--max-memory); 0 is the machine's memory. A node
  // whose meshing would need more is refused before it is meshed (memory_budget.hpp).
  double max_memory = 0;
};

struct Context {
  std::string file;               // the .csg file name, as used in messages
  std::filesystem::path folder;   // import() and surface() paths are relative to it
  Warnings& warnings;
  Options options{};
  // Evaluates a 3D subtree whose OpenSCAD result is a boolean (a union, difference or
  // intersection of several solids) to a closed triangle mesh in the subtree's coordinates.
  // Needed by hull, minkowski, projection and resize over such subtrees; empty means "not
  // available" and those cases raise an error.
  std::function<TriangleMesh(const parser::Node&)> evaluate_3d{};
  // The union of closed meshes that `node`'s geometry made (minkowski's convex hulls), by the
  // same engine, options and statistics as every other boolean of the model; empty: likewise.
  std::function<TriangleMesh(const parser::Node& node, std::vector<TriangleMesh> operands)> union_3d{};
  // Ast::other_files, for locations in a .scad's included files.
  const std::vector<std::string>* other_files = nullptr;

  const std::string& file_of(parser::SourceLocation where) const {
    return (where.file == 0 || !other_files || where.file > other_files->size()) ? file : (*other_files)[where.file - 1];
  }
  Error error(const parser::Node& node, const std::string& message) const {
    return located_error(file_of(node.location), node.location, message);
  }
  Error error(parser::SourceLocation where, const std::string& message) const {
    return located_error(file_of(where), where, message);
  }
  void warn(const parser::Node& node, const std::string& message) const {
    warnings.add(file_of(node.location), node.location, message);
  }
  // OpenSCAD's soft failure: its WARNING (or, with `error_group`, its ERROR that does not stop
  // the run), after which the caller carries on as OpenSCAD does; an Error when strict.
  void soft_failure(parser::SourceLocation where, const std::string& message, bool error_group = false) const {
    if (options.strict) throw error(where, message);
    if (error_group) warnings.add_error(file_of(where), where, message);
    else warnings.add(file_of(where), where, message);
  }
};

}  // namespace csgeval::geometry
