// csgeval: exact, OpenSCAD-compatible CSG evaluation, as a library.
//
// Evaluate an OpenSCAD model (a .scad, or its .csg flat tree) to the solid
// OpenSCAD 2021.01 renders, always a closed mesh without self-intersections, or to its 2D
// outlines; or evaluate any boolean function of N meshes' winding numbers in one exact pass.
//
//   csgeval::Result r = csgeval::evaluate_file("model.csg");
//   for (const csgeval::Warning& w : r.warnings()) std::cerr << w.text() << "\n";
//   std::cout << r.mesh().volume() << "\n";
//   r.write("model.3mf");
//
// Every function throws csgeval::Error (diagnostics.hpp) and nothing else: bad input with its
// file, line and column; a missing file, an unwritable output, an openscad that fails; an
// internal failure, named as such. Thread-safe: evaluations share no state (Options::threads is
// process-wide while an evaluation runs). Link csgeval::csgeval (CMake) or `pkg-config csgeval`.
// The design behind it: docs/ARCHITECTURE.md.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "csgeval/diagnostics.hpp"

namespace csgeval {

// "0.1.0"
std::string version();

// An indexed triangle mesh: a closed solid when csgeval made it.
struct Mesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;  // vertex indices, counter-clockwise seen from outside

  bool empty() const { return triangles.empty(); }
  double volume() const;  // signed (positive for an outward-oriented solid), in double precision
  double area() const;
};

// A 2D result: outlines that do not cross, outer boundaries counter-clockwise (positive) and holes
// clockwise, as OpenSCAD's Clipper-sanitized polygons.
struct Polygons {
  struct Outline {
    std::vector<std::array<double, 2>> vertices;
    bool positive = true;
  };
  std::vector<Outline> outlines;

  bool empty() const { return outlines.empty(); }
  double area() const;  // outer boundaries minus holes
};

enum class Dimension : uint8_t { kNone, k2, k3 };  // kNone: the model renders nothing

struct Options {
  // OpenSCAD 2021.01 snaps every boolean operand to a 2^-20 grid; off: exact input coordinates.
  bool snap_to_grid = true;
  // Worker threads of the engine; 0: every core.
  unsigned threads = 0;
  // Where OpenSCAD warns and goes on (a missing import file, an unusable argument), stop with
  // that message as an Error instead.
  bool strict = false;
  // OpenSCAD's range warnings (sphere(r = -1)), as --check-parameter-ranges=true.
  bool range_check = false;
  // Result::sources(): the node, place and color() each triangle of the result comes from.
  bool provenance = false;
  // A model given as text: import() and surface() files are relative to this folder, and
  // messages name the model `name`.
  std::filesystem::path folder = ".";
  std::string name = "<text>";
  // .scad only: how it is read. kNative: csgeval's own interpreter of OpenSCAD 2021.01's
  // language, every number at full precision, no openscad needed; kOpenscad: converted by
  // `openscad -o model.csg` (numbers at its 6 significant digits), for a model the native front
  // end does not read as OpenSCAD does.
  enum class Frontend : uint8_t { kNative, kOpenscad };
  Frontend frontend = Frontend::kNative;
  // .scad only: -D assignments, variable name -> OpenSCAD expression text ("12", "\"label\"",
  // "[1, 2]", "true"), applied after the model's own as OpenSCAD's -D.
  std::map<std::string, std::string> defines;
  // Frontend::kOpenscad only: the openscad program (a name on PATH or a path; "": $OPENSCAD,
  // else openscad).
  std::string openscad;
};

// Where a triangle of the result comes from.
struct Source {
  std::string node;  // "cube", "polyhedron", "hull", ... ("" when unknown)
  uint32_t line = 0, column = 0;      // that node's place in the model
  std::optional<std::array<float, 4>> color;  // RGBA of the innermost color() above it
};

