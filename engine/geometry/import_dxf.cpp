// DXF as OpenSCAD 2021.01's DxfData: entities become line segments snapped to a 2^-10 grid
// (Grid2d, rounding, neighbour merge), segments are joined into paths (open ones first), and
// paths become outlines in reverse order; Clipper's even-odd union sanitizes them afterwards.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/imports.hpp"
#include "base/diagnostics.hpp"

namespace csgeval::geometry {
namespace {

constexpr double kGridCoarse = 0.0009765625;  // OpenSCAD's GRID_COARSE, 2^-10

// OpenSCAD's Grid2d<std::vector<int>>: round to the grid, or to the nearest already-used
// neighbouring cell (Manhattan distance, first in x, y order). Every alignment creates its cell.
class Grid2 {
 public:
  std::vector<int>& align(double& x, double& y) {
    int64_t ix = int64_t(std::round(x / kGridCoarse)), iy = int64_t(std::round(y / kGridCoarse));
    if (!cells_.count({ix, iy})) {
      int dist = 10;
      const int64_t cx = ix, cy = iy;
      for (int64_t jx = cx - 1; jx <= cx + 1; ++jx)
        for (int64_t jy = cy - 1; jy <= cy + 1; ++jy) {
          if (!cells_.count({jx, jy})) continue;
          const int d = std::abs(int(cx - jx)) + std::abs(int(cy - jy));
          if (d < dist) dist = d, ix = jx, iy = jy;
        }
    }
    x = ix * kGridCoarse, y = iy * kGridCoarse;
    return cells_[{ix, iy}];
  }
  std::vector<int>& data(double x, double y) { return align(x, y); }
  bool eq(double x1, double y1, double x2, double y2) {
    align(x1, y1);
    align(x2, y2);
    return std::fabs(x1 - x2) < kGridCoarse && std::fabs(y1 - y2) < kGridCoarse;
  }

