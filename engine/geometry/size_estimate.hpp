// How much each kind of node makes, from its arguments and inputs, before it is made: the
// figures the memory budget (memory_budget.hpp) checks. Counts follow the meshing functions
// (OpenSCAD 2021.01's): fragments x rings for a sphere, slices x outline vertices for
// linear_extrude, fragments x outline vertices for rotate_extrude, the header or the size of an
// imported file, pixels of a heightmap, point sums of minkowski's part pairs, hull points.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "engine/geometry/arguments.hpp"
#include "engine/geometry/memory_budget.hpp"
#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {

// "sphere($fn = 1e+09, r = 10)": the node's name and those of `names` it is given, with their
// values in OpenSCAD's echo form.
std::string describe_call(const Arguments& a, std::initializer_list<std::string_view> names);
std::string describe_call(const Arguments& a, const std::vector<std::string_view>& names);
// The arguments that decide a circle's fragments: $fn when it is set, else the radius, $fa, $fs.
std::string describe_resolution(const Arguments& a, std::initializer_list<std::string_view> radii);

Estimate sphere_size(double r, const Resolution& res);
Estimate cylinder_size(double r1, double r2, const Resolution& res);
Estimate circle_size(double r, const Resolution& res);
Estimate linear_extrude_size(const Polygon2d& polygon, const LinearExtrude& params);
Estimate rotate_extrude_size(const Polygon2d& polygon, const RotateExtrude& params);
// import() of a mesh file (STL, OFF, AMF, 3MF): from its size (and an OFF's or binary STL's
// counts).
Estimate import_size(const std::filesystem::path& file);
// surface(): a PNG's width x height from its header, a .dat file's cells from its size.
Estimate surface_size(const std::filesystem::path& file);
// The point sums of every pair of convex parts (each pair's sums are hulled in turn).
Estimate minkowski_size(const std::vector<std::vector<Vec3>>& a, const std::vector<std::vector<Vec3>>& b);
Estimate minkowski_2d_size(const std::vector<const Polygon2d*>& operands);
Estimate offset_size(const Polygon2d& polygon, double delta, const Resolution& res);
// text(): each character's outline, its curves in `segments` pieces each.
Estimate text_size(const std::string& text, double segments);

}  // namespace csgeval::geometry
