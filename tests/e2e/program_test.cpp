// The flat Program: its sparse evaluation equals a direct evaluation of the expression tree on
// every inside-vector; build_program folds empty sets and merges nested operations.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "engine/compile/expression.hpp"
#include "engine/extract/boolean_functions.hpp"

namespace csgeval::compile {
namespace {

using Kind = Expression::Kind;

// The meaning of an expression, straight from its definition.
bool meaning(const Expression& e, const std::vector<bool>& inside, const std::vector<bool>& absent) {
  switch (e.kind) {
    case Kind::kEmpty: return false;
    case Kind::kLeaf: return !absent[e.leaf] && inside[e.leaf];
    case Kind::kUnion:
      for (const Expression& o : e.operands)
        if (meaning(o, inside, absent)) return true;
      return false;
    case Kind::kIntersection:
      for (const Expression& o : e.operands)
        if (!meaning(o, inside, absent)) return false;
      return true;
    case Kind::kDifference:
      if (!meaning(e.operands[0], inside, absent)) return false;
      for (size_t i = 1; i < e.operands.size(); ++i)
        if (meaning(e.operands[i], inside, absent)) return false;
      return true;
  }
  return false;
}

Expression random_expression(std::mt19937& rng, uint32_t& next_leaf, int depth) {
  std::uniform_int_distribution<int> pick(0, 9);
  const int p = pick(rng);
  if (depth == 0 || p < 3) return p == 0 ? Expression::empty() : Expression::of_leaf(next_leaf++);
  const Kind kinds[3] = {Kind::kUnion, Kind::kIntersection, Kind::kDifference};
  const Kind k = kinds[p % 3];
  std::vector<Expression> operands;
  const int n = 1 + int(rng() % 4);
  for (int i = 0; i < n; ++i) operands.push_back(random_expression(rng, next_leaf, depth - 1));
  return Expression::operation(k, std::move(operands));
}

arrangement::WindingVector winding_of(const std::vector<int>& w) {
  arrangement::WindingVector v;
  for (uint32_t i = 0; i < w.size(); ++i) v.add(arrangement::WindingVector::unit(i, w[i]));
  return v;
}

TEST(Program, SparseEvaluationEqualsTheExpressionOnRandomTrees) {
  std::mt19937 rng(2024);
  for (int round = 0; round < 300; ++round) {
    uint32_t leaves = 0;
    const Expression e = random_expression(rng, leaves, 5);
    std::vector<bool> absent(leaves);
    for (uint32_t l = 0; l < leaves; ++l) absent[l] = rng() % 7 == 0;
    std::vector<uint32_t> operand_leaf;
    const Program p = build_program(e, absent, operand_leaf);
    for (uint32_t leaf : operand_leaf) EXPECT_FALSE(absent[leaf]);
    for (int trial = 0; trial < 40; ++trial) {
      // Winding numbers in -1..2: nonzero is inside.
      std::vector<int> w_leaf(leaves);
      std::vector<bool> inside(leaves);
      for (uint32_t l = 0; l < leaves; ++l) {
        w_leaf[l] = int(rng() % 4) - 1;
        inside[l] = w_leaf[l] != 0;
      }
      std::vector<int> w_operand;
      std::vector<bool> inside_operand;
      for (uint32_t leaf : operand_leaf) {
        w_operand.push_back(w_leaf[leaf]);
        inside_operand.push_back(inside[leaf]);
      }
      const bool want = meaning(e, inside, absent);
      ASSERT_EQ(extract::evaluate(p, winding_of(w_operand)), want) << "round " << round << " trial " << trial;
      ASSERT_EQ(p.evaluate_dense(inside_operand), want);
    }
  }
}

// Leaves that are the same solid (same_solid.hpp) have the same inside flag everywhere: with
// them merged the program means what the expression means, and no operation keeps two leaves of
// one solid among its operands.
TEST(Program, SameSolidSiblingsMergeWithoutChangingTheMeaning) {
  std::mt19937 rng(2026);
  size_t merged = 0;
  for (int round = 0; round < 300; ++round) {
    uint32_t leaves = 0;
    const Expression e = random_expression(rng, leaves, 5);
    std::vector<bool> absent(leaves);
    std::vector<uint32_t> same(leaves);
    for (uint32_t l = 0; l < leaves; ++l) {
      absent[l] = rng() % 9 == 0;
      same[l] = l > 0 && rng() % 2 ? same[rng() % l] : l;  // some leaves copies of earlier ones
    }
    std::vector<uint32_t> operand_leaf;
    size_t dropped = 0;
    const Program p = build_program(e, absent, operand_leaf, &same, &dropped);
    merged += dropped;
    for (uint32_t leaf : operand_leaf) EXPECT_FALSE(absent[leaf]);
    // Siblings: the leaves among each operation's operands.
    std::vector<std::vector<uint32_t>> solids_under(p.nodes().size());
    for (const Program::Node& n : p.nodes())
      if (n.op == Op::kLeaf && n.parent != Program::kNone) solids_under[n.parent].push_back(same[operand_leaf[n.operand]]);
    for (auto& s : solids_under) {
      std::sort(s.begin(), s.end());
      EXPECT_EQ(std::adjacent_find(s.begin(), s.end()), s.end()) << "round " << round;
    }
    for (int trial = 0; trial < 40; ++trial) {
      std::vector<bool> inside_solid(leaves), inside(leaves);
      for (uint32_t l = 0; l < leaves; ++l) inside_solid[l] = rng() % 2;
      for (uint32_t l = 0; l < leaves; ++l) inside[l] = inside_solid[same[l]];
      std::vector<bool> inside_operand;
      for (uint32_t leaf : operand_leaf) inside_operand.push_back(inside[leaf]);
      ASSERT_EQ(p.evaluate_dense(inside_operand), meaning(e, inside, absent)) << "round " << round;
    }
  }
  EXPECT_GT(merged, 100u);
}

TEST(Program, SameSolidRules) {
  const auto leaf = Expression::of_leaf;
  std::vector<uint32_t> operands;
  size_t dropped = 0;
  const std::vector<bool> none(4, false);
  // 0 | 1 | 2 with 1 a copy of 0: 0 | 2.
  std::vector<uint32_t> same = {0, 0, 2, 3};
  build_program(Expression::operation(Kind::kUnion, {leaf(0), leaf(1), leaf(2)}), none, operands, &same, &dropped);
  EXPECT_EQ(operands, (std::vector<uint32_t>{0, 2}));
  EXPECT_EQ(dropped, 1u);
  // 2 - 0 - 1: one subtrahend; 0 - 1: nothing.
  build_program(Expression::operation(Kind::kDifference, {leaf(2), leaf(0), leaf(1)}), none, operands, &same, &dropped);
  EXPECT_EQ(operands, (std::vector<uint32_t>{2, 0}));
  EXPECT_TRUE(build_program(Expression::operation(Kind::kDifference, {leaf(0), leaf(1)}), none, operands, &same, &dropped)
                  .is_false());
  EXPECT_EQ(dropped, 1u);
  // Not siblings: 0 & (1 | 3) keeps both copies (merging them would need absorption).
  build_program(Expression::operation(Kind::kIntersection,
                                      {leaf(0), Expression::operation(Kind::kUnion, {leaf(1), leaf(3)})}),
                none, operands, &same, &dropped);
  EXPECT_EQ(operands, (std::vector<uint32_t>{0, 1, 3}));
  EXPECT_EQ(dropped, 0u);
  // Siblings once nested unions merge: (0 | (1 | 3)).
  build_program(Expression::operation(Kind::kUnion, {leaf(0), Expression::operation(Kind::kUnion, {leaf(1), leaf(3)})}),
                none, operands, &same, &dropped);
  EXPECT_EQ(operands, (std::vector<uint32_t>{0, 3}));
}

TEST(Program, EmptySetsFoldAndNestedOperationsMerge) {
  const auto leaf = Expression::of_leaf;
  std::vector<uint32_t> operands;
  // (0 | (1 | 2)) - ((3 - 4) & empty): the subtrahend is empty, the unions merge.
  Expression e = Expression::operation(
      Kind::kDifference,
      {Expression::operation(Kind::kUnion, {leaf(0), Expression::operation(Kind::kUnion, {leaf(1), leaf(2)})}),
       Expression::operation(Kind::kIntersection,
                             {Expression::operation(Kind::kDifference, {leaf(3), leaf(4)}), Expression::empty()})});
  Program p = build_program(e, std::vector<bool>(5, false), operands);
  ASSERT_EQ(operands, (std::vector<uint32_t>{0, 1, 2}));
  ASSERT_EQ(p.nodes().size(), 4u);  // three leaves and one union of three
  EXPECT_EQ(p.nodes().back().op, Op::kUnion);
  EXPECT_EQ(p.nodes().back().arity, 3u);
  // (0 - 1) - 2 is one difference of three; a missing minuend empties it.
  e = Expression::operation(Kind::kDifference, {Expression::operation(Kind::kDifference, {leaf(0), leaf(1)}), leaf(2)});
  p = build_program(e, std::vector<bool>(3, false), operands);
  EXPECT_EQ(p.nodes().back().op, Op::kDifference);
  EXPECT_EQ(p.nodes().back().arity, 3u);
  p = build_program(e, {true, false, false}, operands);
  EXPECT_TRUE(p.is_false());
  EXPECT_TRUE(operands.empty());
  // An intersection with a dropped operand is empty (OpenSCAD: "intersecting with nothing").
  e = Expression::operation(Kind::kIntersection, {leaf(0), leaf(1)});
  EXPECT_TRUE(build_program(e, {false, true}, operands).is_false());
}

TEST(Program, OutsideEverythingUsesThePrecomputedValue) {
  // 0 - 1 is false outside; a complement-like tree (empty - x) is folded away entirely.
  std::vector<uint32_t> operands;
  Program p = build_program(
      Expression::operation(Kind::kDifference, {Expression::of_leaf(0), Expression::of_leaf(1)}), {false, false}, operands);
  EXPECT_FALSE(extract::evaluate(p, arrangement::WindingVector{}));
  EXPECT_TRUE(extract::evaluate(p, arrangement::WindingVector::unit(0, 1)));
  EXPECT_FALSE(extract::evaluate(p, winding_of({1, 1})));
  EXPECT_FALSE(extract::evaluate(p, winding_of({2, -1})));  // an inside-out operand is inside (nonzero rule)
  EXPECT_TRUE(extract::evaluate(p, winding_of({-1, 0})));
}

}  // namespace
}  // namespace csgeval::compile
