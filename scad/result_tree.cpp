#include "scad/result_tree.hpp"

#include <functional>

namespace csgeval::scad {

NodeList root_of(Session& session, NodeList top_level) {
  Node* root = nullptr;
  const Instantiation* second = nullptr;
  // recursive_find_tag: a second root ends the search of its own siblings only.
  std::function<void(NodeList&)> find = [&](NodeList& children) {
    for (Node& child : children) {
      if (child.instantiation && (child.instantiation->tags & kTagRoot)) {
        if (!root) {
          root = &child;
        } else if (root->instantiation != child.instantiation) {
          second = child.instantiation;
          return;
        }
      }
      find(child.children);
    }
  };
  find(top_level);
  if (second)
    session.messages.log(MessageGroup::kWarning, second->location, session.main_folder, "More than one Root Modifier (!)");
  if (!root) return top_level;
  NodeList only;
  only.push_back(std::move(*root));
  return only;
}

namespace {

parser::Node convert(Node&& n) {
  parser::Node out;
  out.name = std::move(n.name);
  out.arguments = std::move(n.arguments);
  if (n.instantiation) {
    if (n.instantiation->tags & kTagBackground) out.modifiers |= parser::kBackground;
    if (n.instantiation->tags & kTagHighlight) out.modifiers |= parser::kHighlight;
    out.location = {n.instantiation->location.line, n.instantiation->location.column, n.instantiation->location.file};
  }
  out.children.reserve(n.children.size());
  for (Node& c : n.children) out.children.push_back(convert(std::move(c)));
  return out;
}

}  // namespace

parser::Ast to_ast(const Session& session, NodeList nodes, const std::string& file) {
  parser::Ast ast;
  ast.file = file;
  // Files by their SourceFiles index (the main file is 0), named as OpenSCAD's messages name them.
  for (std::size_t i = 1; i < session.files.size(); ++i)
    ast.other_files.push_back(SourceFiles::relative(session.files.path(uint32_t(i)), session.main_folder));
  ast.roots.reserve(nodes.size());
  for (Node& n : nodes) ast.roots.push_back(convert(std::move(n)));
  return ast;
}

}  // namespace csgeval::scad
