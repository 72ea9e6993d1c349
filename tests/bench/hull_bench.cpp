// The exact 3D hull (engine/geometry/exact_hull_3d) against CGAL's convex_hull_3 into a
// Polyhedron_3 on Epick (what OpenSCAD 2021.01 and csgeval before it ran), on the same inputs in
// the same run, alternating, best of BENCH_REPEATS (default 3), thread CPU time:
//  - OpenSCAD's sphere() points for $fn = 30, 100, 500 (r = 0.2, rotated as fibo_sphere's are),
//    snapped to the 2^-20 grid as quantize does, distinct (the convex operand path);
//  - the same $fn = 500 sphere unsnapped with every repeat (a hull() node's point list);
//  - an axis-aligned $fn = 500 cylinder (two flat caps of 500 points);
//  - random points in a ball and on a sphere, lattice points in a cube.
// Each line checks that both hulls have the same number of vertices.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <list>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "engine/geometry/exact_hull_3d.hpp"
#include "engine/geometry/geometry.hpp"

using namespace csgeval;
using namespace csgeval::geometry;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

double thread_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double best_of(const std::function<void()>& f, double& best) {
  const double t0 = thread_seconds();
  f();
  const double t = thread_seconds() - t0;
  best = std::min(best, t);
  return t;
}

size_t cgal_vertices(const std::vector<Vec3>& points) {
  std::list<Epick::Point_3> pts;  // as applyHull
  for (const Vec3& p : points) pts.emplace_back(p.x, p.y, p.z);
  CGAL::Polyhedron_3<Epick> r;
  CGAL::convex_hull_3(pts.begin(), pts.end(), r);
  return r.size_of_vertices();
}

std::vector<Vec3> sphere(double fn, bool snapped, bool distinct) {
  PolySet ps = mesh_sphere(0.2, {fn, 12, 2});
  transform(ps, Matrix4{{{-0.67549, -0.730032, -0.103761, -0.103761},
                         {-0.737369, 0.668768, 0.0950534, 0.0950534},
                         {0, 0.140718, -0.99005, -0.99005},
                         {0, 0, 0, 1}}});
  if (snapped) quantize_vertices(ps);
  if (!distinct) return ps.points;
  std::vector<Vec3> out;
  std::set<Vec3> seen;
  for (const Vec3& p : ps.points)
    if (seen.insert(p).second) out.push_back(p);
  return out;
}

std::vector<Vec3> cylinder(double fn) {  // axis-aligned: two exactly flat caps
  PolySet ps = mesh_cylinder(2, 1, 1, false, {fn, 12, 2});
  quantize_vertices(ps);
  std::set<Vec3> seen;
  std::vector<Vec3> out;
  for (const Vec3& p : ps.points)
    if (seen.insert(p).second) out.push_back(p);
  return out;
}

std::vector<Vec3> random_points(size_t n, bool on_sphere, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec3> pts;
  while (pts.size() < n) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    if (dot(p, p) <= 1 && dot(p, p) > 1e-6) pts.push_back(on_sphere ? (1 / norm(p)) * p : p);
  }
  return pts;
}

std::vector<Vec3> lattice(int k) {
  std::vector<Vec3> pts;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < k; ++l) pts.push_back({double(i), double(j), double(l)});
  std::shuffle(pts.begin(), pts.end(), std::mt19937_64(7));
  return pts;
}

}  // namespace

// usage: hull_bench [substring of the input names to run] [--no-cgal]
int main(int argc, char** argv) {
  const std::string only = argc > 1 && argv[1][0] != '-' ? argv[1] : "";
  bool with_cgal = true;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--no-cgal") with_cgal = false;
  const int repeats = std::getenv("BENCH_REPEATS") ? std::atoi(std::getenv("BENCH_REPEATS")) : 3;
  struct Case {
    std::string name;
    std::function<std::vector<Vec3>()> points;
  };
  std::vector<Case> cases = {
      {"sphere $fn=30 snapped", [] { return sphere(30, true, true); }},
      {"sphere $fn=100 snapped", [] { return sphere(100, true, true); }},
      {"sphere $fn=500 snapped", [] { return sphere(500, true, true); }},
      {"sphere $fn=500 raw, repeats", [] { return sphere(500, false, false); }},
      {"cylinder $fn=500 snapped", [] { return cylinder(500); }},
      {"ball 1k", [] { return random_points(1000, false, 1); }},
      {"ball 100k", [] { return random_points(100000, false, 2); }},
      {"ball 1M", [] { return random_points(1000000, false, 3); }},
      {"on sphere 100k", [] { return random_points(100000, true, 4); }},
      {"lattice 20^3", [] { return lattice(20); }},
      {"lattice 60^3", [] { return lattice(60); }},
  };
  std::printf("%-30s %9s %9s %12s %12s %8s\n", "input", "points", "vertices", "csgeval s", "CGAL s", "ratio");
  double total_mine = 0, total_cgal = 0;
  for (const Case& c : cases) {
    if (c.name.find(only) == std::string::npos) continue;
    const std::vector<Vec3> points = c.points();
    double mine = 1e300, cgal = 1e300;
    size_t v_mine = 0, v_cgal = 0;
    for (int r = 0; r < repeats; ++r) {
      best_of([&] { v_mine = exact_hull_3d(points).mesh.vertices.size(); }, mine);
      if (with_cgal) best_of([&] { v_cgal = cgal_vertices(points); }, cgal);
    }
    total_mine += mine, total_cgal += cgal;
    if (!with_cgal) {
      std::printf("%-30s %9zu %9zu %12.5f\n", c.name.c_str(), points.size(), v_mine, mine);
      continue;
    }
    std::printf("%-30s %9zu %9zu %12.5f %12.5f %7.1fx%s\n", c.name.c_str(), points.size(), v_mine, mine, cgal,
                cgal / mine, v_mine == v_cgal ? "" : "  VERTEX COUNTS DIFFER");
    std::fflush(stdout);
  }
  if (with_cgal) std::printf("%-30s %9s %9s %12.5f %12.5f %7.1fx\n", "total", "", "", total_mine, total_cgal, total_cgal / total_mine);
}
