// Prints the volume of a .csg model's result and its k-of-n boolean with itself moved, through
// the installed public API only.
#include <csgeval/csgeval.hpp>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  try {
    const csgeval::Result r = csgeval::evaluate_file(argv[1]);
    csgeval::Mesh moved = r.mesh();
    for (auto& v : moved.vertices) v[0] += 1;
    const std::vector<csgeval::Mesh> both = {r.mesh(), moved};
    const csgeval::Mesh overlap = csgeval::boolean(both, csgeval::WindingFunction::at_least(2));
    std::printf("%.6f %.6f %s\n", r.mesh().volume(), overlap.volume(), csgeval::version().c_str());
  } catch (const csgeval::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
