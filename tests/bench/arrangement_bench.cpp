// The boolean engine against CGAL's Polygon_mesh_processing::corefine_and_compute_union
// (exact constructions kernel, chained for many operands) and against the Manifold library (pip
// manifold3d, run by python3: its batch union) on the same inputs, in the same run, all
// single-threaded: the union of two 20k-triangle spheres and of 20 overlapping spheres (target:
// csgeval >= 3x faster than CGAL). Also csgeval's peak memory per input triangle. Manifold is
// reported as skipped when python3 cannot import manifold3d.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/evaluate.hpp"
#include "engine/extract/boolean_functions.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "tests/arrangement/test_meshes.hpp"

using namespace csgeval;
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

Mesh to_cgal(const TriangleMesh& m) {
  Mesh out;
  std::vector<Mesh::Vertex_index> v;
  for (Vec3 p : m.vertices) v.push_back(out.add_vertex(Kernel::Point_3(p.x, p.y, p.z)));
  for (const Triangle& t : m.triangles) out.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return out;
}

// Manifold's best time for the union of the operands (python3, manifold3d, one thread), or a
// negative value when it cannot be run.
double manifold_seconds(const std::vector<TriangleMesh>& operands, int repeats) {
  char dir[] = "/tmp/csgeval-bench-XXXXXX";
  if (!mkdtemp(dir)) return -1;
  const std::string base(dir);
  for (size_t i = 0; i < operands.size(); ++i) {
    std::FILE* f = std::fopen((base + "/" + std::to_string(i) + ".txt").c_str(), "w");
    if (!f) return -1;
    std::fprintf(f, "%zu %zu\n", operands[i].vertices.size(), operands[i].triangles.size());
    for (Vec3 p : operands[i].vertices) std::fprintf(f, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
    for (const Triangle& t : operands[i].triangles) std::fprintf(f, "%u %u %u\n", t[0], t[1], t[2]);
    std::fclose(f);
  }
  const std::string script = base + "/union.py";
  if (std::FILE* f = std::fopen(script.c_str(), "w")) {
    std::fprintf(f,
                 "import sys, time, glob, numpy as np\n"
                 "import manifold3d as m3\n"
                 "m3.set_max_parallelism(1) if hasattr(m3, 'set_max_parallelism') else None\n"
                 "meshes = []\n"
                 "for p in sorted(glob.glob(sys.argv[1] + '/*.txt'), key=lambda s: int(s.split('/')[-1][:-4])):\n"
                 "    with open(p) as f:\n"
                 "        nv, nt = map(int, f.readline().split())\n"
                 "        v = np.loadtxt(f, max_rows=nv, dtype=np.float64).reshape(-1, 3)\n"
                 "        t = np.loadtxt(f, max_rows=nt, dtype=np.uint32).reshape(-1, 3)\n"
                 "    meshes.append(m3.Mesh(vert_properties=v.astype(np.float32), tri_verts=t))\n"
                 "best = 1e9\n"
                 "for _ in range(int(sys.argv[2])):\n"
                 "    t0 = time.perf_counter()\n"
                 "    ms = [m3.Manifold(m) for m in meshes]\n"
                 "    r = m3.Manifold.batch_boolean(ms, m3.OpType.Add)\n"
                 "    r.num_tri()\n"
                 "    best = min(best, time.perf_counter() - t0)\n"
                 "print(best, r.num_tri(), r.volume())\n");
    std::fclose(f);
  }
  const std::string cmd = "python3 " + script + " " + base + " " + std::to_string(repeats) + " 2>/dev/null";
  double t = -1;
  if (std::FILE* p = popen(cmd.c_str(), "r")) {
    char line[256];
    if (std::fgets(line, sizeof line, p)) t = std::atof(line);
    if (pclose(p) != 0) t = -1;
  }
  std::system(("rm -rf " + base).c_str());
  return t > 0 ? t : -1;
}

template <class F>
double seconds(F f) {
  auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A /proc/self/status field in kB ("VmRSS", "VmHWM").
long status_kb(const char* field) {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  long kb = 0;
  size_t n = std::strlen(field);
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, field, n) == 0 && line[n] == ':') kb = std::atol(line + n + 1);
  std::fclose(f);
  return kb;
}

// Resets the peak resident size to the current one (Linux: "5" to clear_refs), so that one
// run's peak can be measured after others.
void reset_peak_rss() {
  if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
}

// Best of this many runs on each side, the two sides alternating so that both see the same
// machine; one untimed run of csgeval first measures its peak memory.
const int kRepeats = std::getenv("BENCH_REPEATS") ? std::atoi(std::getenv("BENCH_REPEATS")) : 7;

