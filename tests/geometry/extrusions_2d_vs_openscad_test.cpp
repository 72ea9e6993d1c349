// 2D nodes (through linear_extrude, so that OpenSCAD's exact .nef3 shows their vertices) and the
// extrusions themselves, against the real OpenSCAD 2021.01.
#include <gtest/gtest.h>

#include "tests/geometry/harness.hpp"

namespace csgeval::geometry::test {
namespace {

Node square(double x, double y, bool center = false) {
  return call("square", {arg("size", vec({x, y})), arg("center", boolean(center))});
}
Node circle(double r, double fn) {
  return call("circle", {arg("$fn", num(fn)), arg("$fa", num(12)), arg("$fs", num(2)), arg("r", num(r))});
}
Node translate(double x, double y, Node child) {
  return call("multmatrix", {arg("m", list({vec({1, 0, 0, x}), vec({0, 1, 0, y}), vec({0, 0, 1, 0}), vec({0, 0, 0, 1})}))},
              {std::move(child)});
}
Node rotate_z(double c, double s, Node child) {
  return call("multmatrix", {arg("m", list({vec({c, -s, 0, 0}), vec({s, c, 0, 0}), vec({0, 0, 1, 0}), vec({0, 0, 0, 1})}))},
              {std::move(child)});
}
Node extrude(Node child, std::vector<Argument> extra = {}) {
  std::vector<Argument> args{arg("height", num(1)), arg("center", boolean(false)), arg("convexity", num(1))};
  for (auto& a : extra) args.push_back(std::move(a));
  return call("linear_extrude", std::move(args), {std::move(child)});
}
Node points_polygon(std::vector<std::vector<double>> pts, std::vector<std::vector<double>> paths = {}) {
  std::vector<Value> p, q;
  for (const auto& v : pts) p.push_back(vec({v[0], v[1]}));
  for (const auto& path : paths) {
    std::vector<Value> idx;
    for (double d : path) idx.push_back(num(d));
    q.push_back(list(idx));
  }
  return call("polygon", {arg("points", list(p)), arg("paths", paths.empty() ? Value() : list(q)), arg("convexity", num(1))});
}

TEST(LinearExtrudeVsOpenscad, TwistScaleSlicesCenter) {
  Harness h;
  EXPECT_SAME_VERTICES(h, extrude(square(2, 1), {arg("twist", num(360)), arg("slices", num(12))}));
  EXPECT_SAME_VERTICES(h, extrude(square(2, 2, true), {arg("twist", num(360))}));  // slices from $fn/$fa/$fs
  EXPECT_SAME_VERTICES(h, extrude(square(2, 2, true), {arg("scale", vec({0, 0}))}));
  // Scaled to zero in one axis only: the top collapses to a segment and CGAL refuses the mesh.
  EXPECT_BOTH_REJECT(h, extrude(circle(1, 16), {arg("scale", vec({0.5, 0})), arg("slices", num(3))}));
  EXPECT_SAME_VERTICES(h, extrude(circle(1, 16), {arg("scale", vec({0, 0})), arg("slices", num(3))}));
  EXPECT_SAME_VERTICES(h, extrude(circle(3, 0), {arg("twist", num(-90)), arg("scale", vec({0.3, 0.3}))}));
  EXPECT_SAME_VERTICES(h, extrude(translate(1, 0, circle(1, 10)), {arg("twist", num(90)), arg("scale", vec({2, 1}))}));
  const Node centered = call("linear_extrude", {arg("height", num(3)), arg("center", boolean(true)), arg("twist", num(45)),
                                                arg("$fn", num(20))},
                             {square(1, 1)});
  EXPECT_SAME_VERTICES(h, centered);
}

TEST(RotateExtrudeVsOpenscad, AnglesAndProfilesTouchingTheAxis) {
  Harness h;
  auto rot = [](double angle, double fn, Node child) {
    return call("rotate_extrude", {arg("angle", num(angle)), arg("convexity", num(2)), arg("$fn", num(fn))}, {std::move(child)});
  };
  EXPECT_SAME_VERTICES(h, rot(360, 24, translate(2, 0, circle(1, 12))));
  EXPECT_SAME_VERTICES(h, rot(90, 24, translate(2, 0, circle(1, 12))));
  EXPECT_SAME_VERTICES(h, rot(360, 16, square(1, 2)));  // touches the axis along an edge
  EXPECT_SAME_VERTICES(h, rot(90, 16, square(1, 2)));
  EXPECT_SAME_VERTICES(h, rot(-120, 10, points_polygon({{0, 0}, {2, 0}, {0, 3}})));  // a vertex on the axis
  EXPECT_SAME_VERTICES(h, rot(360, 0, translate(-3, 0, circle(1, 8))));              // negative X side
}

TEST(PolygonVsOpenscad, HolesAndSelfIntersections) {
  Harness h;
  EXPECT_SAME_VERTICES(h, extrude(points_polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {3, 3}, {1, 3}},
                                                 {{0, 1, 2, 3}, {4, 5, 6, 7}})));
  // A bowtie and a self-crossing pentagon: Clipper's even-odd union leaves pieces that touch at a
  // point; extruded, they share an edge, and CGAL 2021 refuses the mesh (OpenSCAD drops it).
  EXPECT_BOTH_REJECT(h, extrude(points_polygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}})));
  EXPECT_BOTH_REJECT(h, extrude(points_polygon({{0, 0}, {3.3, 0.1}, {1.7, 2.9}, {0.2, 1.1}, {2.5, 1.5}})));
  // An outline crossing itself twice: the even-odd pieces touch where it crosses.
  EXPECT_BOTH_REJECT(h, extrude(points_polygon({{0, 0}, {4, 0}, {4, 3}, {1, 3}, {1, 1}, {3, 1}, {3, 4}, {0, 4}})));
}

