#include "engine/io/write_polygon.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/io/number_text.hpp"

namespace csgeval::io {

void write_svg(const geometry::Polygon2d& polygon, std::ostream& out) {
  const geometry::Box3 b = geometry::bounding_box(polygon);
  const bool empty = b.empty();
  const int minx = empty ? 0 : int(std::floor(b.min.x)), miny = empty ? 0 : int(std::floor(-b.max.y));
  const int maxx = empty ? 0 : int(std::ceil(b.max.x)), maxy = empty ? 0 : int(std::ceil(-b.min.y));
  const int width = maxx - minx, height = maxy - miny;
  out << "<?xml version=\"1.0\" standalone=\"no\"?>\n"
      << "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" \"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n"
      << "<svg width=\"" << width << "mm\" height=\"" << height << "mm\" viewBox=\"" << minx << " " << miny << " "
      << width << " " << height << "\" xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\">\n"
      << "<title>OpenSCAD Model</title>\n";
  out << "<path d=\"\n";
  for (const geometry::Outline2d& o : polygon.outlines) {
    if (o.vertices.empty()) continue;
    out << "M " << NumberText(o.vertices[0].x) << "," << NumberText(-o.vertices[0].y);
    for (size_t i = 1; i < o.vertices.size(); ++i) {
      out << " L " << NumberText(o.vertices[i].x) << "," << NumberText(-o.vertices[i].y);
      if (i % 6 == 5) out << "\n";
    }
    out << " z\n";
  }
  out << "\" stroke=\"black\" fill=\"lightgray\" stroke-width=\"0.5\"/>\n";
  out << "</svg>\n";
}

void write_dxf(const geometry::Polygon2d& polygon, std::ostream& out) {
  out << "  0\nSECTION\n  2\nBLOCKS\n  0\nENDSEC\n  0\nSECTION\n  2\nENTITIES\n";
  for (const geometry::Outline2d& o : polygon.outlines)
    for (size_t i = 0; i < o.vertices.size(); ++i) {
      const Vec2 &p1 = o.vertices[i], &p2 = o.vertices[(i + 1) % o.vertices.size()];
      out << "  0\nLINE\n  8\n0\n 10\n" << NumberText(p1.x) << "\n 20\n" << NumberText(p1.y) << "\n 11\n"
          << NumberText(p2.x) << "\n 21\n" << NumberText(p2.y) << "\n";
    }
  out << "  0\nENDSEC\n";
  out << "  0\nSECTION\n  2\nOBJECTS\n  0\nDICTIONARY\n  0\nENDSEC\n";
  out << "  0\nEOF\n";
}

void write_polygon(const geometry::Polygon2d& polygon, Format format, std::ostream& out) {
  if (format == Format::kSvg) return write_svg(polygon, out);
  if (format == Format::kDxf) return write_dxf(polygon, out);
  throw std::invalid_argument("write_polygon: " + std::string(format_name(format)) + " is a 3D format");
}

}  // namespace csgeval::io
