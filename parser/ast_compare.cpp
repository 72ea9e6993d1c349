#include "parser/ast_compare.hpp"

#include <utility>

namespace csgeval::parser {

bool equal_ignoring_locations(const std::vector<Node>& a, const std::vector<Node>& b) {
  std::vector<std::pair<const std::vector<Node>*, const std::vector<Node>*>> todo{{&a, &b}};
  while (!todo.empty()) {
    auto [x, y] = todo.back();
    todo.pop_back();
    if (x->size() != y->size()) return false;
    for (std::size_t i = 0; i < x->size(); ++i) {
      const Node& m = (*x)[i];
      const Node& n = (*y)[i];
      if (m.name != n.name || m.modifiers != n.modifiers || m.arguments.size() != n.arguments.size())
        return false;
      for (std::size_t j = 0; j < m.arguments.size(); ++j)
        if (m.arguments[j].name != n.arguments[j].name || !(m.arguments[j].value == n.arguments[j].value))
          return false;
      todo.emplace_back(&m.children, &n.children);
    }
  }
  return true;
}

}  // namespace csgeval::parser
