// The evaluator: OpenSCAD 2021.01's expression evaluation and module instantiation, step for step
// where the steps can be seen (which contexts exist and hold what, the order arguments are
// evaluated in, which messages come when), producing the node tree a .csg file writes.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "parser/ast.hpp"
#include "scad/context.hpp"
#include "scad/session.hpp"
#include "scad/syntax.hpp"
#include "scad/value.hpp"

namespace csgeval::scad {

// OpenSCAD's EvaluationException (recursion, loop limits, failed assertions, hard warnings): it
// unwinds the whole evaluation, each call on the way printing a TRACE line while trace_depth lasts.
struct EvaluationError {
  int trace_depth = 12;
};

// A node of the result tree: what one line (or block) of the .csg file holds.
struct Node {
  std::string name;
  std::vector<parser::Argument> arguments;
  std::vector<Node> children;
  const Instantiation* instantiation = nullptr;  // its modifiers and place
};
using NodeList = std::vector<Node>;

class Interpreter;

// The names the builtins use, interned once.
struct BuiltinNames;

class Interpreter {
 public:
  explicit Interpreter(Session& session);
  ~Interpreter();

  // Evaluates the main file; the root's children (all of them when an error stopped the run: none).
  NodeList run(const FileModule& main);

  Session& session;
  const Symbols& symbols() const { return session.symbols; }
  BuiltinNames& names() const { return *names_; }

  // --- contexts (interpreter_context.cpp) ---
  // A context on the dynamic stack for as long as this lives (OpenSCAD's ContextHandle).
  class Scoped {
   public:
    Scoped(Interpreter& in, ContextKind kind, Context* parent);
    ~Scoped();
    Scoped(const Scoped&) = delete;
    Scoped& operator=(const Scoped&) = delete;
    Context* get() const { return ref_.get(); }
    Context* operator->() const { return ref_.get(); }
    const ContextRef& ref() const { return ref_; }

   private:
    Interpreter& in_;
    ContextRef ref_;
  };
  // An existing context on the dynamic stack for as long as this lives.
  class OnStack {
   public:
    OnStack(Interpreter& in, Context* c) : in_(in) { in.stack.push_back(c); }
    ~OnStack() { in_.stack.pop_back(); }
    OnStack(const OnStack&) = delete;
    OnStack& operator=(const OnStack&) = delete;

   private:
    Interpreter& in_;
  };
  const Value& lookup(const Context* c, Symbol name, bool silent, Location where);
  void set(Context* c, Symbol name, Value v);
  bool has_local(const Context* c, Symbol name) const;
  const std::string& folder(const Context* c) const { return *c->document_folder; }
  void warn(Location where, const Context* c, const std::string& text);
  void message(MessageGroup group, Location where, const Context* c, const std::string& text);

  // --- arguments (arguments.cpp) ---
  using Resolved = std::vector<std::pair<Symbol, const Expression*>>;
  // EvalContext::resolveArguments, in the order OpenSCAD's unordered_map yields them.
  Resolved resolve_arguments(const Context& call, const AssignmentList& parameters, const AssignmentList* optional,
                             bool silent);
  // Context::setVariables: defaults (in the parent), then the resolved arguments.
  void set_variables(Context* c, Context* call, const AssignmentList& parameters, const AssignmentList* optional = nullptr,
                     bool user_module = false);
  // EvalContext::getArgValue(i, in): the i-th argument evaluated (in `call` by default).
  Value argument(Context* call, std::size_t i, Context* in = nullptr);
  std::size_t argument_count(const Context* call) const { return call->arguments ? call->arguments->size() : 0; }
  Symbol argument_name(const Context* call, std::size_t i) const { return (*call->arguments)[i].name; }
  // EvalContext::assignTo: sequential assignments into `target` (let).
  void assign_sequentially(const AssignmentList& list, Context* target, Location where);
  // LocalScope::apply: a scope's assignments evaluated into `c`.
  void apply_scope(const Scope& scope, Context* c);

