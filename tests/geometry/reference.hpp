// Comparing csgeval's geometry with what the real OpenSCAD 2021.01 computes.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <gmpxx.h>

#include "engine/mesh/triangle_mesh.hpp"

namespace csgeval::geometry::test {

using ExactPoint = std::array<mpq_class, 3>;

struct OpenscadRun {
  int exit_code = 0;
  std::string output;  // stdout + stderr
  std::string file;    // the exported file's contents
};

// Runs `openscad -o <tmp>.<ext> <tmp>.csg` on `csg` text written to `folder` (default: a fresh
// temporary folder). Skips the test (GTEST_SKIP, with the reason) when openscad is not on PATH:
// the caller then checks nothing against the empty result (::testing::Test::IsSkipped()).
OpenscadRun run_openscad(const std::string& csg, const std::string& ext, const std::string& folder = "");

// A scratch folder of this process (ctest runs tests in parallel processes: fixed file names
// in a shared folder would collide).
std::filesystem::path process_scratch_folder();

// The vertex section of a .nef3 file: "| X Y Z W }" -> (X/W, Y/W, Z/W), sorted.
std::vector<ExactPoint> nef3_vertices(const std::string& nef3);

// The vertices of the CGAL Nef polyhedron built from a closed mesh (exact; redundant vertices in
// the middle of flat faces or straight edges are gone, as in OpenSCAD's result), sorted.
std::vector<ExactPoint> nef_vertices(const TriangleMesh& mesh);

std::vector<ExactPoint> sorted_exact(const std::vector<Vec3>& points);
std::string describe(const std::vector<ExactPoint>& a, const std::vector<ExactPoint>& b);

}  // namespace csgeval::geometry::test
