// csgeval: the command line over the library. Reads a `.csg` file, evaluates it, writes the solid.
// Exit status: 0 success, 1 error (message on stderr), 2 bad usage.
#include <cstdio>
#include <exception>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "engine/version.hpp"
#include "parser/diagnostics.hpp"
#include "parser/parse.hpp"

namespace {

using csgeval::parser::Ast;
using csgeval::parser::Node;

constexpr int kSuccess = 0, kFailure = 1, kBadUsage = 2;

constexpr const char* kHelp =
    "usage: csgeval [options] MODEL.csg -o OUTPUT\n"
    "\n"
    "Evaluates an OpenSCAD .csg file (what `openscad -o MODEL.csg MODEL.scad` writes) exactly and\n"
    "writes the resulting solid.\n"
    "\n"
    "options:\n"
    "  -o, --output FILE  write the result to FILE\n"
    "  --dump-ast         print the parsed tree as canonical .csg text on stdout\n"
    "  --help             print this help and exit\n"
    "  --version          print the version and exit\n"
    "\n"
    "exit status: 0 success, 1 error (the message is on stderr), 2 bad usage\n";

struct CommandLine {
  bool help = false;
  bool version = false;
  bool dump_ast = false;
  std::string input;
  std::optional<std::string> output;
};

struct UsageError {
  std::string message;
};

// The value of an option that takes one: `--output FILE`, `--output=FILE` or `-o FILE`.
std::string option_value(std::string_view option, const std::vector<std::string_view>& args,
                         std::size_t& i) {
  if (std::size_t eq = args[i].find('='); eq != std::string_view::npos && args[i].starts_with("--"))
    return std::string(args[i].substr(eq + 1));
  if (i + 1 == args.size()) throw UsageError{"option " + std::string(option) + " needs a file name"};
  return std::string(args[++i]);
}

CommandLine parse_command_line(const std::vector<std::string_view>& args) {
  CommandLine cl;
  bool only_files = false;
  std::vector<std::string> inputs;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view a = args[i];
    if (only_files || a.empty() || a[0] != '-' || a == "-") {
      inputs.emplace_back(a);
    } else if (a == "--") {
      only_files = true;
    } else if (a == "--help" || a == "-h") {
      cl.help = true;
    } else if (a == "--version") {
      cl.version = true;
    } else if (a == "--dump-ast") {
      cl.dump_ast = true;
    } else if (a == "-o" || a == "--output" || a.starts_with("--output=")) {
      if (cl.output) throw UsageError{"more than one output file"};
      cl.output = option_value("-o", args, i);
      if (cl.output->empty()) throw UsageError{"empty output file name"};
    } else {
      throw UsageError{"unknown option '" + std::string(a) + "'"};
    }
  }
  if (cl.help || cl.version) return cl;
  if (inputs.empty()) throw UsageError{"no input file"};
  if (inputs.size() > 1) throw UsageError{"more than one input file ('" + inputs[1] + "')"};
  cl.input = inputs[0];
  if (!cl.output && !cl.dump_ast) throw UsageError{"no output file (-o FILE)"};
  return cl;
}

void print_to_stdout(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
    throw csgeval::Error("cannot write to stdout");
}

// ---- Evaluation stand-in, until engine/ provides it -------------------------------------------

bool is_primitive(const std::string& name) {
  static const std::set<std::string, std::less<>> kPrimitives = {
      "cube", "sphere", "cylinder", "polyhedron", "square", "circle", "polygon", "import", "surface", "text"};
  return kPrimitives.count(name) > 0;
}

// Pre-order walk of `nodes` that skips disabled (`*`) and background (`%`) subtrees, as OpenSCAD
// renders; returns the first node `wanted` accepts. An explicit stack: the tree may be deep.
template <class Wanted>
const Node* find_first(const std::vector<Node>& nodes, Wanted wanted) {
  std::vector<const Node*> todo;
  auto push = [&](const std::vector<Node>& v) {
    for (auto it = v.rbegin(); it != v.rend(); ++it) todo.push_back(&*it);
  };
  push(nodes);
  while (!todo.empty()) {
    const Node* n = todo.back();
    todo.pop_back();
    if (n->modifiers & (csgeval::parser::kDisable | csgeval::parser::kBackground)) continue;
    if (wanted(*n)) return n;
    push(n->children);
  }
  return nullptr;
}

// The first primitive that would be rendered: inside the first `!` subtree if there is one.
const Node* first_geometry_node(const Ast& ast) {
  auto primitive = [](const Node& n) { return is_primitive(n.name); };
  const Node* root = find_first(ast.roots, [](const Node& n) { return n.modifiers & csgeval::parser::kRoot; });
  if (root && primitive(*root)) return root;
  return find_first(root ? root->children : ast.roots, primitive);
}

void evaluate(const Ast& ast, const std::string& /*output*/) {
  const Node* first = first_geometry_node(ast);
  if (!first) throw csgeval::Error(ast.file + ": the top level object is empty");
  throw csgeval::Error("not supported yet: " + first->name + " at " + ast.file + ":" +
                       std::to_string(first->location.line) + ":" + std::to_string(first->location.column));
}

// -----------------------------------------------------------------------------------------------

int run(const CommandLine& cl) {
  if (cl.help) {
    print_to_stdout(kHelp);
    return kSuccess;
  }
  if (cl.version) {
    print_to_stdout(std::string(csgeval::version_string()) + "\n");
    return kSuccess;
  }
  Ast ast = csgeval::parser::parse_file(cl.input);
  if (cl.dump_ast) print_to_stdout(csgeval::parser::to_csg(ast));
  if (cl.output) evaluate(ast, *cl.output);
  return kSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse_command_line(std::vector<std::string_view>(argv + 1, argv + argc)));
  } catch (const UsageError& e) {
    std::fprintf(stderr, "csgeval: %s\nTry 'csgeval --help'.\n", e.message.c_str());
    return kBadUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "csgeval: %s\n", e.what());
    return kFailure;
  }
}
