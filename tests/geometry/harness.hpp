// A geometry Context for tests, and the comparison of a node's vertices with OpenSCAD's.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "engine/geometry/geometry.hpp"
#include "tests/geometry/csg_builder.hpp"
#include "tests/geometry/nef_faces.hpp"
#include "tests/geometry/reference.hpp"

namespace csgeval::geometry::test {

struct Harness {
  Warnings warnings;
  std::filesystem::path folder;
  Context ctx;
  explicit Harness(std::filesystem::path dir = process_scratch_folder())
      : folder(std::move(dir)), ctx{"test.csg", folder, warnings} {}

  bool warned(const std::string& needle) const {
    for (const std::string& m : warnings.messages())
      if (m.find(needle) != std::string::npos) return true;
    return false;
  }

  // Our side: the node's PolySet on the way into a boolean, then CGAL's Nef of it (its vertices,
  // and with `faces`, its faces).
  std::vector<ExactPoint> ours(const Node& node, std::vector<NefFace>* faces = nullptr) {
    const PolySet ps = evaluate_polyset(node, ctx);
    const BooleanOperand op = to_boolean_operand(ps, true);
    if (op.mesh.empty()) return {};
    if (op.openscad_drops) {
      ADD_FAILURE() << "our operand is not a closed manifold: " << op.note << "\n" << to_csg(node);
      return {};
    }
    if (faces) *faces = nef_faces(op.mesh);
    return nef_vertices(op.mesh);
  }

  // OpenSCAD's side: the node intersected with a 10^6 cube so that it goes through CGAL, exported
  // as an exact .nef3.
  std::vector<ExactPoint> reference(const Node& node, std::string* log = nullptr, std::vector<NefFace>* faces = nullptr) {
    const Node wrapped = call("intersection", {}, {call("cube", {arg("size", num(1e6)), arg("center", boolean(true))}), node});
    const OpenscadRun r = run_openscad(to_csg(wrapped), "nef3", folder.string());
    if (log) *log = r.output;
    if (r.file.empty()) return {};
    if (faces) *faces = nef3_faces(r.file);
    return nef3_vertices(r.file);
  }
};

// OpenSCAD refuses the operand ("The given mesh is not closed!") and so do we (openscad_drops).
#define EXPECT_BOTH_REJECT(harness, node)                                                      \
  do {                                                                                         \
    std::string log_;                                                                          \
    const auto ref_ = (harness).reference(node, &log_);                                        \
    if (::testing::Test::IsSkipped()) break;                                                   \
    EXPECT_TRUE(ref_.empty()) << to_csg(node);                                                 \
    EXPECT_NE(log_.find("not closed"), std::string::npos) << log_;                             \
    const BooleanOperand op_ = to_boolean_operand(evaluate_polyset(node, (harness).ctx), true); \
    EXPECT_TRUE(op_.openscad_drops) << to_csg(node);                                           \
  } while (0)

// Vertex sets equal exactly (after OpenSCAD's 2^-20 snapping on both sides), and so do the faces
// (Nef's maximal planar regions, as oriented vertex cycles): the same surface, the same way out.
#define EXPECT_SAME_VERTICES(harness, node)                                  \
  do {                                                                       \
    std::vector<NefFace> our_faces_, ref_faces_;                             \
    const auto ours_ = (harness).ours(node, &our_faces_);                    \
    const auto ref_ = (harness).reference(node, nullptr, &ref_faces_);       \
    if (::testing::Test::IsSkipped()) break;                                 \
    EXPECT_FALSE(ref_.empty()) << "OpenSCAD produced nothing for\n" << to_csg(node); \
    EXPECT_TRUE(ours_ == ref_) << to_csg(node) << describe(ours_, ref_);    \
    EXPECT_TRUE(our_faces_ == ref_faces_) << to_csg(node) << describe_faces(our_faces_, ref_faces_); \
  } while (0)

}  // namespace csgeval::geometry::test
