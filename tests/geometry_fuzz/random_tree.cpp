#include "tests/geometry_fuzz/random_tree.hpp"

#include <algorithm>
#include <array>
#include <random>
#include <sstream>

namespace csgeval::fuzz {
namespace {

using Point = std::array<long, 3>;

// A portable generator of small integers (std::uniform_int_distribution differs between
// standard libraries; a seed must give the same tree everywhere).
class Dice {
 public:
  explicit Dice(uint64_t seed) : rng_(seed) {}
  long in(long lo, long hi) { return lo + long(rng_() % uint64_t(hi - lo + 1)); }
  bool chance(int percent) { return in(0, 99) < percent; }

 private:
  std::mt19937_64 rng_;
};

std::string number(long v) { return std::to_string(v); }

std::string points_text(const std::vector<std::vector<long>>& points) {
  std::string s = "[";
  for (size_t i = 0; i < points.size(); ++i) {
    s += i ? ", [" : "[";
    for (size_t k = 0; k < points[i].size(); ++k) s += (k ? ", " : "") + number(points[i][k]);
    s += "]";
  }
  return s + "]";
}

void add_triangle(TriangleMesh& m, uint32_t a, uint32_t b, uint32_t c) { m.triangles.push_back({a, b, c}); }

// The box [lo, hi] as an outward mesh.
TriangleMesh box_mesh(const Point& lo, const Point& hi) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back({double(k & 1 ? hi[0] : lo[0]), double(k & 2 ? hi[1] : lo[1]), double(k & 4 ? hi[2] : lo[2])});
  // Faces by corner bits: x = bit 0, y = bit 1, z = bit 2; each quad counter-clockwise from outside.
  const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) add_triangle(m, q[0], q[1], q[2]), add_triangle(m, q[0], q[2], q[3]);
  return m;
}

// cube(size) under a signed permutation of the axes and a translation: a box again.
TreeNode random_box(Dice& dice) {
  const Point size{dice.in(1, 3), dice.in(1, 3), dice.in(1, 3)};
  std::array<int, 3> axis{0, 1, 2};
  for (int k = 2; k > 0; --k) std::swap(axis[k], axis[dice.in(0, k)]);
  const bool turned = dice.chance(40);
  std::array<long, 3> sign{1, 1, 1}, offset{dice.in(-2, 2), dice.in(-2, 2), dice.in(-2, 2)};
  for (long& s : sign)
    if (turned && dice.chance(50)) s = -1;
  if (!turned) axis = {0, 1, 2};
  // Row r of the matrix maps input axis axis[r] to output r with sign[r].
  std::ostringstream matrix;
  matrix << "multmatrix([";
  Point lo{}, hi{};
  for (int r = 0; r < 3; ++r) {
    matrix << (r ? ", [" : "[");
    for (int c = 0; c < 3; ++c) matrix << (c == axis[r] ? number(sign[r]) : "0") << ", ";
    matrix << offset[r] << "]";
    const long a = offset[r], b = offset[r] + sign[r] * size[axis[r]];
    lo[r] = std::min(a, b), hi[r] = std::max(a, b);
  }
  matrix << ", [0, 0, 0, 1]]) cube(size = [" << size[0] << ", " << size[1] << ", " << size[2] << "], center = false);";
  return {TreeNode::Kind::kLeaf, matrix.str(), box_mesh(lo, hi), {}};
}

