#include "engine/compile/expression.hpp"

#include <unordered_set>

namespace csgeval::compile {

namespace {

using Kind = Expression::Kind;

// Constants folded and nested operations merged; with `same` (same_solid.hpp), a leaf that is
// the same solid as a sibling leaf already kept is dropped: a | a = a, a & a = a, and
// a - b - b = a - b, while a - a = the empty set.
struct Simplifier {
  const std::vector<bool>& absent;
  const std::vector<uint32_t>* same;
  size_t same_dropped = 0;

  bool is_absent(uint32_t leaf) const { return leaf < absent.size() && absent[leaf]; }
  uint32_t solid_of(const Expression& e) const {
    return same && e.leaf < same->size() ? (*same)[e.leaf] : e.leaf;
  }
  bool same_leaf(const Expression& a, const Expression& b) const {
    return same && a.kind == Kind::kLeaf && b.kind == Kind::kLeaf && solid_of(a) == solid_of(b);
  }
  // `e` into `kept` unless it is a leaf whose solid is in `seen` (the leaves kept so far).
  void keep(Expression e, std::vector<Expression>& kept, std::unordered_set<uint32_t>& seen) {
    if (same && e.kind == Kind::kLeaf && !seen.insert(solid_of(e)).second) ++same_dropped;
    else kept.push_back(std::move(e));
  }

  Expression operator()(const Expression& e) {
    switch (e.kind) {
      case Kind::kEmpty: return Expression::empty();
      case Kind::kLeaf: return is_absent(e.leaf) ? Expression::empty() : e;
      case Kind::kUnion:
      case Kind::kIntersection: {
        std::vector<Expression> kept;
        std::unordered_set<uint32_t> seen;
        for (const Expression& o : e.operands) {
          Expression s = (*this)(o);
          if (s.kind == Kind::kEmpty) {
            if (e.kind == Kind::kIntersection) return Expression::empty();
            continue;
          }
          if (s.kind == e.kind) {  // (a | b) | c = a | b | c, likewise for &
            for (Expression& inner : s.operands) keep(std::move(inner), kept, seen);
          } else {
            keep(std::move(s), kept, seen);
          }
        }
        if (kept.empty()) return Expression::empty();
        if (kept.size() == 1) return std::move(kept[0]);
        return Expression::operation(e.kind, std::move(kept));
      }
      case Kind::kDifference: {
        if (e.operands.empty()) return Expression::empty();
        Expression first = (*this)(e.operands[0]);
        if (first.kind == Kind::kEmpty) return first;
        std::vector<Expression> kept;
        if (first.kind == Kind::kDifference) kept = std::move(first.operands);  // (a - b) - c = a - b - c
        else kept.push_back(std::move(first));
        std::unordered_set<uint32_t> seen;  // the subtrahends' solids
        for (size_t i = 1; i < kept.size(); ++i)
          if (same && kept[i].kind == Kind::kLeaf) seen.insert(solid_of(kept[i]));
        for (size_t i = 1; i < e.operands.size(); ++i) {
          Expression s = (*this)(e.operands[i]);
          if (s.kind == Kind::kEmpty) continue;
          if (same_leaf(kept[0], s)) {  // a - a: nothing is left
            ++same_dropped;
            return Expression::empty();
          }
          keep(std::move(s), kept, seen);
        }
        if (kept.size() == 1) return std::move(kept[0]);
        return Expression::operation(Kind::kDifference, std::move(kept));
      }
    }
    return Expression::empty();
  }
};

Op op_of(Kind k) {
  switch (k) {
    case Kind::kUnion: return Op::kUnion;
    case Kind::kIntersection: return Op::kIntersection;
    case Kind::kDifference: return Op::kDifference;
    default: return Op::kLeaf;
  }
}

uint32_t emit(const Expression& e, Program& p, std::vector<uint32_t>& operand_leaf) {
  if (e.kind == Kind::kLeaf) {
    operand_leaf.push_back(e.leaf);
    return p.add_leaf(uint32_t(operand_leaf.size() - 1));
  }
  std::vector<uint32_t> operands;
  operands.reserve(e.operands.size());
  for (const Expression& o : e.operands) operands.push_back(emit(o, p, operand_leaf));
  return p.add_operation(op_of(e.kind), operands);
}

}  // namespace

Program build_program(const Expression& e, const std::vector<bool>& absent, std::vector<uint32_t>& operand_leaf,
                      const std::vector<uint32_t>* same, size_t* same_dropped) {
  operand_leaf.clear();
  Program p;
  Simplifier simplify{absent, same};
  const Expression s = simplify(e);
  if (same_dropped) *same_dropped = simplify.same_dropped;
  if (s.kind != Kind::kEmpty) emit(s, p, operand_leaf);
  return p;
}

}  // namespace csgeval::compile
