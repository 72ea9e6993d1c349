// Module instantiation (ModuleInstantiation::evaluate, UserModule::instantiate, FileModule's
// instantiateWithFileContext, the contexts' instantiate_module) and used libraries' contexts.
#include <pthread.h>
#include <unistd.h>

#include <chrono>
#include <ctime>

#include "scad/builtin_modules.hpp"
#include "scad/builtin_names.hpp"
#include "scad/expression_text.hpp"
#include "scad/interpreter.hpp"

namespace csgeval::scad {

namespace {

// OpenSCAD's limit: the stack's rlimit (8 MiB here) less 128 KiB.
constexpr uint64_t kVirtualStackLimit = 8 * 1024 * 1024 - 128 * 1024;

const ModuleDefinition* find_module(const Scope* scope, Symbol name) {
  if (!scope) return nullptr;
  auto it = scope->modules.find(name);
  return it == scope->modules.end() ? nullptr : it->second;
}

// The bytes of this thread's stack left below `here` (a guard for the real stack, whatever the
// estimate says). The stack's bounds are read once per thread.
std::size_t stack_left(const char* here) {
  static thread_local const char* lowest = [] {
    pthread_attr_t attr;
    void* base = nullptr;
    std::size_t size = 0;
    if (pthread_getattr_np(pthread_self(), &attr) != 0) return static_cast<const char*>(nullptr);
    pthread_attr_getstack(&attr, &base, &size);
    pthread_attr_destroy(&attr);
    return static_cast<const char*>(base);
  }();
  return lowest ? std::size_t(here - lowest) : std::size_t(-1);
}

struct ModuleNamePushed {
  ModuleNamePushed(std::vector<Symbol>& s, Symbol name) : stack(s) { stack.push_back(name); }
  ~ModuleNamePushed() { stack.pop_back(); }
  std::vector<Symbol>& stack;
};

}  // namespace

Interpreter::Interpreter(Session& s) : session(s), names_(new BuiltinNames(s.symbols)) {
  // OpenSCAD's deterministic_rng starts from time + pid.
  random.seed(uint32_t(std::time(nullptr) + getpid()));
}

Interpreter::~Interpreter() { delete names_; }

bool Interpreter::stack_exhausted() {
  if (virtual_stack_ >= kVirtualStackLimit) return true;
  char here;
  return stack_left(&here) < 256 * 1024;
}

// Camera::updateView after the evaluation: the file's own $vpr, $vpt, $vpd, $vpf override the
// command line's automatic view, with a warning (the command line's camera is automatic unless
// --camera is given, which csgeval has no reason to take).
void Interpreter::check_camera_variables(const Context* file) {
  bool set = false;
  const char* kVectors[] = {"$vpr", "$vpt"};
  for (const char* name : kVectors) {
    const Value* v = file->config.find(session.symbols.intern(name));
    if (!v || v->is_undef()) continue;
    double x, y, z;
    if (v->get_vec3(x, y, z, 0.0)) set = true;
    else warn(Location{}, nullptr, std::string("Unable to convert ") + name + "=" + v->to_echo_string() + " to a vec3 or vec2 of numbers");
  }
  const char* kNumbers[] = {"$vpd", "$vpf"};
  for (const char* name : kNumbers) {
    const Value* v = file->config.find(session.symbols.intern(name));
    if (!v || v->is_undef()) continue;
    if (v->is_number()) set = true;
    else warn(Location{}, nullptr, std::string("Unable to convert ") + name + "=" + v->to_echo_string() + " to a number");
  }
  if (set) warn(Location{}, nullptr, "Viewall and autocenter disabled in favor of $vp*");
}

NodeList Interpreter::run(const FileModule& main) {
  // The builtin context (BuiltinContext::init, then openscad.cc's $preview).
  Scoped root(*this, ContextKind::kBuiltin, nullptr);
  root->document_folder = &session.main_folder;
  builtin_root = root.ref();
  set(root.get(), names().fn, 0.0);
  set(root.get(), names().fs, 2.0);
  set(root.get(), names().fa, 12.0);
  set(root.get(), names().t, 0.0);
  set(root.get(), names().preview, Value());
  set(root.get(), session.symbols.intern("$vpt"), Value(std::vector<Value>{0.0, 0.0, 0.0}));
  set(root.get(), session.symbols.intern("$vpr"), Value(std::vector<Value>{0.0, 0.0, 0.0}));
  set(root.get(), session.symbols.intern("$vpd"), 500.0);
  set(root.get(), session.symbols.intern("$vpf"), 22.5);
  set(root.get(), names().preview, session.options.preview);
  Scoped file(*this, ContextKind::kFile, root.get());
  file->document_folder = &main.folder;
  file->file = &main;
  file->definitions = &main.scope;
  NodeList nodes;
  try {
    apply_scope(main.scope, file.get());
    nodes = instantiate_children(main.scope, file.get());
  } catch (const EvaluationError&) {
    nodes.clear();  // instantiateWithFileContext: the root keeps no child
  } catch (const TooManyValues&) {
    nodes.clear();
    message(MessageGroup::kError, Location{}, nullptr,
            "the program's values would take more than 2 GiB (" + std::to_string(kMaxLiveVectorElements) +
                " vector elements): evaluation stopped");
  }
  try {
    check_camera_variables(file.get());
  } catch (const EvaluationError&) {
  }
  builtin_root = ContextRef();
  // A function literal bound at the top level holds the file's context, which holds it: the
  // cycle would keep both, and every value of the file, after the run (LeakSanitizer found it).
  // Nothing reads these bindings after the run; dropping them breaks the cycle.
  file->variables.clear();
  file->config.clear();
  root->variables.clear();
  root->config.clear();
  return nodes;
}

std::optional<Node> Interpreter::instantiate(const Instantiation& inst, Context* c) {
  Scoped call(*this, ContextKind::kEval, c);
  call->arguments = &inst.arguments;
  call->location = inst.location;
  call->children = &inst.scope;
  try {
    return instantiate_named_module(c, inst, call.get());
  } catch (EvaluationError& error) {
    if (error.trace_depth > 0) {
      message(MessageGroup::kTrace, inst.location, c, "called by '" + symbols().name(inst.name) + "'");
      --error.trace_depth;
    }
    throw;
  }
}

NodeList Interpreter::instantiate_children(const Scope& scope, Context* c) {
  NodeList nodes;
  for (const auto& child : scope.children)
    if (auto node = instantiate(*child, c)) nodes.push_back(std::move(*node));
  return nodes;
}

std::optional<Node> Interpreter::instantiate_named_module(Context* c, const Instantiation& inst, Context* call) {
  for (Context* k = c; k; k = k->parent.get()) {
    if (k->kind == ContextKind::kModule || k->kind == ContextKind::kFile) {
      if (const ModuleDefinition* m = find_module(k->definitions, inst.name)) {
        if (const char* instead = deprecated_module_replacement(symbols().name(inst.name)))
          message(MessageGroup::kDeprecated, Location{}, nullptr,
                  "The " + symbols().name(inst.name) + "() module will be removed in future releases. Use " + instead +
                      " instead.");
        return instantiate_user_module(*m, ContextRef(k), inst, call);
      }
      if (k->kind != ContextKind::kFile) continue;
      for (const std::string& path : k->file->used_libraries) {
        const FileModule* library = used_library(path);
        const ModuleDefinition* m = library ? find_module(&library->scope, inst.name) : nullptr;
        if (!m) continue;
        const ContextRef file = library_context(*library);
        OnStack on(*this, file.get());
        return instantiate_user_module(*m, file, inst, call);
      }
    } else if (k->kind == ContextKind::kBuiltin) {
      return instantiate_builtin(inst, call);
    }
  }
  return std::nullopt;
}

std::optional<Node> Interpreter::instantiate_user_module(const ModuleDefinition& m, const ContextRef& definition,
                                                         const Instantiation& inst, Context* call) {
  if (stack_exhausted()) {
    message(MessageGroup::kError, m.location, definition.get(),
            "Recursion detected calling module '" + symbols().name(inst.name) + "'");
    throw EvaluationError{};
  }
  Frame frame(*this, kStackCostUserModule);
  apply_scope(inst.scope, call);
  Scoped module(*this, ContextKind::kModule, definition.get());
  module->call = ContextRef(call);
  set(module.get(), names().children, double(inst.scope.children.size()));
  ModuleNamePushed pushed(module_names, inst.name);
  set(module.get(), names().parent_modules, double(module_names.size()));
  set_variables(module.get(), call, m.parameters, nullptr, true);
  module->definitions = &m.body;
  for (const Assignment& a : m.body.assignments) {
    if (is_literal(*a.expr) && module->variables.find(a.name))
      warn(a.location, module.get(),
           "Module " + symbols().name(m.name) + ": Parameter " + symbols().name(a.name) + " is overwritten with a literal");
    set(module.get(), a.name, evaluate(*a.expr, module.get()));
  }
  Node node{"group", {}, {}, &inst};
  node.children = instantiate_children(m.body, module.get());
  return node;
}

const FileModule* Interpreter::used_library(const std::string& path) const {
  auto it = session.libraries.find(path);
  return it == session.libraries.end() ? nullptr : it->second.get();
}

// FileContext::initializeModule for a used library, in a context whose parent is the root.
ContextRef Interpreter::library_context(const FileModule& library) {
  if (auto it = pure_libraries_.find(&library); it != pure_libraries_.end()) return it->second;
  Scoped file(*this, ContextKind::kFile, builtin_root.get());
  file->document_folder = &library.folder;
  file->file = &library;
  file->definitions = &library.scope;
  const uint64_t events = impure_events;
  const std::size_t floor = dynamic_floor;
  dynamic_floor = stack.size() - 1;
  try {
    apply_scope(library.scope, file.get());
  } catch (...) {
    dynamic_floor = floor;
    throw;
  }
  dynamic_floor = floor;
  const bool pure = impure_events == events;
  if (pure) pure_libraries_.emplace(&library, file.ref());
  else ++impure_events;  // a caller's own caching must not count on it either
  return file.ref();
}

}  // namespace csgeval::scad
