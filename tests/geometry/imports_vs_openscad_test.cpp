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

// The deprecated file= of the extrusions (OpenSCAD's example009.scad uses both): the DXF read
// with the extrusion's scale, which linear_extrude also applies to the top (GeometryEvaluator).
TEST(DxfVsOpenscad, ExtrusionsReadTheirFile) {
  REQUIRE_CORPUS();
  Harness h;
  const std::string f = (kCorpus / "OpenSCAD" / "example009.dxf").string();
  EXPECT_SAME_VERTICES(h, call("linear_extrude", {arg("file", str(f)), arg("layer", str("body")), arg("height", num(22)),
                                                  arg("center", boolean(true)), arg("convexity", num(10)), arg("twist", num(-2))}));
  EXPECT_SAME_VERTICES(h, call("linear_extrude", {arg("file", str(f)), arg("layer", str("fan_top")), arg("height", num(5)),
                                                  arg("scale", num(0.5)), arg("origin", vec({0, 0}))}));
  EXPECT_SAME_VERTICES(h, call("rotate_extrude", {arg("file", str(f)), arg("layer", str("fan_side")), arg("origin", vec({0, -40})),
                                                  arg("convexity", num(10)), arg("$fn", num(16))}));
  EXPECT_TRUE(h.warned("Support for reading files in linear_extrude will be removed"));
}

// PNG heightmaps (tests/geometry/data, written by hand): 8-bit gray with a gAMA chunk (ignored,
// as lodepng ignores it), RGB, a 2-bit palette, 16-bit gray (high bytes), each plain and inverted.
TEST(SurfaceVsOpenscad, PngHeightmaps) {
  Harness h;
  const std::string d = std::string(CSGEVAL_SOURCE_DIR) + "/tests/geometry/data/";
  for (const char* f : {"gray8.png", "rgb8.png", "palette2.png", "gray16.png"})
    for (bool invert : {false, true}) {
      SCOPED_TRACE(std::string(f) + (invert ? " inverted" : ""));
      EXPECT_SAME_VERTICES(h, call("surface", {arg("file", str(d + f)), arg("center", boolean(true)), arg("invert", boolean(invert))}));
    }
  // A PNG signature before garbage: OpenSCAD's warning, nothing.
  std::ofstream(h.folder / "bad.png") << std::string("\x89PNG\r\n\x1a\n", 8) << "not an image";
  EXPECT_TRUE(evaluate_polyset(call("surface", {arg("file", str((h.folder / "bad.png").string()))}), h.ctx).empty());
  EXPECT_TRUE(h.warned("Can't read PNG image '"));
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

namespace csgeval::geometry::test {
namespace {

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(SvgVsOpenscad, ShapesPathsTransformsAndPage) {
  Harness h;
  const auto dir = h.folder;
  const std::string head = R"svg(<?xml version="1.0"?><svg xmlns="http://www.w3.org/2000/svg" )svg";
  const std::vector<std::pair<std::string, std::string>> files = {
      {"rect.svg", head + R"svg(width="100" height="50"><rect x="10" y="5" width="30" height="20"/></svg>)svg"},
      {"rounded.svg", head + R"svg(width="100mm" height="50mm" viewBox="0 0 100 50"><rect x="10" y="5" width="30" height="20" rx="4"/></svg>)svg"},
      {"circle.svg", head + R"svg(width="40" height="40"><circle cx="20" cy="20" r="15"/><ellipse cx="10" cy="5" rx="6" ry="3"/></svg>)svg"},
      {"path.svg", head + R"svg(width="60px" height="60px"><path d="M 10 10 L 50 10 Q 55 30 50 50 C 40 55 20 55 10 50 A 20 20 0 0 1 10 10 z"/></svg>)svg"},
      {"relative.svg", head + R"svg(width="60" height="60"><path d="m5,5 h20 v10 s-5,10 -10,10 t-10,-10 z M30 30 l10 0 0 10 -10 0 z"/></svg>)svg"},
      {"group.svg", head + R"svg(width="80" height="80" viewBox="0 0 160 160"><g transform="translate(20,10) rotate(30)"><polygon points="0,0 40,0 40,20 0,20"/><g transform="scale(2)"><rect x="5" y="15" width="5" height="5"/></g></g></svg>)svg"},
      {"stroke.svg", head + R"svg(width="50" height="50"><polyline points="5,5 20,30 40,10" stroke-width="3"/><line x1="0" y1="45" x2="45" y2="45"/></svg>)svg"},
  };
  for (const auto& [name, text] : files) {
    SCOPED_TRACE(name);
    write(dir / name, text);
    const Node n = call("linear_extrude", {arg("height", num(1))}, {call("import", {arg("file", str((dir / name).string()))})});
    EXPECT_SAME_VERTICES(h, n);
    const Node centered = call("linear_extrude", {arg("height", num(1))},
                               {call("import", {arg("file", str((dir / name).string())), arg("center", boolean(true)), arg("dpi", num(96))})});
    EXPECT_SAME_VERTICES(h, centered);
  }
}

TEST(MeshFilesVsOpenscad, AmfAnd3mf) {
  Harness h;
  // OpenSCAD's own exports of a non-convex solid, read back by both.
  const std::string scad = "difference(){cube([3,2,1]);translate([1,0.5,-1])cube([1,1,3]);}";
  for (const char* ext : {"amf", "3mf"}) {
    SCOPED_TRACE(ext);
    const OpenscadRun r = run_openscad(scad, ext, h.folder.string());
    if (::testing::Test::IsSkipped()) return;
    ASSERT_FALSE(r.file.empty()) << r.output;
    const auto file = h.folder / (std::string("solid.") + ext);
    std::ofstream(file, std::ios::binary) << r.file;
    EXPECT_SAME_VERTICES(h, call("import", {arg("file", str(file.string()))}));
  }
}

}  // namespace
}  // namespace csgeval::geometry::test
