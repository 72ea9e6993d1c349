// The three-valued answer of a predicate.
#pragma once

namespace csgeval::kernel {

enum class Sign : int { Negative = -1, Zero = 0, Positive = 1 };

constexpr Sign operator-(Sign s) { return Sign(-int(s)); }
constexpr Sign operator*(Sign a, Sign b) { return Sign(int(a) * int(b)); }
template <class T>
constexpr Sign sign_of(T v) {
  return v > 0 ? Sign::Positive : v < 0 ? Sign::Negative : Sign::Zero;
}

}  // namespace csgeval::kernel