  // --- expressions (evaluate_expression.cpp, comprehension.cpp, call_function.cpp) ---
  Value evaluate(const Expression& e, Context* c);
  Value call(const CallExpr& call, Context* c);
  Value evaluate_function(const std::string& name, const Expression* body, const AssignmentList& parameters,
                          const ContextRef& closure, Context* call, Location where);
  Value call_named_function(Context* c, Symbol name, Context* call);
  const Expression* assert_step(const WithArgumentsExpr& e, Context* c);
  const Expression* echo_step(const WithArgumentsExpr& e, Context* c);
  void check_assertion(Context* c, Context* call);
  void comprehension(const Expression& e, Context* c, std::vector<Value>& out);
  Value binary(const BinaryExpr& e, Context* c);

  // --- modules (instantiate.cpp, control_modules.cpp, builtin_*.cpp) ---
  std::optional<Node> instantiate(const Instantiation& inst, Context* c);
  void check_camera_variables(const Context* file);
  NodeList instantiate_children(const Scope& scope, Context* c);
  std::optional<Node> instantiate_named_module(Context* c, const Instantiation& inst, Context* call);
  std::optional<Node> instantiate_user_module(const ModuleDefinition& m, const ContextRef& definition,
                                              const Instantiation& inst, Context* call);
  std::optional<Node> instantiate_builtin(const Instantiation& inst, Context* call);
  std::optional<Node> instantiate_control(const Instantiation& inst, Context* call, int which);
  Value call_builtin(Symbol name, Context* call, bool& found);

  // A used library's file context (FileContext::initializeModule), fresh for each call as in
  // OpenSCAD unless an earlier one could not have differed (no message, no $-variable from the
  // caller, no random numbers).
  ContextRef library_context(const FileModule& library);
  const FileModule* used_library(const std::string& path) const;

  // --- recursion and loops ---
  bool stack_exhausted();
  void enter_frame(uint32_t cost) { virtual_stack_ += cost; }
  void leave_frame(uint32_t cost) { virtual_stack_ -= cost; }

  std::vector<Context*> stack;        // live contexts, oldest first
  std::vector<Symbol> module_names;   // StaticModuleNameStack (parent_module(), $parent_modules)
  std::mt19937 random;                // rands(); seeded like OpenSCAD's (time + pid) until a seed is given
  ContextRef builtin_root;
  uint64_t impure_events = 0;         // messages, rands, $-lookups reaching a caller (library caching)
  std::size_t dynamic_floor = 0;      // $-lookups below this stack index count as impure

  // FunctionCall's tail-call caches (prepareTailCallContext keeps them in the AST node).
  struct TailCall {
    bool resolved_known = false;
    Resolved resolved;
    std::vector<std::pair<Symbol, Value>> defaults;
  };
  std::unordered_map<const CallExpr*, TailCall> tail_calls;

 private:
  BuiltinNames* names_;
  uint64_t virtual_stack_ = 0;
  const char* stack_base_ = nullptr;
  std::unordered_map<const FileModule*, ContextRef> pure_libraries_;
  std::vector<Value (*)(Interpreter&, Context*)> builtin_functions_;  // by Symbol
  std::vector<char> builtin_known_;
};

// OpenSCAD stops a recursion when its C++ stack use passes the stack's limit (StackCheck). These
// are its frames' sizes, estimated from the deepest recursions OpenSCAD 2021.01 evaluates
// (a function call itself is small; a binary operator's or a vector's evaluation is not).
inline constexpr uint32_t kStackCostCall = 64;
inline constexpr uint32_t kStackCostBinary = 897;
inline constexpr uint32_t kStackCostVector = 881;
inline constexpr uint32_t kStackCostUserModule = 1200;
inline constexpr uint32_t kStackCostBuiltinModule = 1186;

// RAII for a frame of the recursion estimate.
class Frame {
 public:
  Frame(Interpreter& in, uint32_t cost) : in_(in), cost_(cost) { in.enter_frame(cost); }
  ~Frame() { in_.leave_frame(cost_); }

 private:
  Interpreter& in_;
  uint32_t cost_;
};

}  // namespace csgeval::scad