TEST(Booleans2dVsOpenscad, UnionDifferenceIntersection) {
  Harness h;
  const Node a = square(2, 2), b = translate(1, 1, circle(1.2, 20)), c = rotate_z(0.866025, 0.5, square(1.5, 0.5, true));
  EXPECT_SAME_VERTICES(h, extrude(call("union", {}, {a, b, c})));
  EXPECT_SAME_VERTICES(h, extrude(call("difference", {}, {a, b, c})));
  EXPECT_SAME_VERTICES(h, extrude(call("intersection", {}, {a, b})));
  EXPECT_SAME_VERTICES(h, extrude(call("group", {}, {a, translate(3, 0, b)})));
}

TEST(OffsetVsOpenscad, RoundDeltaChamfer) {
  Harness h;
  const Node shape = points_polygon({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}});
  auto off = [&](std::vector<Argument> args) { return extrude(call("offset", std::move(args), {shape})); };
  EXPECT_SAME_VERTICES(h, off({arg("r", num(0.5)), arg("$fn", num(0)), arg("$fa", num(12)), arg("$fs", num(2))}));
  EXPECT_SAME_VERTICES(h, off({arg("r", num(0.3)), arg("$fn", num(16))}));
  EXPECT_SAME_VERTICES(h, off({arg("r", num(-0.2)), arg("$fn", num(16))}));
  EXPECT_SAME_VERTICES(h, off({arg("delta", num(0.5)), arg("chamfer", boolean(false))}));
  EXPECT_SAME_VERTICES(h, off({arg("delta", num(0.5)), arg("chamfer", boolean(true))}));
  EXPECT_SAME_VERTICES(h, off({arg("delta", num(-0.25)), arg("chamfer", boolean(true))}));
}

TEST(HullMinkowskiResize2dVsOpenscad, Basic) {
  Harness h;
  EXPECT_SAME_VERTICES(h, extrude(call("hull", {}, {square(1, 1), translate(3, 1, circle(1, 12))})));
  EXPECT_SAME_VERTICES(h, extrude(call("minkowski", {arg("convexity", num(0))}, {square(2, 1), circle(0.5, 8)})));
  EXPECT_SAME_VERTICES(h, extrude(call("resize", {arg("newsize", vec({3, 0, 0})), arg("auto", vec({1, 1, 1}))},
                                       {circle(1, 12)})));
  EXPECT_SAME_VERTICES(h, extrude(call("resize", {arg("newsize", vec({3, 1, 0}))}, {square(1, 2)})));
}

TEST(Hull3dMinkowskiResize3dVsOpenscad, Basic) {
  Harness h;
  const Node s = call("sphere", {arg("$fn", num(12)), arg("r", num(1))});
  const Node c = call("cube", {arg("size", vec({1, 2, 3}))});
  const Node moved = call("multmatrix", {arg("m", list({vec({1, 0, 0, 4}), vec({0, 1, 0, 0}), vec({0, 0, 1, 1}), vec({0, 0, 0, 1})}))}, {s});
  EXPECT_SAME_VERTICES(h, call("hull", {}, {c, moved}));
  EXPECT_SAME_VERTICES(h, call("minkowski", {arg("convexity", num(0))}, {c, s}));
  EXPECT_SAME_VERTICES(h, call("resize", {arg("newsize", vec({3, 0, 0})), arg("auto", vec({1, 1, 1}))}, {s}));
  EXPECT_SAME_VERTICES(h, call("resize", {arg("newsize", vec({2, 2, 2})), arg("auto", vec({0, 0, 0}))}, {moved}));
}

TEST(ProjectionVsOpenscad, CutAndShadow) {
  Harness h;
  const Node s = call("sphere", {arg("$fn", num(16)), arg("r", num(2))});
  const Node tilted = call("multmatrix", {arg("m", list({vec({1, 0, 0, 0}), vec({0, 0.866025, -0.5, 0}), vec({0, 0.5, 0.866025, 0.3}),
                                                        vec({0, 0, 0, 1})}))},
                           {call("cube", {arg("size", vec({2, 1, 3})), arg("center", boolean(true))})});
  EXPECT_SAME_VERTICES(h, extrude(call("projection", {arg("cut", boolean(false))}, {s})));
  EXPECT_SAME_VERTICES(h, extrude(call("projection", {arg("cut", boolean(false))}, {tilted})));
  EXPECT_SAME_VERTICES(h, extrude(call("projection", {arg("cut", boolean(true))}, {s})));
  EXPECT_SAME_VERTICES(h, extrude(call("projection", {arg("cut", boolean(true))}, {tilted})));
}

}  // namespace
}  // namespace csgeval::geometry::test