 private:
  std::map<std::pair<int64_t, int64_t>, std::vector<int>> cells_;
};

struct Line {
  int idx[2];
  bool disabled = false;
};

bool parse_double(const std::string& s, double& out) {
  std::istringstream in(s);
  in.imbue(std::locale::classic());
  in >> out;
  return !s.empty() && !in.fail() && in.peek() == std::char_traits<char>::eof();
}

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

struct BadValue {};

std::vector<DxfData::Path> join_paths(Grid2& grid, const std::vector<Vec2>& points, std::vector<Line>& lines);

double number(const std::string& s) {
  double d;
  if (!parse_double(s, d)) throw BadValue{};
  return d;
}

}  // namespace

DxfData read_dxf(const std::filesystem::path& file, const DxfOptions& o, Warnings& warnings) {
  std::ifstream stream(file);
  if (!stream.good()) throw MissingFile("Can't open DXF file '" + file.string() + "'");
  const std::string fname = file.string();
  Grid2 grid;
  std::vector<Vec2> points;
  std::vector<Line> lines;
  std::unordered_map<std::string, std::vector<Line>> blockdata;
  bool in_entities = false, in_blocks = false;
  std::string current_block, mode, layer, iddata;
  int dimtype = 0;
  std::vector<double> xverts, yverts;
  double radius = 0, arc_start = 0, arc_stop = 0, ellipse_start = 0, ellipse_stop = 0;
  std::map<std::string, int> unsupported;
  DxfData::Dimension dimension;  // the DIMENSION being read: every entity's groups 10..16, 20..26
  std::vector<DxfData::Dimension> dimensions;

  auto add_point = [&](double x, double y) {
    points.push_back({x, y});
    return int(points.size()) - 1;
  };
  auto add_line = [&](double x1, double y1, double x2, double y2) {
    if (!in_entities && !in_blocks) return;
    if (in_entities && !(o.layer.empty() || o.layer == layer)) return;
    grid.align(x1, y1);
    grid.align(x2, y2);
    grid.data(x1, y1).push_back(int(lines.size()));
    grid.data(x2, y2).push_back(int(lines.size()));
    if (in_entities) lines.push_back({{add_point(x1, y1), add_point(x2, y2)}});
    if (in_blocks && !current_block.empty()) blockdata[current_block].push_back({{add_point(x1, y1), add_point(x2, y2)}});
  };
  auto coord = [&](const std::string& data, double origin) {
    return in_blocks ? number(data) : (number(data) - origin) * o.scale;
  };

  while (!stream.eof()) {
    std::string id_str, data;
    std::getline(stream, id_str);
    std::getline(stream, data);
    id_str = trim(id_str);
    data = trim(data);
    int id;
    {
      std::istringstream in(id_str);
      in >> id;
      if (id_str.empty() || in.fail() || in.peek() != std::char_traits<char>::eof()) {
        if (!stream.eof()) warnings.add("Illegal ID '" + id_str + "' in `" + fname + "'");
        break;
      }
    }
    try {
      // DxfData: every entity's coordinates 10..16 and 20..26 (11, 12, 16 and 21, 22, 26 are
      // relative: scaled only), for a DIMENSION.
      if ((id >= 10 && id <= 16) || (id >= 20 && id <= 26)) {
        const int k = id % 10, axis = id >= 20;
        const bool relative = k == 1 || k == 2 || k == 6;
        const double v = number(data);
        dimension.coords[k][axis] = in_blocks ? v : relative ? v * o.scale : (v - (axis ? o.origin_y : o.origin_x)) * o.scale;
      }
      switch (id) {
        case 0: {
          if (mode == "SECTION") {
            in_entities = iddata == "ENTITIES";
            in_blocks = iddata == "BLOCKS";
          } else if (mode == "LINE") {
            add_line(xverts.at(0), yverts.at(0), xverts.at(1), yverts.at(1));
          } else if (mode == "LWPOLYLINE") {
            const int n = int(std::max(xverts.size(), yverts.size()));
            for (int i = 1; i < n; ++i) add_line(xverts.at(i - 1), yverts.at(i - 1), xverts.at(i % n), yverts.at(i % n));
            if (dimtype & 0x01) add_line(xverts.at(n - 1), yverts.at(n - 1), xverts.at(0), yverts.at(0));
          } else if (mode == "CIRCLE") {
            const int n = get_fragments_from_r(radius, o.res);
            const double cx = xverts.at(0), cy = yverts.at(0);
            for (int i = 0; i < n; ++i) {
              const double a1 = (360.0 * i) / n, a2 = (360.0 * (i + 1)) / n;
              add_line(cos_degrees(a1) * radius + cx, sin_degrees(a1) * radius + cy, cos_degrees(a2) * radius + cx,
                       sin_degrees(a2) * radius + cy);
            }
          } else if (mode == "ARC") {
            const double cx = xverts.at(0), cy = yverts.at(0);
            int n = get_fragments_from_r(radius, o.res);
            while (arc_start > arc_stop) arc_stop += 360.0;
            const double arc_angle = arc_stop - arc_start;
            n = static_cast<int>(std::ceil(n * arc_angle / 360));
            for (int i = 0; i < n; ++i) {
              const double a1 = arc_start + arc_angle * i / n, a2 = arc_start + arc_angle * (i + 1) / n;
              add_line(cos_degrees(a1) * radius + cx, sin_degrees(a1) * radius + cy, cos_degrees(a2) * radius + cx,
                       sin_degrees(a2) * radius + cy);
            }
          } else if (mode == "ELLIPSE") {
            while (ellipse_start > ellipse_stop) ellipse_stop += 2 * M_PI;
            const double cx = xverts.at(0), cy = yverts.at(0), ex = xverts.at(1), ey = yverts.at(1);
            const double r_major = std::sqrt(ex * ex + ey * ey);
            double cosval = std::clamp(ex / r_major, -1.0, 1.0);
            double rot = std::acos(cosval);
            if (ey < 0.0) rot = 2 * M_PI - rot;
            const double r_minor = r_major * radius;  // the ratio comes in group 40
            const double sweep = ellipse_stop - ellipse_start;
            int n = get_fragments_from_r(r_major, o.res);
            n = static_cast<int>(std::ceil(n * sweep / (2 * M_PI)));
            double p1x = 0, p1y = 0;
            for (int i = 0; i <= n; ++i) {
              const double a = ellipse_start + sweep * i / n;
              const double px = std::cos(a) * r_major, py = std::sin(a) * r_minor;
              const double qx = std::cos(rot) * px - std::sin(rot) * py + cx;
              const double qy = std::sin(rot) * px + std::cos(rot) * py + cy;
              if (i > 0) add_line(p1x, p1y, qx, qy);
              p1x = qx, p1y = qy;
            }
          } else if (mode == "INSERT") {
            // Scale in groups 41/42, rotation in 50 (the parser does not check entity types).
            const std::vector<Line> block = blockdata[iddata];
            for (const Line& l : block) {
              const double a = arc_start;
              const double lx1 = points[l.idx[0]].x * ellipse_start, ly1 = points[l.idx[0]].y * ellipse_stop;
              const double lx2 = points[l.idx[1]].x * ellipse_start, ly2 = points[l.idx[1]].y * ellipse_stop;
              add_line((cos_degrees(a) * lx1 - sin_degrees(a) * ly1) * o.scale + xverts.at(0),
                       (sin_degrees(a) * lx1 + cos_degrees(a) * ly1) * o.scale + yverts.at(0),
                       (cos_degrees(a) * lx2 - sin_degrees(a) * ly2) * o.scale + xverts.at(0),
                       (sin_degrees(a) * lx2 + cos_degrees(a) * ly2) * o.scale + yverts.at(0));
            }
          } else if (mode == "BLOCK") {
            current_block = iddata;
          } else if (mode == "ENDBLK") {
            current_block.clear();
          } else if (mode == "DIMENSION") {
            if (o.layer.empty() || o.layer == layer) {
              dimension.type = dimtype;
              dimension.angle = arc_start;
              dimension.length = radius;
              dimensions.push_back(dimension);
            }
          } else if (mode == "ENDSEC") {
          } else if (in_blocks || (in_entities && (o.layer.empty() || o.layer == layer))) {
            unsupported[mode]++;
          }
          mode = data;
          layer.clear();
          iddata.clear();
          dimension = DxfData::Dimension{};
          dimtype = 0;
          xverts.clear();
          yverts.clear();
          radius = arc_start = arc_stop = 0;
          ellipse_start = ellipse_stop = 0;
          if (mode == "INSERT") ellipse_start = ellipse_stop = 1.0;
          break;
        }
        case 1: dimension.name = data; break;
        case 2: iddata = data; break;
        case 8: layer = data; break;
        case 10:
        case 11: xverts.push_back(coord(data, o.origin_x)); break;
        case 20:
        case 21: yverts.push_back(coord(data, o.origin_y)); break;
        case 40:
          radius = number(data);
          if (!in_blocks) radius *= o.scale;
          break;
        case 41: ellipse_start = number(data); break;
        case 42: ellipse_stop = number(data); break;
        case 50: arc_start = number(data); break;
        case 51: arc_stop = number(data); break;
        case 70: {
          std::istringstream in(data);
          if (!(in >> dimtype)) throw BadValue{};
          break;
        }
        default: break;
      }
    } catch (const BadValue&) {
      warnings.add("Illegal value '" + data + "'in `" + fname + "'");
    } catch (const std::out_of_range&) {
      warnings.add("Not enough input values for " + data + ". in '" + fname + "'");
    }
  }
  for (const auto& [entity, count] : unsupported) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%x", count);
    warnings.add("Unsupported DXF Entity '" + entity + "' (" + hex + ") in \"" + fname + "\".");
  }

