// File formats read by import() and surface(), as OpenSCAD 2021.01 reads them. Each reader
// throws ImportFailure with a message (the caller adds the .csg location); a file that cannot be
// opened throws MissingFile.
#pragma once

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/geometry/fragments.hpp"
#include "engine/geometry/polyset.hpp"

namespace csgeval {
class Warnings;
}

namespace csgeval::geometry {

struct ImportFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct MissingFile : ImportFailure {
  using ImportFailure::ImportFailure;
};

// Binary when the size is 84 + 50 * (count at byte 80); else ASCII when it starts with "solid".
PolySet import_stl(const std::filesystem::path& file);
// OFF via CGAL's Polyhedron reader, faces as CGAL stores them.
PolySet import_off(const std::filesystem::path& file);
PolySet import_amf(const std::filesystem::path& file);
PolySet import_3mf(const std::filesystem::path& file);

// surface(): a .dat heightmap (rows of numbers, '#' comments) or PNG is not read here.
PolySet import_surface(const std::filesystem::path& file, bool center, bool invert, int convexity);
// A PNG's signature; the heights of its pixels as surface() reads them, by (row from the
// bottom, column) (throws ImportFailure "Can't read PNG image 'NAME'").
bool is_png(const std::string& bytes);
std::map<std::pair<int, int>, double> png_heightmap(const std::string& bytes, bool invert, const std::string& name);

struct DxfOptions {
  std::string layer;  // "" = all layers
  double origin_x = 0, origin_y = 0, scale = 1;
  Resolution res;
};
// OpenSCAD's DxfData: the points, the paths joined from LINE/ARC/CIRCLE/ELLIPSE/LWPOLYLINE/
// INSERT segments (open ones first), and the DIMENSION entities (for dxf_dim()).
struct DxfData {
  struct Path {
    std::vector<int> indices;
    bool closed = false;
  };
  struct Dimension {
    int type = 0;               // group 70
    double coords[7][2] = {};   // groups 10..16 (x) and 20..26 (y)
    double angle = 0;           // group 50
    double length = 0;          // group 40
    std::string name;           // group 1
  };
  std::vector<Vec2> points;
  std::vector<Path> paths;
  std::vector<Dimension> dimensions;
};
DxfData read_dxf(const std::filesystem::path& file, const DxfOptions& options, Warnings& warnings);
// DxfData(...).toPolygon2d().
Polygon2d import_dxf(const std::filesystem::path& file, const DxfOptions& options, Warnings& warnings);

// SVG shapes and paths (libsvg's subset), y flipped, scaled from `dpi`, optionally centered.
Polygon2d import_svg(const std::filesystem::path& file, double dpi, bool center, const Resolution& res);

}  // namespace csgeval::geometry
