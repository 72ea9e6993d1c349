#include "kernel/big_float.hpp"

#include <gtest/gtest.h>

#include <random>

#include "random_inputs.hpp"
#include "rational_reference.hpp"

namespace csgeval::kernel {
namespace {

using reference::q;

TEST(BigFloat, ExactFromDoubleAndArithmetic) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 200000; ++i) {
    testing::Flavor f = testing::kFlavors[i % 4];
    double a = testing::random_double(rng, f), b = testing::random_double(rng, f);
    BigFloat x(a), y(b);
    ASSERT_EQ(x.to_mpq(), q(a));
    ASSERT_EQ((x + y).to_mpq(), q(a) + q(b)) << a << " " << b;
    ASSERT_EQ((x - y).to_mpq(), q(a) - q(b)) << a << " " << b;
    ASSERT_EQ((x * y).to_mpq(), q(a) * q(b)) << a << " " << b;
    ASSERT_EQ(compare(x, y), reference::sign_q(q(a) - q(b)));
  }
}

TEST(BigFloat, IntervalEnclosesValue) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 200000; ++i) {
    testing::Flavor f = testing::kFlavors[i % 4];
    BigFloat v = BigFloat(testing::random_double(rng, f)) * BigFloat(testing::random_double(rng, f)) +
                 BigFloat(testing::random_double(rng, f));
    Interval iv = v.to_interval();
    mpq_class exact = v.to_mpq();
    ASSERT_TRUE(reference::encloses(iv, exact));
    // Tight: at most a few ulps wide when in range.
    if (std::isnormal(iv.lo) && std::isnormal(iv.hi)) {
      ASSERT_LE(std::fabs(iv.hi - iv.lo), 4 * std::fabs(iv.hi) * 0x1p-52);
    }
  }
}

TEST(BigFloat, ZeroAndSigns) {
  BigFloat z;
  EXPECT_TRUE(z.is_zero());
  EXPECT_EQ((BigFloat(0.1) - BigFloat(0.1)).sign(), Sign::Zero);
  EXPECT_EQ((BigFloat(1e-300) * BigFloat(1e-300)).sign(), Sign::Positive);
  EXPECT_EQ((-BigFloat(3.0)).sign(), Sign::Negative);
  Interval zi = z.to_interval();
  EXPECT_EQ(zi.lo, 0.0);
  EXPECT_EQ(zi.hi, 0.0);
}

TEST(NearestDouble, RoundsCorrectly) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 100000; ++i) {
    testing::Flavor f = testing::kFlavors[i % 3];
    ExactPoint3 p = from_homogeneous({BigFloat(testing::random_double(rng, f)), BigFloat(testing::random_double(rng, f)),
                                      BigFloat(testing::random_double(rng, f)),
                                      BigFloat(std::fabs(testing::random_double(rng, f)) + 0.5)});
    Vec3 r = nearest_double(p);
    reference::Q3 exact = reference::q(p);
    for (int k = 0; k < 3; ++k) {
      // r[k] is nearest: no double strictly between r[k] and the exact value is closer.
      mpq_class err = abs(q(r[k]) - exact[k]);
      mpq_class up = abs(q(std::nextafter(r[k], INFINITY)) - exact[k]);
      mpq_class down = abs(q(std::nextafter(r[k], -INFINITY)) - exact[k]);
      ASSERT_LE(err, up);
      ASSERT_LE(err, down);
    }
  }
}

}  // namespace
}  // namespace csgeval::kernel
