// Checks shared by the culling tests: a culled evaluation against the full one.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "engine/mesh/triangle_mesh.hpp"
#include "exact_result.hpp"

namespace csgeval::testing {

// The same exact solid: volume, validity of the rounded mesh, components and Euler
// characteristic.
inline void expect_same_solid(const ExactResult& culled, const ExactResult& full, const std::string& what) {
  EXPECT_EQ(culled.volume, full.volume) << what << ": culled " << culled.describe() << " / full " << full.describe();
  EXPECT_TRUE(culled.valid()) << what << ": " << culled.describe();
  EXPECT_EQ(culled.components, full.components) << what;
  EXPECT_EQ(culled.euler, full.euler) << what;
}

// Each triangle from its least vertex, in order.
inline std::vector<Triangle> canonical(std::vector<Triangle> ts) {
  for (Triangle& t : ts) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(ts.begin(), ts.end());
  return ts;
}

}  // namespace csgeval::testing
