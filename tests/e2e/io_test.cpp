// engine/io: every format reads back to the mesh written (exactly for the text formats), the
// layouts follow OpenSCAD's, output files appear only complete, float formats stay valid.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "engine/io/output_file.hpp"
#include "engine/io/read_mesh.hpp"
#include "engine/io/representable.hpp"
#include "engine/round/valid_solid.hpp"
#include "engine/io/write_mesh.hpp"
#include "engine/io/write_polygon.hpp"
#include "engine/mesh/mesh_checks.hpp"
#include "tests/e2e/meshes.hpp"
#include "tests/e2e/support.hpp"
#include "tools/meshdiff/metrics.hpp"

namespace csgeval::e2e {
namespace {

// The box [x0, x1] x [0, y1] x [0, z1].
TriangleMesh box(double x0, double x1, double y1 = 1, double z1 = 1) { return e2e::box({x0, 0, 0}, {x1, y1, z1}); }

std::string written(const TriangleMesh& m, io::Format f) {
  std::ostringstream s(std::ios::out | std::ios::binary);
  io::write_mesh(m, f, s);
  return std::move(s).str();
}

TEST(Io, EveryFormatReadsBack) {
  TempDir dir;
  const TriangleMesh m = box(0.1, 1.2345678901234567, 0.3, 2.0 / 3);
  for (const auto& [ext, format, exact] :
       {std::tuple{"stl", io::Format::kAsciiStl, true}, {"stl", io::Format::kBinaryStl, false},
        {"off", io::Format::kOff, true}, {"obj", io::Format::kObj, true}, {"amf", io::Format::kAmf, true},
        {"3mf", io::Format::kThreeMf, false}}) {
    SCOPED_TRACE(io::format_name(format));
    const fs::path p = dir.file(std::string("m.") + ext, written(m, format));
    const TriangleMesh back = io::read_mesh(p);
    ASSERT_EQ(back.triangles.size(), m.triangles.size());
    if (exact) {
      std::vector<Vec3> a = m.vertices, b = back.vertices;
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      EXPECT_EQ(a, b);  // every bit of every coordinate
      EXPECT_EQ(signed_volume(back), signed_volume(m));
    } else {
      for (const Vec3& v : back.vertices)  // float32 coordinates
        for (int i = 0; i < 3; ++i) EXPECT_EQ(v[i], double(float(v[i])));
      EXPECT_NEAR(signed_volume(back), signed_volume(m), 1e-6);
    }
  }
}

TEST(Io, ThreeMfHoldsWhatRepresentableRoundsTo) {
  // lib3mf writes floats with 6 decimals: the rounded mesh is exactly what reads back.
  TempDir dir;
  const TriangleMesh m = box(0.1234567891, 1234.5678912345, 0.30000000001, 2.0 / 3);
  const TriangleMesh r = io::make_representable(m, io::precision_of(io::Format::kThreeMf));
  const TriangleMesh back = io::read_mesh(dir.file("m.3mf", written(r, io::Format::kThreeMf)));
  std::vector<Vec3> a = r.vertices, b = back.vertices;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a[0].x, double(0.123456f));  // lib3mf truncates
}

TEST(Io, LayoutsFollowOpenSCAD) {
  const TriangleMesh m = box(0, 1);
  const std::string stl = written(m, io::Format::kAsciiStl);
  EXPECT_TRUE(stl.starts_with("solid OpenSCAD_Model\n  facet normal 0 0 -1\n    outer loop\n      vertex 0 0 0\n"));
  EXPECT_TRUE(stl.ends_with("    endloop\n  endfacet\nendsolid OpenSCAD_Model\n"));
  const std::string bin = written(m, io::Format::kBinaryStl);
  EXPECT_EQ(bin.size(), 84u + 50 * 12);
  EXPECT_EQ(uint8_t(bin[80]), 12);
  const std::string off = written(m, io::Format::kOff);
  EXPECT_TRUE(off.starts_with("OFF 8 12 0\n0 0 0 \n1 0 0 \n")) << off.substr(0, 40);
  EXPECT_NE(off.find("\n3 0 2 1\n"), std::string::npos);
  const std::string amf = written(m, io::Format::kAmf);
  EXPECT_TRUE(amf.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n<amf unit=\"millimeter\">\r\n"));
  EXPECT_TRUE(written(m, io::Format::kThreeMf).starts_with("PK"));  // a zip archive
  // 2D: one path per outline, y flipped; DXF lines.
  geometry::Polygon2d square;
  square.outlines.push_back({{{0, 0}, {2, 0}, {2, 1.5}, {0, 1.5}}, true});
  std::ostringstream svg, dxf;
  io::write_svg(square, svg);
  EXPECT_NE(svg.str().find("<svg width=\"2mm\" height=\"2mm\" viewBox=\"0 -2 2 2\""), std::string::npos) << svg.str();
  EXPECT_NE(svg.str().find("M 0,0 L 2,0 L 2,-1.5 L 0,-1.5 z"), std::string::npos) << svg.str();
  io::write_dxf(square, dxf);
  EXPECT_NE(dxf.str().find("LINE\n  8\n0\n 10\n2\n 20\n0\n 11\n2\n 21\n1.5\n"), std::string::npos) << dxf.str();
  EXPECT_TRUE(dxf.str().ends_with("  0\nEOF\n"));
}

