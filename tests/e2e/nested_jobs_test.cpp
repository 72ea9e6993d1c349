// NestedJobs (engine/compile/nested_jobs.hpp) on two threads: a job whose leaves are earlier
// jobs' results starts after them and sees their results with its transforms applied; messages
// come out in the order of a sequential walk however the jobs interleave; of several failures,
// the one a sequential walk meets first is thrown. The booleans are the real engine's.
#include "engine/compile/nested_jobs.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "engine/model/evaluate_model.hpp"
#include "tests/arrangement/test_meshes.hpp"
#include "tools/meshdiff/metrics.hpp"

namespace csgeval::compile {
namespace {

// The union of the given meshes, as a nested boolean's input.
Compiled union_of(std::vector<TriangleMesh> meshes) {
  Compiled c;
  c.dimension = geometry::Dimension::k3;
  std::vector<Expression> leaves;
  for (uint32_t l = 0; l < meshes.size(); ++l) {
    leaves.push_back(Expression::of_leaf(l));
    c.provenance.push_back({"cube", {}, std::nullopt});
  }
  c.triangle_provenance.resize(meshes.size());
  c.expression = Expression::operation(Expression::Kind::kUnion, std::move(leaves));
  c.meshes = std::move(meshes);
  return c;
}

struct Engine {
  Warnings unused;
  geometry::Context ctx{"t.csg", ".", unused};
  ModelOptions options;
  // Evaluates with the real engine; says so (with the volume) in the job's messages; the jobs
  // started first sleep longest, so that on two threads they finish last.
  BooleanEvaluator evaluator() {
    return [this](const Compiled& sub, Warnings& messages) {
      const std::string name = sub.provenance.at(0).node;
      if (name == "fails") throw std::runtime_error("job failed");
      std::this_thread::sleep_for(std::chrono::milliseconds(name == "slow" ? 60 : 0));
      ModelStats stats;
      TriangleMesh mesh = evaluate_compiled(sub, ctx, options, stats, false);
      messages.add("t.csg", {}, "volume " + std::to_string(tools::mesh_figures(mesh).volume));
      return mesh;
    };
  }
};

TEST(NestedJobs, ChildrenFirstAndMessagesInWalkOrder) {
  const tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
  Engine engine;
  const BooleanEvaluator evaluate = engine.evaluator();
  Warnings walk;
  NestedJobs jobs(evaluate, walk, true);
  Compiled slow = union_of({testing::cube(1), testing::cube(1, {0.5, 0, 0})});  // volume 1.5
  slow.provenance[0].node = "slow";
  const uint32_t a = jobs.start(std::move(slow), {}, {}, {});
  walk.add("t.csg", {}, "walk 1");
  const uint32_t b = jobs.start(union_of({testing::cube(2)}), {}, {}, {});  // volume 8
  walk.add("t.csg", {}, "walk 2");
  // A job over a's result (moved by +10 in x before its union) and a cube: volume 1.5 + 1.
  PendingTransforms shift;
  geometry::Matrix4 m{};
  for (int k = 0; k < 4; ++k) m[k][k] = 1;
  m[0][3] = 10;
  shift.add(0, 1, m);
  const uint32_t c = jobs.start(union_of({TriangleMesh{}, testing::cube(1)}), {{0, a}}, std::move(shift), {});
  walk.add("t.csg", {}, "walk 3");
  jobs.wait();
  EXPECT_DOUBLE_EQ(tools::mesh_figures(jobs.take(b)).volume, 8);
  const TriangleMesh result = jobs.take(c);
  const tools::MeshFigures f = tools::mesh_figures(result);
  EXPECT_DOUBLE_EQ(f.volume, 2.5);
  EXPECT_EQ(f.bbox[1].x, 11.5);
  const std::vector<std::string> expected = {
      "WARNING: t.csg:0: volume 1.500000", "WARNING: t.csg:0: walk 1", "WARNING: t.csg:0: volume 8.000000",
      "WARNING: t.csg:0: walk 2", "WARNING: t.csg:0: volume 2.500000", "WARNING: t.csg:0: walk 3"};
  EXPECT_EQ(walk.messages(), expected);
}

TEST(NestedJobs, TheFirstFailureOfASequentialWalkIsThrown) {
  const tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
  Engine engine;
  const BooleanEvaluator evaluate = engine.evaluator();
  auto named = [](const char* node) {
    Compiled c = union_of({testing::cube(1)});
    c.provenance[0].node = node;
    return c;
  };
  {
    Warnings walk;
    NestedJobs jobs(evaluate, walk, true);
    jobs.start(named("slow"), {}, {}, {});
    const uint32_t failing = jobs.start(named("fails"), {}, {}, {});
    // The parent of a failed job fails with it, without running.
    jobs.start(union_of({TriangleMesh{}}), {{0, failing}}, {}, {});
    EXPECT_THROW(
        try { jobs.wait(); } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "job failed");
          throw;
        },
        std::runtime_error);
  }
  {
    // The walk failed after one job had started and before the failing one: the walk's error.
    Warnings walk;
    NestedJobs jobs(evaluate, walk, true);
    jobs.start(named("slow"), {}, {}, {});
    const uint32_t at_walk_error = jobs.started();
    jobs.start(named("fails"), {}, {}, {});
    EXPECT_THROW(jobs.wait(std::make_exception_ptr(std::logic_error("walk failed")), at_walk_error), std::logic_error);
  }
}

}  // namespace
}  // namespace csgeval::compile
