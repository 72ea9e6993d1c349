// The memory budget: what a node's meshing would make, estimated before it is made, against the
// most memory a run may use (Options::max_memory: --max-memory, by default the machine's). A node
// over it is refused with its position, its size and the budget, instead of running the machine
// out of memory (a bare std::bad_alloc, or worse, the other processes' memory).
#pragma once

#include <new>
#include <stdexcept>
#include <string>

#include "engine/geometry/context.hpp"

namespace csgeval::geometry {

// What the whole run holds per triangle a node makes, from its PolySet to the boolean engine's
// arrangement and result (measured at about 800 bytes on spheres of 10^6 triangles through
// `csgeval --stats`'s pipeline; kept below that, so that an estimate errs on the side of trying).
constexpr double kBytesPerTriangle = 512;
// Per vertex of a 2D outline: the Polygon2d, Clipper's integer copy and its result.
constexpr double kBytesPerOutlineVertex = 64;
// Per input point of a 3D convex hull (the point, its exact copy, the hull's structure).
constexpr double kBytesPerHullPoint = 256;

// An estimate: `count` things of `unit` ("triangles", "vertices", "points") taking `bytes`;
// `one_mesh`: all of them in one mesh (which can index at most 2^31).
struct Estimate {
  double count = 0;
  const char* unit = "triangles";
  double bytes = 0;
  bool one_mesh = true;
};

inline Estimate triangles(double n) { return {n, "triangles", n * kBytesPerTriangle}; }
inline Estimate outline_vertices(double n) { return {n, "vertices", n * kBytesPerOutlineVertex}; }
inline Estimate hull_points(double n) { return {n, "points", n * kBytesPerHullPoint}; }

// The physical memory, or less when the process' address space or data size is limited lower
// (ulimit -v, ulimit -d).
double machine_memory();

// "10^18", "2.5x10^9", "12000": a count or a size in few digits.
std::string short_number(double x);

// Throws Error "file:line:col: CALL: would make N UNIT (about S GiB), over the memory budget (B
// GiB; --max-memory)" when `e` does not fit in ctx.options.max_memory, or when its count is more
// than a mesh can index whatever the budget. `call` names the node and the arguments that decide
// its size ("sphere($fn = 1e+09)").
void check_budget(const Context& ctx, parser::SourceLocation where, const std::string& call, const Estimate& e);

// "1 operand", "12 operands".
std::string operand_count(size_t n);

// Before the boolean engine: its operands' `triangles` (all held at once by the arrangement)
// against the budget. Throws Error "file: the boolean of N operands (T triangles) would need
// about S GiB, over the memory budget (B GiB; --max-memory)".
void check_boolean_budget(const Context& ctx, size_t operands, size_t triangles);

// The Error for a std::bad_alloc while `node` was being meshed: "file:line:col: node(): ran out
// of memory while meshing it ...".
Error out_of_memory(const parser::Node& node, const Context& ctx);

// `mesh()`, with a std::bad_alloc (or a std::vector asked for more than it can index) in it
// thrown as out_of_memory(node): the innermost node that ran out says so, outer ones pass it on.
template <typename Mesh>
auto naming_out_of_memory(const parser::Node& node, const Context& ctx, Mesh&& mesh) {
  try {
    return mesh();
  } catch (const std::bad_alloc&) {
    throw out_of_memory(node, ctx);
  } catch (const std::length_error&) {
    throw out_of_memory(node, ctx);
  }
}

}  // namespace csgeval::geometry
