// Each language feature (tests/scad/features/*.scad) against OpenSCAD 2021.01: the .csg text it
// writes (6 digits) and its messages, byte for byte. expected/ holds openscad's output, so the
// comparison runs without openscad; FeatureMatchesLiveOpenscad checks expected/ against the
// openscad on PATH.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "tests/scad/scad_support.hpp"

namespace csgeval::scad::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kFeatures = fs::path(CSGEVAL_SOURCE_DIR) / "tests" / "scad" / "features";

std::vector<std::string> feature_names() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kFeatures))
    if (e.path().extension() == ".scad") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// NAME.args: openscad's extra arguments (-D, -p, -P, --hardwarnings), one per line.
std::vector<std::string> arguments_of(const std::string& name) {
  std::vector<std::string> args;
  std::istringstream in(read_text(kFeatures / (name + ".args")));
  for (std::string line; std::getline(in, line);) args.push_back(line);
  return args;
}

Options options_for(const std::vector<std::string>& args) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-D") o.defines.push_back(args.at(++i));
    else if (args[i] == "-p") o.parameter_file = args.at(++i);
    else if (args[i] == "-P") o.parameter_set = args.at(++i);
    else if (args[i] == "--hardwarnings") o.hard_warnings = true;
    else ADD_FAILURE() << "unknown argument " << args[i];
  }
  return o;
}

// openscad prints "Can't parse file 'F'!" and an empty line after a syntax error; the library
// gives the same lines (the CLI adds its own error line).
class Feature : public ::testing::TestWithParam<std::string> {};

TEST_P(Feature, MatchesOpenscadsOutput) {
  const std::string name = GetParam();
  const ScadRun mine = run_native(kFeatures / (name + ".scad"), options_for(arguments_of(name)));
  const fs::path csg = kFeatures / "expected" / (name + ".csg");
  EXPECT_EQ(mine.parsed, fs::exists(csg));
  if (fs::exists(csg)) {
    EXPECT_EQ(mine.csg, read_text(csg));
  }
  EXPECT_EQ(mine.messages, read_text(kFeatures / "expected" / (name + ".log")));
}

TEST_P(Feature, ExpectedIsLiveOpenscadsOutput) {
  const std::string name = GetParam();
  const auto reference = run_openscad(kFeatures / (name + ".scad"), arguments_of(name));
  if (!reference) GTEST_SKIP() << "openscad is not on PATH";
  const fs::path csg = kFeatures / "expected" / (name + ".csg");
  EXPECT_EQ(reference->parsed, fs::exists(csg));
  if (reference->parsed) {
    EXPECT_EQ(reference->csg, read_text(csg));
  }
  EXPECT_EQ(reference->messages, read_text(kFeatures / "expected" / (name + ".log")));
}

INSTANTIATE_TEST_SUITE_P(Scad, Feature, ::testing::ValuesIn(feature_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace csgeval::scad::testing
