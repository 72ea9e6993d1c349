#include "tests/geometry/reference.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace csgeval::geometry::test {
namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

bool less(const ExactPoint& a, const ExactPoint& b) {
  for (int k = 0; k < 3; ++k) {
    if (a[k] < b[k]) return true;
    if (b[k] < a[k]) return false;
  }
  return false;
}

std::string show(const ExactPoint& p) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << p[0].get_d() << ", " << p[1].get_d() << ", " << p[2].get_d() << ")";
  return s.str();
}

}  // namespace

std::filesystem::path process_scratch_folder() {
  // Removed when the process ends, unless a test failed (its files are then there to look at;
  // the failure says where).
  struct Scratch {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / ("csgeval_geom_" + std::to_string(getpid()));
    ~Scratch() {
      if (!::testing::UnitTest::GetInstance()->Passed()) return;
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  std::filesystem::create_directories(scratch.dir);
  return scratch.dir;
}

OpenscadRun run_openscad(const std::string& csg, const std::string& ext, const std::string& folder) {
  static std::atomic<int> counter{0};
  std::filesystem::path dir = folder.empty() ? process_scratch_folder() : std::filesystem::path(folder);
  std::filesystem::create_directories(dir);
  // The process id in the name too: a folder given may be shared.
  const std::string stem = "case" + std::to_string(getpid()) + "_" + std::to_string(counter++);
  const auto in = dir / (stem + ".csg"), out = dir / (stem + "." + ext), log = dir / (stem + ".log");
  std::ofstream(in) << csg;
  std::filesystem::remove(out);
  OpenscadRun r;
  if (std::system("command -v openscad > /dev/null 2>&1") != 0) {
    // The one policy for a missing openscad: the test is skipped, visibly (its checks against
    // OpenSCAD's result are then passed over: IsSkipped()).
    [] { GTEST_SKIP() << "openscad is not on PATH (tools/install-deps.sh installs it)"; }();
    r.exit_code = -1;
    return r;
  }
  const std::string cmd = "openscad -o '" + out.string() + "' '" + in.string() + "' > '" + log.string() + "' 2>&1";
  r.exit_code = std::system(cmd.c_str());
  r.output = read_all(log);
  if (std::filesystem::exists(out)) r.file = read_all(out);
  return r;
}

std::vector<ExactPoint> nef3_vertices(const std::string& nef3) {
  std::istringstream in(nef3);
  std::string line;
  long count = -1;
  while (std::getline(in, line))
    if (line.rfind("vertices", 0) == 0) {
      count = std::stol(line.substr(8));
      break;
    }
  while (count > 0 && std::getline(in, line) && line.find('{') == std::string::npos) {
  }
  std::vector<ExactPoint> out;
  for (long i = 0; i < count; ++i) {
    if (i > 0 && !std::getline(in, line)) break;
    const size_t bar = line.find('|'), brace = line.find('}', bar);
    std::istringstream nums(line.substr(bar + 1, brace - bar - 1));
    std::string x, y, z, w;
    nums >> x >> y >> z >> w;
    const mpz_class W(w);
    out.push_back({mpq_class(mpz_class(x), W), mpq_class(mpz_class(y), W), mpq_class(mpz_class(z), W)});
    for (auto& c : out.back()) c.canonicalize();
  }
  std::sort(out.begin(), out.end(), less);
  return out;
}

std::vector<ExactPoint> nef_vertices(const TriangleMesh& mesh) {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  using Polyhedron = CGAL::Polyhedron_3<K>;
  std::vector<K::Point_3> points;
  for (const Vec3& v : mesh.vertices) points.emplace_back(v.x, v.y, v.z);
  std::vector<std::vector<std::size_t>> faces;
  for (const Triangle& t : mesh.triangles) faces.push_back({t[0], t[1], t[2]});
  Polyhedron p;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, p);
  CGAL::Nef_polyhedron_3<K> nef(p);
  std::vector<Vec3> v;
  for (auto it = nef.vertices_begin(); it != nef.vertices_end(); ++it)
    v.push_back({CGAL::to_double(it->point().x()), CGAL::to_double(it->point().y()), CGAL::to_double(it->point().z())});
  return sorted_exact(v);
}

std::vector<ExactPoint> sorted_exact(const std::vector<Vec3>& points) {
  std::vector<ExactPoint> out;
  for (const Vec3& p : points) out.push_back({mpq_class(p.x), mpq_class(p.y), mpq_class(p.z)});
  std::sort(out.begin(), out.end(), less);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string describe(const std::vector<ExactPoint>& ours, const std::vector<ExactPoint>& ref) {
  std::vector<ExactPoint> only_ours, only_ref;
  std::set_difference(ours.begin(), ours.end(), ref.begin(), ref.end(), std::back_inserter(only_ours), less);
  std::set_difference(ref.begin(), ref.end(), ours.begin(), ours.end(), std::back_inserter(only_ref), less);
  std::ostringstream s;
  s << ours.size() << " vertices here, " << ref.size() << " in OpenSCAD; " << only_ours.size() << " only here, "
    << only_ref.size() << " only in OpenSCAD.";
  for (size_t i = 0; i < std::min<size_t>(only_ours.size(), 4); ++i) s << "\n  here: " << show(only_ours[i]);
  for (size_t i = 0; i < std::min<size_t>(only_ref.size(), 4); ++i) s << "\n  OpenSCAD: " << show(only_ref[i]);
  return s.str();
}

}  // namespace csgeval::geometry::test