  DxfData dxf;
  dxf.paths = join_paths(grid, points, lines);
  dxf.points = std::move(points);
  dxf.dimensions = std::move(dimensions);
  return dxf;
}

namespace {

// Joins segments into paths: first every open path (starting at an end no other enabled line
// touches), then closed ones; closed paths turned as OpenSCAD's fixup_path_direction turns them.
std::vector<DxfData::Path> join_paths(Grid2& grid, const std::vector<Vec2>& points, std::vector<Line>& lines) {
  using Path = DxfData::Path;
  std::vector<Path> paths;
  std::map<int, int> enabled;
  for (size_t i = 0; i < lines.size(); ++i) enabled[int(i)] = int(i);
  auto follow = [&](Path& path, int current_line, int current_point) {
    path.indices.push_back(lines[current_line].idx[current_point]);
    while (true) {
      path.indices.push_back(lines[current_line].idx[!current_point]);
      const Vec2 ref = points[lines[current_line].idx[!current_point]];
      lines[current_line].disabled = true;
      enabled.erase(current_line);
      const std::vector<int> lv = grid.data(ref.x, ref.y);
      bool found = false;
      for (int k : lv) {
        if (lines[k].disabled) continue;
        for (int end = 0; end < 2 && !found; ++end)
          if (grid.eq(ref.x, ref.y, points[lines[k].idx[end]].x, points[lines[k].idx[end]].y))
            current_line = k, current_point = end, found = true;
        if (found) break;
      }
      if (!found) break;
    }
  };
  while (!enabled.empty()) {
    int start_line = -1, start_point = 0;
    for (const auto& [unused, idx] : enabled) {
      for (int j = 0; j < 2 && start_line < 0; ++j) {
        const Vec2 p = points[lines[idx].idx[j]];
        const std::vector<int> lv = grid.data(p.x, p.y);
        bool touched = false;
        for (int k : lv)
          if (k != idx && !lines[k].disabled) touched = true;
        if (!touched) start_line = idx, start_point = j;
      }
      if (start_line >= 0) break;
    }
    if (start_line < 0) break;
    paths.emplace_back();
    follow(paths.back(), start_line, start_point);
  }
  while (!enabled.empty()) {
    paths.emplace_back();
    paths.back().closed = true;
    follow(paths.back(), enabled.begin()->second, 0);
  }
  // fixup_path_direction (stops at the first open path, as OpenSCAD's loop does).
  for (Path& path : paths) {
    if (!path.closed) break;
    auto& ind = path.indices;
    size_t b = 0;
    for (size_t j = 1; j < ind.size(); ++j)
      if (points[ind[j]].x < points[ind[b]].x) b = j;
    const size_t a = b == 0 ? ind.size() - 2 : b - 1;
    const size_t c = b == ind.size() - 1 ? 1 : b + 1;
    const double ax = points[ind[a]].x - points[ind[b]].x, ay = points[ind[a]].y - points[ind[b]].y;
    const double cx = points[ind[c]].x - points[ind[b]].x, cy = points[ind[c]].y - points[ind[b]].y;
    if (std::atan2(ax, ay) < std::atan2(cx, cy)) std::reverse(ind.begin(), ind.end());
  }
  return paths;
}

}  // namespace

Polygon2d import_dxf(const std::filesystem::path& file, const DxfOptions& o, Warnings& warnings) {
  const DxfData dxf = read_dxf(file, o, warnings);
  const std::vector<Vec2>& points = dxf.points;
  // toPolygon2d: each path backwards; open paths are closed.
  Polygon2d poly;
  for (const DxfData::Path& path : dxf.paths) {
    Outline2d outline;
    size_t end = path.indices.size();
    if (!path.closed) end++;
    for (size_t j = 1; j < end; ++j) outline.vertices.push_back(points[path.indices[path.indices.size() - j]]);
    poly.outlines.push_back(std::move(outline));
  }
  return poly;
}

}  // namespace csgeval::geometry
