// Throughput of the filtered exact orient3d against plain double arithmetic on the same
// inputs, measured in the same run (target: at most 4x the cost of the plain determinant).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "kernel/predicates.hpp"

using namespace csgeval;

namespace {

// The plain double predicate: the same determinant, its sign taken as is (not robust).
kernel::Sign plain_orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  double adx = a.x - d.x, ady = a.y - d.y, adz = a.z - d.z;
  double bdx = b.x - d.x, bdy = b.y - d.y, bdz = b.z - d.z;
  double cdx = c.x - d.x, cdy = c.y - d.y, cdz = c.z - d.z;
  double det = adx * (bdy * cdz - bdz * cdy) + bdx * (cdy * adz - cdz * ady) + cdx * (ady * bdz - adz * bdy);
  return det > 0 ? kernel::Sign::Negative : det < 0 ? kernel::Sign::Positive : kernel::Sign::Zero;
}

template <class F>
double seconds(F f) {
  auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main() {
  const int n = 4000000;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  // Generic inputs, and inputs on OpenSCAD's 2^-20 grid (the filter's common case).
  for (bool grid : {false, true}) {
    std::vector<Vec3> p(n + 3);
    for (Vec3& q : p) {
      q = {u(rng), u(rng), u(rng)};
      if (grid)
        for (int k = 0; k < 3; ++k) q[k] = std::round(q[k] * 1048576.0) / 1048576.0;
    }
    volatile double sink = 0;
    long sign_sum = 0;
    // Warm up, then best of 3 for each.
    double plain = 1e9, exact = 1e9;
    for (int rep = 0; rep < 3; ++rep) {
      plain = std::min(plain, seconds([&] {
        long s = 0;
        for (int i = 0; i < n; ++i) s += int(plain_orient3d(p[i], p[i + 1], p[i + 2], p[i + 3]));
        sink = double(s);
      }));
      exact = std::min(exact, seconds([&] {
        long s = 0;
        for (int i = 0; i < n; ++i) s += int(kernel::orient3d(p[i], p[i + 1], p[i + 2], p[i + 3]));
        sign_sum = s;
      }));
    }
    std::printf("orient3d %s: plain double %.1f M/s, filtered exact %.1f M/s, ratio %.2fx (target <= 4x)  [%ld %g]\n",
                grid ? "on the 2^-20 grid" : "generic", n / plain / 1e6, n / exact / 1e6, exact / plain, sign_sum,
                double(sink));
  }
  // Degenerate inputs (coplanar): every call takes the exact path.
  std::vector<Vec3> q(n / 10 + 3);
  for (size_t i = 0; i < q.size(); ++i) q[i] = {std::round(u(rng) * 64) / 8, std::round(u(rng) * 64) / 8, 1.0};
  double t = seconds([&] {
    long s = 0;
    for (size_t i = 0; i + 3 < q.size(); ++i) s += int(kernel::orient3d(q[i], q[i + 1], q[i + 2], q[i + 3]));
    std::printf("  (sum %ld)\n", s);
  });
  std::printf("orient3d exactly coplanar (exact path every time): %.1f M/s\n", (q.size() - 3) / t / 1e6);
}
