#include "engine/compile/nested_jobs.hpp"

#include <tbb/task_arena.h>

#include <algorithm>

#include "engine/compile/same_boolean.hpp"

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
  Entry* entry = nullptr;
  bool leads = false;
  try {
    for (size_t c = 0; c < children.size(); ++c) {
      if (children[c]->error) std::rethrow_exception(children[c]->error);
      j->sub.meshes[j->children[c].first] = std::move(children[c]->result);
    }
    j->transforms.apply(0, uint32_t(j->sub.meshes.size()), j->sub.meshes);
    if (!j->uncached) {
      const uint64_t hash = boolean_hash(j->sub);
      std::lock_guard lock(mutex_);
      entry = entry_for(id, hash, leads);
      if (entry && !leads && !entry->done) {
        entry->followers.push_back(id);  // its leader ends it
        return;
      }
    }
    if (entry && !leads) {
      j->result = entry->result;  // (a done entry does not change)
      if (j->finish) j->triangle_provenance = j->finish(j->result, j->sub);
    } else {
      const size_t messages_before = concurrent_ ? 0 : warnings_.entries().size();
      // Isolated: while this job's own parallel loops wait, the thread takes none of the other
      // jobs (each would nest on its stack, which a worker thread has little of).
      tbb::this_task_arena::isolate([&] { j->result = evaluate_(j->sub, concurrent_ ? j->warnings : warnings_); });
      const size_t messages = concurrent_ ? j->warnings.entries().size() : warnings_.entries().size() - messages_before;
      if (j->finish) j->triangle_provenance = j->finish(j->result, j->sub);
      if (leads) {
        leads = false;  // (settled: not again below)
        settle(*entry, *j, messages == 0);
      }
    }
  } catch (...) {
    j->error = std::current_exception();
    if (leads) settle(*entry, *j, false);
  }
  j->sub = {};
  complete(*j);
}

NestedJobs::Entry* NestedJobs::entry_for(uint32_t id, uint64_t hash, bool& leads) {
  // Leaves and results kept for jobs yet to come, at most (their meshes: about 50 bytes a triangle).
  constexpr size_t kMostKeptTriangles = 2'000'000;
  const Compiled& sub = jobs_[id].sub;
  for (auto [it, end] = entry_of_hash_.equal_range(hash); it != end; ++it) {
    Entry& e = entries_[it->second];
    if (same_boolean(e.done ? e.input : jobs_[e.leader].sub, sub)) {
      leads = false;
      return &e;
    }
  }
  const size_t triangles = leaf_triangles(sub);
  if (kept_triangles_ + triangles > kMostKeptTriangles) return nullptr;
  kept_triangles_ += triangles;
  Entry& e = entries_.emplace_back();
  e.hash = hash;
  e.leader = id;
  entry_of_hash_.insert({hash, uint32_t(entries_.size() - 1)});
  leads = true;
  return &e;
}

void NestedJobs::settle(Entry& entry, Job& leader, bool usable) {
  std::vector<std::pair<uint32_t, Job*>> followers;
  {
    std::lock_guard lock(mutex_);
    entry.done = true;
    if (usable) {
      entry.input.dimension = leader.sub.dimension;
      entry.input.through_cgal = leader.sub.through_cgal;
      entry.input.meshes = std::move(leader.sub.meshes);
      entry.input.expression = std::move(leader.sub.expression);
      entry.result = leader.result;
      entry.usable = true;
      kept_triangles_ += entry.result.triangles.size();
    } else {
      // Not kept: later same jobs find no entry and lead one of their own.
      for (auto [it, end] = entry_of_hash_.equal_range(entry.hash); it != end; ++it)
        if (&entries_[it->second] == &entry) {
          entry_of_hash_.erase(it);
          break;
        }
      kept_triangles_ -= leaf_triangles(leader.sub);
    }
    for (uint32_t f : entry.followers) followers.push_back({f, &jobs_[f]});
    entry.followers.clear();
  }
  for (auto [id, f] : followers) {
    if (!usable) {
      f->uncached = true;
      launch(id);
      continue;
    }
    try {
      f->result = entry.result;
      if (f->finish) f->triangle_provenance = f->finish(f->result, f->sub);
    } catch (...) {
      f->error = std::current_exception();
    }
    f->sub = {};
    complete(*f);
  }
}

void NestedJobs::complete(Job& job) {
  int ready = -1;
  {
    std::lock_guard lock(mutex_);
    job.done = true;
    if (job.parent >= 0 && --jobs_[job.parent].waiting == 0) ready = job.parent;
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
