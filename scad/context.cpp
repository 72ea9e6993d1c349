#include "scad/context.hpp"

#include "scad/expression_text.hpp"
#include "scad/function_value.hpp"

namespace csgeval::scad {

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
    delete c;
    c = parent;
  }
}

std::string function_text(const FunctionObject& f) {
  return "function(" + print_parameters(*f.symbols, *f.parameters) + ") " + print_expression(*f.symbols, *f.body);
}

}  // namespace csgeval::scad
