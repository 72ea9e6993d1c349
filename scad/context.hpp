// OpenSCAD 2021.01's evaluation contexts (context.cc, evalcontext.cc, modcontext.cc).
//
// A context holds variables and "config variables" ($-names). Ordinary names are found through
// the chain of parents (lexical scope); $-names through the stack of live contexts, newest first
// (dynamic scope). Kinds add what OpenSCAD's subclasses add: an eval context is a call's arguments
// (and its child statements); a module context is a user module's or a file's body, with its local
// functions and modules; the builtin context is the root, holding $fn, $fa, ... and PI.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "scad/syntax.hpp"
#include "scad/value.hpp"

namespace csgeval::scad {

// A name's values in one context, in the order they were set (insert_or_assign).
class Bindings {
 public:
  const Value* find(Symbol name) const {
    if (index_.empty()) {
      for (const auto& b : items_)
        if (b.first == name) return &b.second;
      return nullptr;
    }
    auto it = index_.find(name);
    return it == index_.end() ? nullptr : &items_[it->second].second;
  }
  void set(Symbol name, Value value) {
    if (Value* v = const_cast<Value*>(find(name))) {
      *v = std::move(value);
      return;
    }
    items_.emplace_back(name, std::move(value));
    if (!index_.empty() || items_.size() > 12) {
      if (index_.empty())
        for (uint32_t i = 0; i < items_.size(); ++i) index_.emplace(items_[i].first, i);
      else
        index_.emplace(name, uint32_t(items_.size() - 1));
    }
  }
  bool empty() const { return items_.empty(); }
  const std::vector<std::pair<Symbol, Value>>& items() const { return items_; }
  void clear() {
    items_.clear();
    if (!index_.empty()) index_.clear();
  }

 private:
  std::vector<std::pair<Symbol, Value>> items_;
  std::unordered_map<Symbol, uint32_t> index_;
};

enum class ContextKind : uint8_t { kPlain, kEval, kModule, kFile, kBuiltin };

struct Context;

// An owning, intrusive reference (counts are not atomic; contexts live on one thread).
class ContextRef {
 public:
  ContextRef() = default;
  explicit ContextRef(Context* c);  // takes a new reference
  ContextRef(const ContextRef& o);
  ContextRef(ContextRef&& o) noexcept : c_(o.c_) { o.c_ = nullptr; }
  ContextRef& operator=(ContextRef o) noexcept {
    std::swap(c_, o.c_);
    return *this;
  }
  ~ContextRef();
  Context* get() const { return c_; }
  Context* operator->() const { return c_; }
  explicit operator bool() const { return c_ != nullptr; }

 private:
  Context* c_ = nullptr;
};

struct Context {
  uint32_t references = 0;
  ContextKind kind = ContextKind::kPlain;
  ContextRef parent;
  Bindings variables, config;
  const std::string* document_folder = nullptr;

  // kEval: the call's arguments, where it is, and the instantiation's child statements.
  const AssignmentList* arguments = nullptr;
  Location location;
  const Scope* children = nullptr;

  // kModule and kFile: the module's evaluation context (the call; none for a file) and the
  // scope holding its local functions and modules.
  ContextRef call;
  const Scope* definitions = nullptr;
  const FileModule* file = nullptr;  // kFile: its used libraries
};

// A fresh context (recycled storage when there is some); ContextRef returns it when unused.
Context* new_context();

// A function value: OpenSCAD's FunctionType (the defining context, parameters and body).
struct FunctionObject : HeapObject {
  ContextRef context;
  const AssignmentList* parameters = nullptr;
  const Expression* body = nullptr;
  const Symbols* symbols = nullptr;  // for printing
};

}  // namespace csgeval::scad
