// NestedJobs (engine/compile/nested_jobs.hpp) on two threads: a job whose leaves are earlier
// jobs' results starts after them and sees their results with its transforms applied; messages
// come out in the order of a sequential walk however the jobs interleave; of several failures,
// the one a sequential walk meets first is thrown. The booleans are the real engine's.
#include "engine/compile/nested_jobs.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <atomic>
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

// Jobs that are the same boolean (the same leaves and expression, whatever their provenance)
// are evaluated once: on two threads, a job that comes while the same one runs takes its result
// when it is done; on one, it finds the result kept. Each still gets its own Finish.
TEST(NestedJobs, TheSameBooleanIsEvaluatedOnce) {
  for (bool concurrent : {true, false}) {
    const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, concurrent ? 2 : 1);
    Engine engine;
    std::atomic<int> calls{0};
    const BooleanEvaluator evaluate = [&](const Compiled& sub, Warnings&) {
      ++calls;
      std::this_thread::sleep_for(std::chrono::milliseconds(sub.provenance.at(0).node == "slow" ? 60 : 0));
      ModelStats stats;
      return evaluate_compiled(sub, engine.ctx, engine.options, stats, false);
    };
    // Each job's provenance says which job it is: Finish sees the job's own leaves.
    const NestedJobs::Finish finish = [](const TriangleMesh& mesh, const Compiled& sub) {
      return std::vector<Provenance>(mesh.triangles.size(), sub.provenance.at(0));
    };
    auto two_cubes = [](const char* node) {
      Compiled c = union_of({testing::cube(1), testing::cube(1, {0.5, 0, 0})});  // volume 1.5
      c.provenance[0].node = node;
      return c;
    };
    Warnings walk;
    NestedJobs jobs(evaluate, walk, concurrent);
    const uint32_t a = jobs.start(two_cubes("slow"), {}, {}, finish);
    const uint32_t b = jobs.start(two_cubes("b"), {}, {}, finish);
    const uint32_t c = jobs.start(union_of({testing::cube(2)}), {}, {}, finish);  // another boolean
    auto moved_by_10 = [] {
      PendingTransforms shift;
      geometry::Matrix4 m{};
      for (int k = 0; k < 4; ++k) m[k][k] = 1;
      m[0][3] = 10;
      shift.add(0, 1, m);
      return shift;
    };
    // Over two more of a's kind (their results are taken as d's and e's leaves), moved alike:
    // the same boolean again.
    const uint32_t a2 = jobs.start(two_cubes("a2"), {}, {}, finish);
    const uint32_t a3 = jobs.start(two_cubes("a3"), {}, {}, finish);
    const uint32_t d = jobs.start(union_of({TriangleMesh{}, testing::cube(1)}), {{0, a2}}, moved_by_10(), finish);
    const uint32_t e = jobs.start(union_of({TriangleMesh{}, testing::cube(1)}), {{0, a3}}, moved_by_10(), finish);
    jobs.wait();
    EXPECT_EQ(calls.load(), 3) << "concurrent " << concurrent;  // a, c and d
    const TriangleMesh ra = jobs.take(a), rb = jobs.take(b), rd = jobs.take(d), re = jobs.take(e);
    EXPECT_EQ(ra.triangles, rb.triangles);
    EXPECT_EQ(ra.vertices, rb.vertices);
    EXPECT_DOUBLE_EQ(tools::mesh_figures(rb).volume, 1.5);
    EXPECT_DOUBLE_EQ(tools::mesh_figures(jobs.take(c)).volume, 8);
    EXPECT_EQ(rd.vertices, re.vertices);
    EXPECT_DOUBLE_EQ(tools::mesh_figures(re).volume, 2.5);
    const std::vector<Provenance> pa = jobs.take_provenance(a), pb = jobs.take_provenance(b);
    ASSERT_EQ(pb.size(), rb.triangles.size());
    EXPECT_EQ(pa.at(0).node, "slow");
    EXPECT_EQ(pb.at(0).node, "b");
    EXPECT_TRUE(walk.messages().empty());
  }
}

// A boolean whose evaluation has messages is not taken for another: each same job is evaluated
// and says what it says, in walk order.
TEST(NestedJobs, BooleansWithMessagesAreEachEvaluated) {
  const tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
  Engine engine;
  const BooleanEvaluator evaluate = engine.evaluator();  // says the volume
  Warnings walk;
  NestedJobs jobs(evaluate, walk, true);
  Compiled slow = union_of({testing::cube(1)});
  slow.provenance[0].node = "slow";
  jobs.start(std::move(slow), {}, {}, {});
  walk.add("t.csg", {}, "walk 1");
  jobs.start(union_of({testing::cube(1)}), {}, {}, {});
  jobs.wait();
  const std::vector<std::string> expected = {"WARNING: t.csg:0: volume 1.000000", "WARNING: t.csg:0: walk 1",
                                             "WARNING: t.csg:0: volume 1.000000"};
  EXPECT_EQ(walk.messages(), expected);
}

}  // namespace
}  // namespace csgeval::compile
