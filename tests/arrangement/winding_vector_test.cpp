// Winding vectors against a plain map: random sums, scaled sums, single entries, copies and
// moves, growing past the two inline entries and shrinking back (entries cancelling).
#include "engine/arrangement/winding_vector.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace csgeval::arrangement {
namespace {

using Reference = std::map<uint32_t, int32_t>;

void expect_equal(const WindingVector& w, const Reference& r) {
  Reference got;
  uint32_t previous = 0;
  bool first = true;
  for (const auto& [operand, value] : w.entries()) {
    EXPECT_NE(value, 0);
    if (!first) {
      EXPECT_LT(previous, operand);  // sorted, no repeats
    }
    previous = operand;
    first = false;
    got[operand] = value;
  }
  Reference want;
  for (auto [k, v] : r)
    if (v != 0) want[k] = v;
  ASSERT_EQ(got, want);
  EXPECT_EQ(w.is_zero(), want.empty());
  for (uint32_t k = 0; k < 8; ++k) EXPECT_EQ(w[k], want.count(k) ? want[k] : 0);
}

TEST(WindingVector, MatchesAMapUnderRandomOperations) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> op(0, 5), operand(0, 7), value(-2, 2), scale(-2, 2);
  for (int round = 0; round < 2000; ++round) {
    WindingVector a, b;
    Reference ra, rb;
    for (int step = 0; step < 30; ++step) {
      switch (op(rng)) {
        case 0: {  // a += unit
          uint32_t k = uint32_t(operand(rng));
          int32_t v = value(rng);
          a.add(WindingVector::unit(k, v));
          ra[k] += v;
          break;
        }
        case 1: {  // b += entry
          uint32_t k = uint32_t(operand(rng));
          int32_t v = value(rng);
          b.add_entry(k, v);
          rb[k] += v;
          break;
        }
        case 2: {  // a += s * b (multi-entry merge)
          int32_t s = scale(rng);
          a.add(b, s);
          for (auto [k, v] : rb) ra[k] += s * v;
          break;
        }
        case 3: {  // copies both ways
          WindingVector c = a;
          a = b;
          b = c;
          std::swap(ra, rb);
          break;
        }
        case 4: {  // moves
          WindingVector c = std::move(a);
          a = std::move(b);
          b = std::move(c);
          std::swap(ra, rb);
          break;
        }
        case 5: {  // negation (a sum scaled by -1) and cancellation tests
          WindingVector n;
          n.add(a, -1);
          Reference rn;
          for (auto [k, v] : ra) rn[k] = -v;
          expect_equal(n, rn);
          EXPECT_TRUE(a.cancels(n, true));
          EXPECT_TRUE(a.cancels(a, false));
          EXPECT_EQ(a.cancels(b, false), a == b);
          break;
        }
      }
      expect_equal(a, ra);
      expect_equal(b, rb);
    }
  }
}

}  // namespace
}  // namespace csgeval::arrangement
