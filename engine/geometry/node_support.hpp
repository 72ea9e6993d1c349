// Shared pieces of node evaluation: child collection with OpenSCAD's dimension rules, file
// lookup for import()/surface(), and the pass-through of set operations.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/geometry/arguments.hpp"
#include "engine/geometry/polyset.hpp"

namespace csgeval::geometry {

bool is_set_operation(const std::string& name);  // group union difference intersection multmatrix color render
// True when a child takes part in its parent's geometry (not `%` background nor `*` disabled).
bool participates(const parser::Node& child);

// The 3D children's PolySets (2D children are ignored with OpenSCAD's warning, as empty).
std::vector<PolySet> children_3d(const parser::Node& node, const Context& ctx);
// OpenSCAD's applyToChildren3D(UNION) result as a PolySet: empty, the one non-empty child, or the
// engine's boolean (Context::evaluate_3d on `node`).
PolySet union_3d(const parser::Node& node, const Context& ctx);
// group/union/difference/intersection/multmatrix/color/render over 3D children.
PolySet set_operation_3d(const parser::Node& node, const Context& ctx);
PolySet minkowski_3d_node(const parser::Node& node, const Context& ctx);

// The 2D children's geometry in order, nullptr for empty (or ignored 3D) children, as OpenSCAD's
// collectChildren2D.
struct Children2d {
  std::vector<Polygon2d> storage;
  std::vector<const Polygon2d*> ptrs;
};
Children2d children_2d(const parser::Node& node, const Context& ctx);

// The 2D children's union as applyToChildren2D(UNION): nullopt when there are none.
std::optional<Polygon2d> union_2d_children(const parser::Node& node, const Context& ctx);

// The `file` argument resolved against the .csg folder; nullopt (after OpenSCAD's "Unsupported
// file format" ERROR, or "The file '' couldn't be opened." for surface) when there is none.
std::optional<std::filesystem::path> import_path(const Arguments& a, const Context& ctx);
std::optional<std::filesystem::path> surface_path(const Arguments& a, const Context& ctx);
// A file's name as OpenSCAD's lookup_file makes it for messages: absolute.
std::string absolute_name(const std::filesystem::path& p);
std::string lower_extension(const std::filesystem::path& p);
// OpenSCAD 2021.01's soft failures of import(), each its message and then nothing imported (an
// Error when Options::strict): a file that cannot be opened, an unknown extension, and a file
// that cannot be read.
void missing_file(const Arguments& a, const Context& ctx, const std::filesystem::path& p);
void unsupported_format(const Arguments& a, const Context& ctx);
void import_failed(const Arguments& a, const Context& ctx, const std::filesystem::path& p, const std::string& why);

// linear_extrude(file=...) / rotate_extrude(file=...): the DXF's sanitized outline, read with
// `scale`; nullopt when `file` is not a string (the children are the source). Missing or bad
// files are soft failures (an empty outline).
std::optional<Polygon2d> extrusion_file_2d(const Arguments& a, const Context& ctx, double scale);

// resize(newsize, auto): numbers from a vector (missing ones 0), auto as a bool or a vector.
void read_resize(const Arguments& a, double* newsize, bool* autosize, int dims);

}  // namespace csgeval::geometry
