#include "tools/cli/build_info.hpp"

#include <CGAL/version.h>
#include <gmp.h>
#include <tbb/version.h>

#include <boost/version.hpp>
#include <thread>

#include "engine/version.hpp"

#define CSGEVAL_STRINGIFY2(x) #x
#define CSGEVAL_STRINGIFY(x) CSGEVAL_STRINGIFY2(x)

namespace csgeval::tools {

std::string build_info() {
  std::string s;
  s += std::string(csgeval::version_string()) + "\n";
  s += std::string("Compiler: ") + __VERSION__ + "\n";
  s += "Boost version: " + std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) +
       "." + std::to_string(BOOST_VERSION % 100) + "\n";
  s += std::string("CGAL version: ") + CSGEVAL_STRINGIFY(CGAL_VERSION) + "\n";
  s += std::string("GMP version: ") + gmp_version + "\n";
  s += "TBB version: " + std::to_string(TBB_VERSION_MAJOR) + "." + std::to_string(TBB_VERSION_MINOR) + "\n";
  s += "Threads: " + std::to_string(std::thread::hardware_concurrency()) + "\n";
  s += "A .scad input and the outputs csgeval does not make need OpenSCAD 2021.01 ('openscad').\n";
  return s;
}

}  // namespace csgeval::tools
