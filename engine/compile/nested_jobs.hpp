// The nested booleans of one tree walk (compile.hpp: a boolean under a rotation is evaluated on
// its own), evaluated concurrently when more than one thread may run: a nested boolean starts
// once the nested booleans among its leaves are done, so that siblings (a tree's branches, the
// parts of a lamp) run side by side. Everything they produce comes out as a sequential walk
// gives it: each result is the same mesh (the engine is deterministic), the messages of a nested
// boolean are put where the walk had got to when it was started, and of several failures the
// one a sequential walk meets first is thrown.
#pragma once

#include <tbb/task_group.h>

#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>

#include "base/diagnostics.hpp"
#include "engine/compile/compile.hpp"
#include "engine/compile/compiled.hpp"
#include "engine/compile/pending_transforms.hpp"

namespace csgeval::compile {

class NestedJobs {
 public:
  // Runs on the finished result of a job, in the job: the per-triangle provenance it keeps.
  using Finish = std::function<std::vector<Provenance>(const TriangleMesh& result, const Compiled& sub)>;

  // `concurrent` false: every job runs at once, in start(), with `warnings` as its messages.
  NestedJobs(const BooleanEvaluator& evaluate, Warnings& warnings, bool concurrent)
      : evaluate_(evaluate), warnings_(warnings), concurrent_(concurrent) {}
  NestedJobs(const NestedJobs&) = delete;
  NestedJobs& operator=(const NestedJobs&) = delete;
  ~NestedJobs();

  // A job for `sub`, whose leaves `children` (leaf of sub, job) are the results of earlier jobs
  // (their meshes in sub are placeholders), with `transforms` to apply to sub's leaves once they
  // are all there. Returns its number.
  uint32_t start(Compiled sub, std::vector<std::pair<uint32_t, uint32_t>> children, PendingTransforms transforms,
                 Finish finish);
  // Waits for every job, puts their messages in place and rethrows the first failure (in the
  // order of a sequential walk: the job started first; `walk_error`, thrown by the walk itself
  // after `walk_jobs` jobs had started, goes before the failures of the jobs started after it).
  void wait(std::exception_ptr walk_error = nullptr, uint32_t walk_jobs = 0);
  uint32_t started() const { return uint32_t(jobs_.size()); }
  // A finished job's result and its triangles' provenance (once, after wait()).
  TriangleMesh take(uint32_t job) { return std::move(jobs_[job].result); }
  std::vector<Provenance> take_provenance(uint32_t job) { return std::move(jobs_[job].triangle_provenance); }

 private:
  struct Job {
    Compiled sub;
    std::vector<std::pair<uint32_t, uint32_t>> children;
    PendingTransforms transforms;
    Finish finish;
    TriangleMesh result;
    std::vector<Provenance> triangle_provenance;
    Warnings warnings;           // its messages (concurrent jobs)
    size_t warnings_at = 0;      // how many messages the walk had made when it was started
    std::exception_ptr error;
    uint32_t waiting = 0;        // children not finished yet
    int parent = -1;             // the job that has this one's result among its leaves
    bool done = false;
    bool uncached = false;       // evaluated on its own (the same job's result was not kept)
  };
  // A boolean evaluated once for every job that is the same (same_boolean.hpp): by its first
  // job, the leader; jobs that come while it runs follow it and take its result when it is done.
  struct Entry {
    uint64_t hash = 0;
    uint32_t leader = 0;
    Compiled input;          // the leader's leaves and expression, once it is done
    bool done = false;
    bool usable = false;     // done without messages or failure: the result stands for every same job
    TriangleMesh result;
    std::vector<uint32_t> followers;
  };
  void run(uint32_t job);
  void launch(uint32_t job);
  // Under mutex_: the entry `job` (its leaves in place, `hash` theirs) is the same as, or leads
  // (`leads` set; nullptr when it is not kept: more than the entries may hold).
  Entry* entry_for(uint32_t job, uint64_t hash, bool& leads);
  // Ends a job: done, and its parent launched when it was the last child the parent waited for.
  void complete(Job& job);
  // The leader is done: its entry takes its input and result, its followers end with the result
  // (or, when it is not usable, run on their own).
  void settle(Entry& entry, Job& leader, bool usable);

  const BooleanEvaluator& evaluate_;
  Warnings& warnings_;
  const bool concurrent_;
  std::deque<Job> jobs_;  // (a deque: jobs do not move when more start; indexed under mutex_)
  std::deque<Entry> entries_;
  std::unordered_multimap<uint64_t, uint32_t> entry_of_hash_;
  size_t kept_triangles_ = 0;  // in the entries' inputs and results
  std::mutex mutex_;
  tbb::task_group group_;
};

}  // namespace csgeval::compile