void compare(const char* name, const std::vector<TriangleMesh>& operands) {
  size_t input_triangles = 0;
  for (const TriangleMesh& m : operands) input_triangles += m.triangles.size();
  // Like CGAL's corefinement, trust that each input sphere is free of self-intersections.
  EvaluateOptions options;
  options.clean_operands.assign(operands.size(), true);
  options.formula = arrangement::BooleanFormula::flat(arrangement::BooleanFormula::Op::kUnion, uint32_t(operands.size()));
  TriangleMesh ours;
  EvaluateStats stats;
  auto run_ours = [&] { ours = evaluate_boolean(operands, extract::union_of(), options, &stats); };
  // CGAL: chained binary unions.
  Mesh cgal;
  auto run_cgal = [&] {
    cgal = to_cgal(operands[0]);
    for (size_t i = 1; i < operands.size(); ++i) {
      Mesh next = to_cgal(operands[i]), out;
      CGAL::Polygon_mesh_processing::corefine_and_compute_union(cgal, next, out);
      cgal = std::move(out);
    }
  };
  reset_peak_rss();
  long rss_before = status_kb("VmRSS");
  run_ours();
  long rss_after = status_kb("VmHWM");
  double t_ours = 1e9, t_cgal = 1e9;
  for (int rep = 0; rep < kRepeats; ++rep) {
    t_ours = std::min(t_ours, seconds(run_ours));
    t_cgal = std::min(t_cgal, seconds(run_cgal));
  }
  double v_cgal = CGAL::to_double(CGAL::Polygon_mesh_processing::volume(cgal));
  std::printf("%s: %zu input triangles\n", name, input_triangles);
  std::printf("  csgeval %.3f s (arrangement %.3f, extract %.3f, merge %.3f, round %.3f), %zu triangles, volume %.9g\n",
              t_ours, stats.seconds_arrangement, stats.seconds_extract, stats.seconds_merge, stats.seconds_round,
              ours.triangles.size(), signed_volume(ours));
  const auto& a = stats.arrangement;
  std::printf("    arrangement phases: soup %.3f, cull %.3f, corefine %.3f, faces %.3f, fans %.3f, patches %.3f, cells %.3f"
              " (%s; %zu faces for %zu output triangles)\n",
              a.seconds_soup, a.seconds_cull, a.seconds_corefine, a.seconds_faces, a.seconds_fans, a.seconds_patches,
              a.seconds_cells, a.culled ? "culled" : "not culled", a.faces, ours.triangles.size());
  std::printf("  CGAL corefine_and_compute_union (Epeck, chained) %.3f s, %zu faces, volume %.9g\n", t_cgal,
              size_t(cgal.number_of_faces()), v_cgal);
  std::printf("  ratio CGAL / csgeval = %.2fx (target >= 3x; best of %d each, alternating)\n", t_cgal / t_ours, kRepeats);
  const double t_manifold = manifold_seconds(operands, kRepeats);
  if (t_manifold > 0)
    std::printf("  Manifold (manifold3d, batch union, float vertices) %.3f s: ratio Manifold / csgeval = %.2fx\n",
                t_manifold, t_manifold / t_ours);
  else
    std::printf("  Manifold: skipped (python3 cannot import manifold3d)\n");
  std::printf("  csgeval peak memory growth %.1f MB = %.0f bytes per input triangle\n", (rss_after - rss_before) / 1024.0,
              (rss_after - rss_before) * 1024.0 / double(input_triangles));
}

}  // namespace

// `arrangement_bench --profile N` runs only csgeval's two-sphere union N times (for perf).
int main(int argc, char** argv) {
  tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
  if (argc == 3 && std::string(argv[1]) == "--profile") {
    std::vector<TriangleMesh> spheres{testing::sphere({0, 0, 0}, 1, 100, 101),
                                      testing::sphere({0.37, 0.21, 0.13}, 1, 100, 101)};
    EvaluateOptions options;
    options.clean_operands.assign(spheres.size(), true);
    options.formula = arrangement::BooleanFormula::flat(arrangement::BooleanFormula::Op::kUnion, 2);
    double best[10];
    std::fill(best, best + 10, 1e9);
    double best_total = 1e9, sum_total = 0;
    int n = std::atoi(argv[2]);
    for (int i = 0; i < n; ++i) {
      EvaluateStats s;
      double total = seconds([&] { evaluate_boolean(spheres, extract::union_of(), options, &s); });
      best_total = std::min(best_total, total);
      sum_total += total;
      const auto& a = s.arrangement;
      double t[10] = {s.seconds_arrangement, s.seconds_extract, s.seconds_merge, s.seconds_round, a.seconds_soup,
                      a.seconds_corefine, a.seconds_faces, a.seconds_fans, a.seconds_patches, a.seconds_cells};
      for (int k = 0; k < 10; ++k) best[k] = std::min(best[k], t[k]);
    }
    std::printf("best: arrangement %.4f (soup %.4f, corefine %.4f, faces %.4f, fans %.4f, patches %.4f, cells %.4f), "
                "extract %.4f, merge %.4f, round %.4f\n",
                best[0], best[4], best[5], best[6], best[7], best[8], best[9], best[1], best[2], best[3]);
    std::printf("whole union: best %.4f, mean %.4f\n", best_total, sum_total / std::max(n, 1));
    EvaluateStats s;
    evaluate_boolean(spheres, extract::union_of(), options, &s);
    std::printf("candidate pairs %zu, intersecting %zu, remeshed triangles %zu, faces %zu, non-manifold edges %zu, "
                "output triangles %zu\n",
                s.arrangement.candidate_pairs, s.arrangement.intersecting_pairs, s.arrangement.remeshed_triangles,
                s.arrangement.faces, s.arrangement.nonmanifold_edges, s.output_triangles);
    return 0;
  }
  // Two spheres of ~20k triangles each.
  compare("union of two 20k-triangle spheres",
          {testing::sphere({0, 0, 0}, 1, 100, 101), testing::sphere({0.37, 0.21, 0.13}, 1, 100, 101)});
  // Twenty overlapping spheres in a ring.
  std::vector<TriangleMesh> ring;
  for (int i = 0; i < 20; ++i) {
    double a = 2 * M_PI * i / 20;
    ring.push_back(testing::sphere({3 * std::cos(a), 3 * std::sin(a), 0.1 * (i % 3)}, 0.8, 40, 26));
  }
  compare("union of 20 overlapping spheres", ring);
}
