// OFF (export_off.cc: "OFF nv nf 0", a vertex per line with a trailing blank, "3 a b c"), OBJ
// (1-based "v"/"f" lines) and AMF (export_amf.cc: one object, CRLF line ends, millimetres).
#include "engine/io/number_text.hpp"
#include "engine/io/write_mesh.hpp"
#include "base/version.hpp"

namespace csgeval::io {

namespace {

// OpenSCAD's default face color of a rendered (CGAL) object, #f9d72c.
constexpr std::array<float, 4> kDefaultColor{0xf9 / 255.0f, 0xd7 / 255.0f, 0x2c / 255.0f, 1.0f};

const std::array<float, 4>& color_of(const FaceColors& colors, size_t t) {
  return t < colors.size() && colors[t] ? *colors[t] : kDefaultColor;
}

}  // namespace

void write_off(const TriangleMesh& mesh, std::ostream& out, const FaceColors* colors) {
  out << "OFF " << mesh.vertices.size() << ' ' << mesh.triangles.size() << " 0\n";
  for (const Vec3& v : mesh.vertices) out << NumberText(v.x) << ' ' << NumberText(v.y) << ' ' << NumberText(v.z) << " \n";
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Triangle& t = mesh.triangles[i];
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2];
    if (colors)
      for (float c : color_of(*colors, i)) out << ' ' << NumberText(c);
    out << "\n";
  }
}

void write_obj(const TriangleMesh& mesh, std::ostream& out) {
  out << "# " << version_string() << "\n";
  for (const Vec3& v : mesh.vertices) out << "v " << NumberText(v.x) << ' ' << NumberText(v.y) << ' ' << NumberText(v.z) << "\n";
  for (const Triangle& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << "\n";
}

void write_amf(const TriangleMesh& mesh, std::ostream& out, const FaceColors* colors) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n"
      << "<amf unit=\"millimeter\">\r\n"
      << " <metadata type=\"producer\">" << version_string() << "</metadata>\r\n";
  if (!mesh.empty()) {
    out << " <object id=\"0\">\r\n  <mesh>\r\n   <vertices>\r\n";
    for (const Vec3& v : mesh.vertices)
      out << "    <vertex><coordinates>\r\n"
          << "     <x>" << NumberText(v.x) << "</x>\r\n"
          << "     <y>" << NumberText(v.y) << "</y>\r\n"
          << "     <z>" << NumberText(v.z) << "</z>\r\n"
          << "    </coordinates></vertex>\r\n";
    out << "   </vertices>\r\n   <volume>\r\n";
    for (size_t i = 0; i < mesh.triangles.size(); ++i) {
      const Triangle& t = mesh.triangles[i];
      out << "    <triangle>\r\n"
          << "     <v1>" << t[0] << "</v1>\r\n"
          << "     <v2>" << t[1] << "</v2>\r\n"
          << "     <v3>" << t[2] << "</v3>\r\n";
      if (colors) {
        const auto& c = color_of(*colors, i);
        out << "     <color><r>" << NumberText(c[0]) << "</r><g>" << NumberText(c[1]) << "</g><b>" << NumberText(c[2])
            << "</b><a>" << NumberText(c[3]) << "</a></color>\r\n";
      }
      out << "    </triangle>\r\n";
    }
    out << "   </volume>\r\n  </mesh>\r\n </object>\r\n";
  }
  out << "</amf>\r\n";
}

void write_mesh(const TriangleMesh& mesh, Format format, std::ostream& out, const FaceColors* colors) {
  switch (format) {
    case Format::kAsciiStl: return write_ascii_stl(mesh, out);
    case Format::kBinaryStl: return write_binary_stl(mesh, out);
    case Format::kOff: return write_off(mesh, out, colors);
    case Format::kObj: return write_obj(mesh, out);
    case Format::kAmf: return write_amf(mesh, out, colors);
    case Format::kThreeMf: return write_3mf(mesh, out);
    case Format::kSvg:
    case Format::kDxf: break;
  }
  throw std::invalid_argument("write_mesh: " + std::string(format_name(format)) + " is a 2D format");
}

}  // namespace csgeval::io
