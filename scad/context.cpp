#include "scad/context.hpp"

#include "scad/expression_text.hpp"
#include "scad/function_value.hpp"

namespace csgeval::scad {

namespace {

// Evaluations create and drop contexts by the million: they are recycled, with their bindings'
// storage, through a free list of this thread's.
struct FreeContexts {
  std::vector<Context*> contexts;
  ~FreeContexts() {
    for (Context* c : contexts) delete c;
  }
};
thread_local FreeContexts free_contexts;

void recycle(Context* c) {
  c->call = ContextRef();
  c->variables.clear();
  c->config.clear();
  c->kind = ContextKind::kPlain;
  c->document_folder = nullptr;
  c->arguments = nullptr;
  c->location = Location{};
  c->children = nullptr;
  c->definitions = nullptr;
  c->file = nullptr;
  if (free_contexts.contexts.size() < 4096) free_contexts.contexts.push_back(c);
  else delete c;
}

}  // namespace

Context* new_context() {
  auto& free = free_contexts.contexts;
  if (free.empty()) return new Context;
  Context* c = free.back();
  free.pop_back();
  return c;
}

ContextRef::ContextRef(Context* c) : c_(c) {
  if (c_) ++c_->references;
}

ContextRef::ContextRef(const ContextRef& o) : c_(o.c_) {
  if (c_) ++c_->references;
}

ContextRef::~ContextRef() {
  // Parent chains can be long (deep recursion): free them iteratively.
  Context* c = c_;
  while (c && --c->references == 0) {
    Context* parent = c->parent.c_;
    c->parent.c_ = nullptr;
    recycle(c);
    c = parent;
  }
}

std::string function_text(const FunctionObject& f) {
  return "function(" + print_parameters(*f.symbols, *f.parameters) + ") " + print_expression(*f.symbols, *f.body);
}

}  // namespace csgeval::scad
