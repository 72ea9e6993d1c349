// import() of DXF, STL, OFF and surface() against the real OpenSCAD 2021.01, on the corpus's
// files (skipped when CSGEVAL_CORPUS_DIR is absent) and on small files written here.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "tests/geometry/harness.hpp"

namespace csgeval::geometry::test {
namespace {

const std::filesystem::path kCorpus = CSGEVAL_CORPUS_DIR;

Node import_node(const std::string& file, std::vector<Argument> extra = {}) {
  std::vector<Argument> args{arg("file", str(file))};
  for (auto& a : extra) args.push_back(std::move(a));
  return call("import", std::move(args));
}
Node extrude(Node child) {
  return call("linear_extrude", {arg("height", num(1)), arg("center", boolean(false)), arg("convexity", num(1))}, {std::move(child)});
}

#define REQUIRE_CORPUS()                                                              \
  if (!std::filesystem::exists(kCorpus / "manifest.json")) GTEST_SKIP() << "no corpus at " << kCorpus

TEST(DxfVsOpenscad, CorpusLayersOriginsAndScales) {
  REQUIRE_CORPUS();
  Harness h;
  const std::string d = (kCorpus / "OpenSCAD").string() + "/";
  for (const char* layer : {"cutout1", "cutout2", "dorn"}) {
    SCOPED_TRACE(layer);
    EXPECT_SAME_VERTICES(h, extrude(import_node(d + "example007.dxf", {arg("layer", str(layer))})));
  }
  for (const char* layer : {"B", "E", "G", "X"}) {
    SCOPED_TRACE(layer);
    EXPECT_SAME_VERTICES(h, extrude(import_node(d + "example008.dxf", {arg("layer", str(layer))})));
  }
  EXPECT_SAME_VERTICES(h, extrude(import_node(d + "example009.dxf", {arg("layer", str("body"))})));
  EXPECT_SAME_VERTICES(h, extrude(import_node(d + "example009.dxf", {arg("layer", str("body")), arg("scale", num(2))})));
  EXPECT_SAME_VERTICES(h, extrude(import_node(d + "example009.dxf", {arg("layer", str("fan_side")), arg("origin", vec({0, -40}))})));
  EXPECT_SAME_VERTICES(h, extrude(import_node(d + "example009.dxf", {arg("layer", str("fan_top"))})));
  EXPECT_SAME_VERTICES(h, extrude(import_node(d + "example013.dxf")));
  const std::string slot = (kCorpus / "MiscThingiverse" / "paratslot.dxf").string();
  EXPECT_SAME_VERTICES(h, extrude(import_node(slot, {arg("layer", str("tslot1")), arg("$fn", num(60))})));
  // All layers at once overlap into a mesh with a doubly used edge: both refuse it.
  EXPECT_BOTH_REJECT(h, extrude(import_node(slot)));
}

TEST(StlVsOpenscad, CorpusFiles) {
  REQUIRE_CORPUS();
  Harness h;
  EXPECT_SAME_VERTICES(h, import_node((kCorpus / "OpenSCAD" / "example012.stl").string()));
  EXPECT_SAME_VERTICES(h, import_node((kCorpus / "OpenSCAD" / "example016.stl").string()));
}

TEST(SurfaceVsOpenscad, CorpusHeightmap) {
  REQUIRE_CORPUS();
  Harness h;
  const std::string f = (kCorpus / "OpenSCAD" / "example010.dat").string();
  for (bool center : {true, false}) {
    SCOPED_TRACE(center);
    EXPECT_SAME_VERTICES(h, call("surface", {arg("file", str(f)), arg("center", boolean(center)), arg("invert", boolean(false))}));
  }
}

// A small non-convex solid (an L prism) in each mesh format, written here.
struct LPrism {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;  // counter-clockwise seen from outside
  LPrism() {
    const double l[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    for (double z : {0.0, 1.5})
      for (auto& p : l) v.push_back({p[0] + 0.1, p[1] - 0.3, z});
    const int bottom[4][3] = {{0, 3, 1}, {1, 3, 2}, {0, 5, 3}, {3, 5, 4}};
    for (auto& b : bottom) {
      t.push_back({b[0], b[1], b[2]});
      t.push_back({b[0] + 6, b[2] + 6, b[1] + 6});
    }
    for (int i = 0; i < 6; ++i) {
      const int j = (i + 1) % 6;
      t.push_back({i, j, j + 6});
      t.push_back({i, j + 6, i + 6});
    }
  }
};

TEST(MeshFilesVsOpenscad, AsciiBinaryStlAndOff) {
  Harness h;
  const LPrism m;
  const auto dir = h.folder;
  {
    std::ofstream f(dir / "l_ascii.stl");
    f.precision(17);
    f << "solid l\n";
    for (auto& t : m.t) {
      f << " facet normal 0 0 0\n  outer loop\n";
      for (int k : t) f << "   vertex " << m.v[k].x << " " << m.v[k].y << " " << m.v[k].z << "\n";
      f << "  endloop\n endfacet\n";
    }
    f << "endsolid l\n";
  }
  {
    std::ofstream f(dir / "l_binary.stl", std::ios::binary);
    char header[80] = {};
    f.write(header, 80);
    const uint32_t n = uint32_t(m.t.size());
    f.write(reinterpret_cast<const char*>(&n), 4);
    for (auto& t : m.t) {
      float data[12] = {};
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) data[3 + 3 * k + c] = float(m.v[t[k]][c]);
      f.write(reinterpret_cast<const char*>(data), 48);
      f.write("\0\0", 2);
    }
  }
  {
    std::ofstream f(dir / "l.off");
    f.precision(17);
    f << "OFF\n" << m.v.size() << " " << m.t.size() << " 0\n";
    for (auto& p : m.v) f << p.x << " " << p.y << " " << p.z << "\n";
    for (auto& t : m.t) f << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  }
  for (const char* name : {"l_ascii.stl", "l_binary.stl", "l.off"}) {
    SCOPED_TRACE(name);
    EXPECT_SAME_VERTICES(h, import_node((dir / name).string()));
  }
}

}  // namespace
}  // namespace csgeval::geometry::test
