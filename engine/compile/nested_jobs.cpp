#include "engine/compile/nested_jobs.hpp"

#include <tbb/task_arena.h>

#include <algorithm>

namespace csgeval::compile {

namespace {

// The evaluation of a boolean recurses once per level of its expression; a worker thread's
// stack is the library's default, not the walk's large one (large_stack.hpp), so a deep
// expression is evaluated on the walk's thread.
constexpr size_t kDeepestOnAWorker = 256;

size_t depth_of(const Expression& root) {
  size_t deepest = 0;
  std::vector<std::pair<const Expression*, size_t>> todo{{&root, 1}};
  while (!todo.empty()) {
    auto [e, d] = todo.back();
    todo.pop_back();
    deepest = std::max(deepest, d);
    for (const Expression& o : e->operands) todo.push_back({&o, d + 1});
  }
  return deepest;
}

}  // namespace

NestedJobs::~NestedJobs() {
  // The walk failed before wait(): its jobs still use this object.
  group_.wait();
}

uint32_t NestedJobs::start(Compiled sub, std::vector<std::pair<uint32_t, uint32_t>> children, PendingTransforms transforms,
                           Finish finish) {
  const uint32_t id = uint32_t(jobs_.size());
  const bool deep = concurrent_ && depth_of(sub.expression) > kDeepestOnAWorker;
  if (deep) group_.wait();  // its children done, it runs here, now
  bool ready;
  {
    std::lock_guard lock(mutex_);
    Job& j = jobs_.emplace_back();
    j.sub = std::move(sub);
    j.children = std::move(children);
    j.transforms = std::move(transforms);
    j.finish = std::move(finish);
    j.warnings_at = warnings_.entries().size();
    for (auto [leaf, child] : j.children)
      if (!jobs_[child].done) {
        jobs_[child].parent = int(id);
        ++j.waiting;
      }
    ready = j.waiting == 0;
  }
  if (deep) run(id);
  else if (ready) launch(id);
  // Run here: its failure stops the walk now, as it always did.
  if ((deep || !concurrent_) && jobs_[id].error) std::rethrow_exception(jobs_[id].error);
  return id;
}

void NestedJobs::launch(uint32_t id) {
  if (concurrent_) group_.run([this, id] { run(id); });
  else run(id);
}

void NestedJobs::run(uint32_t id) {
  Job* j;
  std::vector<Job*> children;
  {
    std::lock_guard lock(mutex_);
    j = &jobs_[id];
    for (auto [leaf, child] : j->children) children.push_back(&jobs_[child]);
  }
  // Until it is done, only this job writes its fields; its children are done.
  try {
    for (size_t c = 0; c < children.size(); ++c) {
      if (children[c]->error) std::rethrow_exception(children[c]->error);
      j->sub.meshes[j->children[c].first] = std::move(children[c]->result);
    }
    j->transforms.apply(0, uint32_t(j->sub.meshes.size()), j->sub.meshes);
    // Isolated: while this job's own parallel loops wait, the thread takes none of the other
    // jobs (each would nest on its stack, which a worker thread has little of).
    tbb::this_task_arena::isolate([&] { j->result = evaluate_(j->sub, concurrent_ ? j->warnings : warnings_); });
    if (j->finish) j->triangle_provenance = j->finish(j->result, j->sub);
  } catch (...) {
    j->error = std::current_exception();
  }
  j->sub = {};
  int ready = -1;
  {
    std::lock_guard lock(mutex_);
    j->done = true;
    if (j->parent >= 0 && --jobs_[j->parent].waiting == 0) ready = j->parent;
  }
  if (ready >= 0) launch(uint32_t(ready));
}

void NestedJobs::wait(std::exception_ptr walk_error, uint32_t walk_jobs) {
  group_.wait();
  if (concurrent_) {
    // Each job's messages where a sequential walk would have made them.
    std::vector<std::pair<size_t, const Warnings*>> inserts;
    for (const Job& j : jobs_)
      if (!j.warnings.entries().empty()) inserts.push_back({j.warnings_at, &j.warnings});
    if (!inserts.empty()) {
      Warnings merged;
      const std::vector<Warning> walk = warnings_.entries();
      size_t next = 0;
      for (size_t i = 0; i <= walk.size(); ++i) {
        for (; next < inserts.size() && inserts[next].first == i; ++next)
          for (const Warning& w : inserts[next].second->entries()) merged.append(w);
        if (i < walk.size()) merged.append(walk[i]);
      }
      warnings_ = std::move(merged);
    }
  }
  for (uint32_t id = 0; id < jobs_.size(); ++id) {
    if (walk_error && id >= walk_jobs) break;
    if (jobs_[id].error) std::rethrow_exception(jobs_[id].error);
  }
  if (walk_error) std::rethrow_exception(walk_error);
}

}  // namespace csgeval::compile