long orientation(const Point& a, const Point& b, const Point& c, const Point& d) {
  const long u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
             w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// A tetrahedron of grid points as polyhedron() (faces clockwise from outside: OpenSCAD's order).
TreeNode random_tetrahedron(Dice& dice) {
  std::array<Point, 4> p;
  do
    for (Point& q : p) q = {dice.in(-2, 3), dice.in(-2, 3), dice.in(-2, 3)};
  while (orientation(p[0], p[1], p[2], p[3]) == 0);
  if (orientation(p[0], p[1], p[2], p[3]) < 0) std::swap(p[1], p[2]);
  TriangleMesh m;
  for (const Point& q : p) m.vertices.push_back({double(q[0]), double(q[1]), double(q[2])});
  const std::vector<std::vector<long>> outward = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::vector<std::vector<long>> clockwise;
  for (const auto& f : outward) {
    add_triangle(m, uint32_t(f[0]), uint32_t(f[1]), uint32_t(f[2]));
    clockwise.push_back({f[0], f[2], f[1]});
  }
  std::vector<std::vector<long>> points;
  for (const Point& q : p) points.push_back({q[0], q[1], q[2]});
  const std::string csg =
      "polyhedron(points = " + points_text(points) + ", faces = " + points_text(clockwise) + ", convexity = 1);";
  return {TreeNode::Kind::kLeaf, csg, m, {}};
}

long cross(const std::array<long, 2>& o, const std::array<long, 2>& a, const std::array<long, 2>& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// The convex hull of grid points, counter-clockwise, without collinear points (Andrew's monotone
// chain).
std::vector<std::array<long, 2>> convex_polygon(std::vector<std::array<long, 2>> pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return {};
  std::vector<std::array<long, 2>> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h.size() >= 3 ? h : std::vector<std::array<long, 2>>{};
}

// linear_extrude() of a convex grid polygon, raised by a grid step or two.
TreeNode random_prism(Dice& dice) {
  std::vector<std::array<long, 2>> polygon;
  while (polygon.empty()) {
    std::vector<std::array<long, 2>> pts(size_t(dice.in(3, 6)));
    for (auto& q : pts) q = {dice.in(-2, 3), dice.in(-2, 3)};
    polygon = convex_polygon(pts);
  }
  const long z0 = dice.in(-2, 1), height = dice.in(1, 3);
  TriangleMesh m;
  const uint32_t n = uint32_t(polygon.size());
  for (long z : {z0, z0 + height})
    for (const auto& q : polygon) m.vertices.push_back({double(q[0]), double(q[1]), double(z)});
  for (uint32_t i = 1; i + 1 < n; ++i) {
    add_triangle(m, 0, i + 1, i);              // bottom, seen from below
    add_triangle(m, n, n + i, n + i + 1);      // top
  }
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n;
    add_triangle(m, i, j, n + j), add_triangle(m, i, n + j, n + i);
  }
  std::vector<std::vector<long>> points;
  for (const auto& q : polygon) points.push_back({q[0], q[1]});
  const std::string csg = "multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, " + number(z0) +
                          "], [0, 0, 0, 1]]) linear_extrude(height = " + number(height) +
                          ", center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) "
                          "polygon(points = " + points_text(points) + ", paths = undef, convexity = 1);";
  return {TreeNode::Kind::kLeaf, csg, m, {}};
}

TreeNode random_leaf(Dice& dice, bool boxes_only) {
  const long pick = boxes_only ? 0 : dice.in(0, 9);
  // Mostly boxes: their booleans stay on the grid and are compared exactly.
  if (pick < 6) return random_box(dice);
  if (pick < 8) return random_tetrahedron(dice);
  return random_prism(dice);
}

TreeNode random_node(Dice& dice, int depth, bool boxes_only) {
  if (depth >= 3 || (depth > 0 && dice.chance(35))) return random_leaf(dice, boxes_only);
  static constexpr TreeNode::Kind kOperations[] = {TreeNode::Kind::kUnion, TreeNode::Kind::kDifference,
                                                   TreeNode::Kind::kIntersection, TreeNode::Kind::kHull,
                                                   TreeNode::Kind::kGroup};
  TreeNode node;
  node.kind = kOperations[dice.in(0, 4)];
  const long n = dice.in(2, 3);
  for (long c = 0; c < n; ++c) {
    // Now and then a copy of an earlier sibling: duplicate solids.
    if (c > 0 && dice.chance(12)) node.children.push_back(node.children[size_t(dice.in(0, c - 1))]);
    else node.children.push_back(random_node(dice, depth + 1, boxes_only));
  }
  return node;
}

const char* operation_name(TreeNode::Kind k) {
  switch (k) {
    case TreeNode::Kind::kUnion: return "union";
    case TreeNode::Kind::kDifference: return "difference";
    case TreeNode::Kind::kIntersection: return "intersection";
    case TreeNode::Kind::kHull: return "hull";
    default: return "group";
  }
}

void write(const TreeNode& t, int depth, std::string& out) {
  out.append(size_t(depth), '\t');
  if (t.kind == TreeNode::Kind::kLeaf) {
    out += t.leaf_csg + "\n";
    return;
  }
  out += std::string(operation_name(t.kind)) + "() {\n";
  for (const TreeNode& c : t.children) write(c, depth + 1, out);
  out.append(size_t(depth), '\t');
  out += "}\n";
}

}  // namespace

TreeNode random_tree(uint64_t seed) {
  Dice dice(seed);
  // A third of the trees are of boxes only: on the grid throughout, compared exactly.
  const bool boxes_only = dice.chance(33);
  return random_node(dice, 0, boxes_only);
}

std::string to_csg(const TreeNode& tree) {
  std::string out;
  write(tree, 0, out);
  return out;
}

}  // namespace csgeval::fuzz