// ASCII STL facet by facet, as a reader sees it: the corners to every bit (the shortest
// decimal that reads back), the normal as OpenSCAD prints it (printf's %g: 6 digits). The
// writer formats blocks side by side and each vertex once; a mesh over many blocks and vertex
// chunks, with repeated and unused vertices, must come out the same.
TEST(Io, AsciiStlIsEveryFacetInOrder) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-1000, 1000);
  TriangleMesh m;
  for (int i = 0; i < 30000; ++i) m.vertices.push_back({coordinate(rng), coordinate(rng), coordinate(rng) * 1e-9});
  m.vertices.push_back({0, 0, 0});
  for (int i = 0; i < 70000; ++i) {
    const uint32_t a = uint32_t(rng() % 30000), b = uint32_t(rng() % 30000);
    m.triangles.push_back({a, b, i % 7 ? uint32_t(rng() % 30000) : a});  // some degenerate: normal 0 0 0
  }
  const std::string stl = written(m, io::Format::kAsciiStl);
  std::istringstream in(stl);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  ASSERT_EQ(line, "solid OpenSCAD_Model");
  auto shortest = [](double v) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + 32, v == 0 ? 0.0 : v).ptr);
  };
  auto g6 = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v == 0 ? 0.0 : v);
    return std::string(buf);
  };
  size_t degenerate = 0;
  for (const Triangle& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    Vec3 n = cross(b - a, c - a);
    const double length = std::sqrt(dot(n, n));
    if (length > 0) n = Vec3{n.x / length, n.y / length, n.z / length};
    else ++degenerate;
    ASSERT_TRUE(std::getline(in, line));
    ASSERT_EQ(line, "  facet normal " + g6(n.x) + " " + g6(n.y) + " " + g6(n.z));
    ASSERT_TRUE(std::getline(in, line));
    ASSERT_EQ(line, "    outer loop");
    for (const Vec3* p : {&a, &b, &c}) {
      ASSERT_TRUE(std::getline(in, line));
      ASSERT_EQ(line, "      vertex " + shortest(p->x) + " " + shortest(p->y) + " " + shortest(p->z));
    }
    ASSERT_TRUE(std::getline(in, line));
    ASSERT_EQ(line, "    endloop");
    ASSERT_TRUE(std::getline(in, line));
    ASSERT_EQ(line, "  endfacet");
  }
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "endsolid OpenSCAD_Model");
  EXPECT_FALSE(std::getline(in, line));
  EXPECT_GT(degenerate, 9000u);
}