struct Stats {
  double seconds = 0;          // the whole evaluation
  double seconds_meshing = 0;  // the primitives, imports, extrusions, hulls (booleans excluded)
  double seconds_booleans = 0;  // every call of the engine: arrangement, extraction, rounding
  size_t leaves = 0;            // operands of the top-level boolean
  size_t input_triangles = 0;   // their triangles
  size_t boolean_calls = 0;     // engine calls: the top level and the nested booleans
  size_t dropped_operands = 0;  // not closed, dropped from a boolean as OpenSCAD does (warned)
  size_t same_operands = 0;     // copies of a sibling operand's solid, evaluated once with it
  size_t arrangement_faces = 0;  // faces of the top level's arrangement
};

// An evaluated model. Copies share the data (cheap).
class Result {
 public:
  Dimension dimension() const;
  const Mesh& mesh() const;          // Dimension::k3 (empty otherwise)
  const Polygons& polygons() const;  // Dimension::k2 (empty otherwise)
  const std::vector<Warning>& warnings() const;  // in the order they arose
  const std::vector<Source>& sources() const;    // one per triangle of mesh() with Options::provenance
  const Stats& stats() const;

  // Writes the result as OpenSCAD's --export-format names the format: "stl" (ASCII, as
  // OpenSCAD), "binstl", "off", "obj", "amf", "3mf" for 3D, "svg", "dxf" for 2D; "" chooses by
  // the file's extension. The file is written whole or not at all; a mesh is first rounded to
  // the format's precision so that it stays a valid solid there (float32 for binary STL).
  // With provenance, OFF and AMF carry the colors.
  void write(const std::filesystem::path& file, std::string_view format = "") const;
  // The same bytes, in memory.
  std::string encode(std::string_view format) const;

  struct Data;
  explicit Result(std::shared_ptr<const Data> data);

 private:
  std::shared_ptr<const Data> data_;
};

// A .csg model (OpenSCAD's flat tree: what `openscad -o model.csg model.scad` writes).
Result evaluate_csg(std::string_view text, const Options& options = {});
// A .scad model (Options::frontend, Options::defines). Its messages become warnings, ECHO and
// TRACE lines as Warning::Kind::kEcho. Files it includes, uses or imports are relative to
// Options::folder: the model is named folder/name there (a name alone when folder is ".").
Result evaluate_scad(std::string_view text, const Options& options = {});
// A .csg or .scad file, by its extension; Options::folder and name are the file's.
Result evaluate_file(const std::filesystem::path& file, const Options& options = {});

// A boolean function of the operands' winding numbers: a point is in the result where it is
// true. The named ones use the nonzero rule (a point is inside operand i where its winding
// number w[i] is not 0, as OpenSCAD reads a closed mesh whatever its orientation); a predicate
// sees the winding numbers themselves.
class WindingFunction {
 public:
  static WindingFunction union_of();         // inside any operand
  static WindingFunction intersection_of();  // inside every operand
  static WindingFunction difference_of();    // inside the first operand and none of the others
  static WindingFunction at_least(uint32_t k);  // inside k or more operands (k of n)
  // `inside(w)`, with w[i] the winding number of operand i (w.size() is the operand count); it
  // must not depend on anything else, and it is called from several threads at once.
  static WindingFunction predicate(std::function<bool(std::span<const int32_t> w)> inside);

  enum class Kind : uint8_t { kUnion, kIntersection, kDifference, kAtLeast, kPredicate };
  Kind kind() const { return kind_; }
  uint32_t k() const { return k_; }
  const std::function<bool(std::span<const int32_t>)>& inside() const { return inside_; }

 private:
  Kind kind_ = Kind::kUnion;
  uint32_t k_ = 1;
  std::function<bool(std::span<const int32_t>)> inside_;
};

// The solid where `f` is true, of any number of closed meshes (each may self-intersect or be
// several shells), in one exact arrangement: a closed mesh without self-intersections. Throws
// Error naming the operands that are not closed. `threads` as Options::threads.
Mesh boolean(std::span<const Mesh> operands, const WindingFunction& f, unsigned threads = 0);

}  // namespace csgeval