TEST(Io, ColorsInOffAndAmf) {
  const TriangleMesh m = box(0, 1);
  io::FaceColors colors(12);
  colors[0] = {1, 0, 0, 1};
  std::ostringstream off, amf;
  io::write_off(m, off, &colors);
  EXPECT_NE(off.str().find("\n3 0 2 1 1 0 0 1\n"), std::string::npos);
  EXPECT_NE(off.str().find("\n3 1 2 3 0.9764706 0.84313726 0.17254902 1\n"), std::string::npos) << off.str();
  io::write_amf(m, amf, &colors);
  EXPECT_NE(amf.str().find("<color><r>1</r><g>0</g><b>0</b><a>1</a></color>"), std::string::npos);
}

TEST(Io, AnOutputFileAppearsOnlyWhenComplete) {
  TempDir dir;
  const fs::path target = dir.path() / "out.off";
  {
    io::OutputFile out(target.string());
    EXPECT_FALSE(fs::exists(target));
    EXPECT_EQ(files_in(dir.path()).size(), 1u);  // the temporary file, beside the target
    EXPECT_THROW(out.commit([](std::ostream& o) {
      o << "OFF 8 12 0\n";
      throw std::runtime_error("evaluation failed");
    }),
                 std::runtime_error);
  }
  EXPECT_TRUE(files_in(dir.path()).empty());  // nothing left behind
  {
    io::OutputFile out(target.string());
    out.commit([](std::ostream& o) { o << "complete"; });
  }
  EXPECT_EQ(slurp(target), "complete");
  EXPECT_EQ(files_in(dir.path()), std::vector<std::string>{"out.off"});
  // An unwritable place fails before any work, naming the file.
  try {
    io::OutputFile bad((dir.path() / "missing" / "out.off").string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write '"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::OutputFile(dir.path().string()), Error);  // a directory
}

TEST(Io, FloatOutputStaysAValidSolid) {
  // 1 + 1e-9 is 1 in float: the second box's face lands on the first one's, the rounded mesh
  // overlaps itself, and the repair (a self-union of the rounded mesh) makes one solid of it.
  const TriangleMesh two = append(box(0, 1), box(1 + 1e-9, 2, 0.5, 0.5));
  ASSERT_TRUE(round::check_validity(two).valid());
  TriangleMesh naive;
  for (const Vec3& v : two.vertices) naive.vertices.push_back({float(v.x), float(v.y), float(v.z)});
  naive.triangles = two.triangles;
  EXPECT_FALSE(round::check_validity(naive).valid());
  const TriangleMesh f = io::make_representable(two, io::Precision::kFloat);
  EXPECT_TRUE(round::check_validity(f).valid());
  for (const Vec3& v : f.vertices)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(v[i], double(float(v[i])));
  EXPECT_NEAR(signed_volume(f), 1.25, 1e-6);
  EXPECT_EQ(count_components(f), 1u);
  // Double formats keep the mesh as it is.
  EXPECT_EQ(io::make_representable(two, io::Precision::kDouble).vertices, two.vertices);
}

TEST(Io, NestedShellsOfOneOrientationAreNotASolid) {
  const TriangleMesh outer = box(0, 3, 3, 3);
  TriangleMesh inner = box(1, 2, 2, 2);
  for (Vec3& v : inner.vertices) v.y += 0.5, v.z += 0.5;
  TriangleMesh cavity = inner;
  for (Triangle& t : cavity.triangles) std::swap(t[1], t[2]);
  const TriangleMesh nested = append(outer, inner), hollow = append(outer, cavity);
  const tools::MeshFigures a = tools::mesh_figures(nested), b = tools::mesh_figures(hollow);
  EXPECT_EQ(a.misoriented_shells, 1u);
  EXPECT_FALSE(a.valid());
  EXPECT_EQ(b.misoriented_shells, 0u);
  EXPECT_TRUE(b.valid());
  // A solid in the cavity of a solid is fine again; two solids side by side too.
  TriangleMesh core = box(1.25, 1.75);
  for (Vec3& v : core.vertices) v.y += 1, v.z += 1;
  EXPECT_TRUE(tools::mesh_figures(append(hollow, core)).valid());
  EXPECT_TRUE(tools::mesh_figures(append(box(0, 1), box(2, 3))).valid());
}

}  // namespace
}  // namespace csgeval::e2e
