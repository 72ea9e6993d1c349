// SVG as OpenSCAD 2021.01 (import_svg.cc over its libsvg): shapes become outlines (circles and
// ellipses 40 points, Bezier curves 20 per segment, arcs 4 + 10 per 180 degrees), open paths,
// lines and polylines are stroked (Clipper offset, stroke-width, default 1), element transforms
// apply innermost first, the page maps user units to mm (width/height units, viewBox,
// preserveAspectRatio; 25.4/dpi mm per unitless number), y flips, and all shapes are unioned.
// Not read: CSS stylesheets, <use>, <text>, fill-rule (every shape is even-odd, as OpenSCAD).
#include <clipper.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/imports.hpp"
#include "engine/geometry/operations.hpp"

namespace csgeval::geometry {
namespace {

using Path = std::vector<Eigen::Vector2d>;
using Attrs = std::map<std::string, std::string>;

double parse_number(const std::string& s) {
  // libsvg's parse_double: the leading number, 0 when there is none.
  return std::strtod(s.c_str(), nullptr);
}

// Numbers in an attribute such as points or a transform's arguments.
std::vector<double> numbers(const std::string& s) {
  std::vector<double> out;
  const char* p = s.c_str();
  while (*p) {
    char* end;
    const double d = std::strtod(p, &end);
    if (end == p) {
      ++p;
      continue;
    }
    out.push_back(d);
    p = end;
  }
  return out;
}

// transform="..." as a list of 3x3 matrices, applied last to first.
std::vector<Eigen::Matrix3d> transforms(const std::string& t) {
  std::vector<Eigen::Matrix3d> out;
  size_t pos = 0;
  while (true) {
    const size_t open = t.find('(', pos);
    if (open == std::string::npos) break;
    const size_t close = t.find(')', open);
    if (close == std::string::npos) break;
    std::string name = t.substr(pos, open - pos);
    name.erase(0, name.find_first_not_of(" ,\t\n"));
    name.erase(name.find_last_not_of(" \t\n") + 1);
    const std::vector<double> a = numbers(t.substr(open + 1, close - open - 1));
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    auto translate = [](double x, double y) {
      Eigen::Matrix3d r;
      r << 1, 0, x, 0, 1, y, 0, 0, 1;
      return r;
    };
    if (name == "matrix" && a.size() == 6) {
      m << a[0], a[2], a[4], a[1], a[3], a[5], 0, 0, 1;
      out.push_back(m);
    } else if (name == "translate" && (a.size() == 1 || a.size() == 2)) {
      out.push_back(translate(a[0], a.size() > 1 ? a[1] : 0));
    } else if (name == "scale" && (a.size() == 1 || a.size() == 2)) {
      m << a[0], 0, 0, 0, a.size() > 1 ? a[1] : a[0], 0, 0, 0, 1;
      out.push_back(m);
    } else if (name == "rotate" && (a.size() == 1 || a.size() == 3)) {
      const double s = sin_degrees(a[0]), c = cos_degrees(a[0]);
      m << c, -s, 0, s, c, 0, 0, 0, 1;
      if (a.size() == 3) {
        out.push_back(translate(a[1], a[2]));
        out.push_back(m);
        out.push_back(translate(-a[1], -a[2]));
      } else {
        out.push_back(m);
      }
    } else if (name == "skewX" && a.size() == 1) {
      m << 1, std::tan(a[0] * M_PI / 180), 0, 0, 1, 0, 0, 0, 1;
      out.push_back(m);
    } else if (name == "skewY" && a.size() == 1) {
      m << 1, 0, 0, std::tan(a[0] * M_PI / 180), 1, 0, 0, 0, 1;
      out.push_back(m);
    }
    pos = close + 1;
  }
  return out;
}

double vector_angle(double ux, double uy, double vx, double vy) {
  auto atan2_degrees = [](double y, double x) {
    const double degs = std::atan2(y, x) * 57.2957795130823208767;
    const double whole = std::round(degs);
    return std::fabs(degs - whole) < 3.0E-14 ? whole : degs;
  };
  double angle = atan2_degrees(vy, vx) - atan2_degrees(uy, ux);
  return angle < 0 ? angle + 360 : angle;
}

// SVG implementation notes F.6.5, with libsvg's step count.
void arc_to(Path& path, double x1, double y1, double rx, double ry, double x2, double y2, double angle, bool large, bool sweep) {
  const double cos_rad = cos_degrees(angle), sin_rad = sin_degrees(angle);
  const double dx = (x1 - x2) / 2, dy = (y1 - y2) / 2;
  const double x1_ = cos_rad * dx + sin_rad * dy, y1_ = -sin_rad * dx + cos_rad * dy;
  const double d = (x1_ * x1_) / (rx * rx) + (y1_ * y1_) / (ry * ry);
  if (d > 1) rx = std::fabs(std::sqrt(d) * rx), ry = std::fabs(std::sqrt(d) * ry);
  double t1 = rx * rx * ry * ry - rx * rx * y1_ * y1_ - ry * ry * x1_ * x1_;
  const double t2 = rx * rx * y1_ * y1_ + ry * ry * x1_ * x1_;
  if (t1 < 0) t1 = 0;
  double t3 = std::sqrt(t1 / t2);
  if (large == sweep) t3 = -t3;
  const double cx_ = t3 * rx * y1_ / ry, cy_ = t3 * -ry * x1_ / rx;
  const double cx = cos_rad * cx_ - sin_rad * cy_ + (x1 + x2) / 2.0;
  const double cy = sin_rad * cx_ + cos_rad * cy_ + (y1 + y2) / 2.0;
  const double ux = (x1_ - cx_) / rx, uy = (y1_ - cy_) / ry, vx = (-x1_ - cx_) / rx, vy = (-y1_ - cy_) / ry;
  const double theta = vector_angle(1, 0, ux, uy);
  double delta = vector_angle(ux, uy, vx, vy);
  if (!sweep) delta -= 360;
  const int steps = int(std::fabs(delta) * 10.0 / 180 + 4);
  for (int a = 0; a <= steps; ++a) {
    const double phi = theta + delta * a / steps;
    const double xx = cos_rad * cos_degrees(phi) * rx - sin_rad * sin_degrees(phi) * ry;
    const double yy = sin_rad * cos_degrees(phi) * rx + cos_rad * sin_degrees(phi) * ry;
    path.push_back({xx + cx, yy + cy});
  }
}

double t_pow(double a, int e) { return std::pow(1 - a, e); }

void quad_to(Path& path, double x, double y, double cx1, double cy1, double x2, double y2) {
  for (unsigned long idx = 1; idx <= 20; ++idx) {
    const double a = idx * (1.0 / 20.0);
    path.push_back({x * t_pow(a, 2) + cx1 * 2 * t_pow(a, 1) * a + x2 * a * a,
                    y * t_pow(a, 2) + cy1 * 2 * t_pow(a, 1) * a + y2 * a * a});
  }
}

void cubic_to(Path& path, double x, double y, double cx1, double cy1, double cx2, double cy2, double x2, double y2) {
  for (unsigned long idx = 1; idx <= 20; ++idx) {
    const double a = idx * (1.0 / 20.0);
    path.push_back({x * t_pow(a, 3) + cx1 * 3 * t_pow(a, 2) * a + cx2 * 3 * t_pow(a, 1) * a * a + x2 * a * a * a,
                    y * t_pow(a, 3) + cy1 * 3 * t_pow(a, 2) * a + cy2 * 3 * t_pow(a, 1) * a * a + y2 * a * a * a});
  }
}

bool is_open(const Path& p) { return p.size() < 2 || (p.front() - p.back()).norm() > 0.1; }

struct StrokeStyle {
  double width = 1;
  ClipperLib::JoinType join = ClipperLib::jtMiter;
  ClipperLib::EndType cap = ClipperLib::etOpenSquare;  // libsvg's default (SVG's would be butt)
};

// An open path stroked as libsvg does: Clipper offset at 10^4 fixed point.
void stroke(std::vector<Path>& out, const Path& path, const StrokeStyle& style) {
  ClipperLib::Path line;
  for (const auto& v : path) line.emplace_back(ClipperLib::cInt(v.x() * 10000), ClipperLib::cInt(v.y() * 10000));
  ClipperLib::ClipperOffset co;
  co.AddPath(line, style.join, style.cap);
  ClipperLib::Paths result;
  co.Execute(result, style.width * 5000.0);
  for (const auto& p : result) {
    out.emplace_back();
    for (const auto& q : p) out.back().push_back({q.X / 10000.0, q.Y / 10000.0});
    out.back().push_back({p[0].X / 10000.0, p[0].Y / 10000.0});
  }
}

// The path data mini-language (M L H V C S Q T A Z, relative forms), one outline per subpath.
std::vector<Path> parse_path(const std::string& d, const StrokeStyle& style) {
  std::vector<Path> out(1);
  const char* p = d.c_str();
  char cmd = ' ';
  double x = 0, y = 0, cx1 = 0, cy1 = 0, cx2 = 0, cy2 = 0;
  bool last_cubic = false, last_quad = false, closed = false;
  std::vector<double> args;
  auto need = [](char c) {
    switch (std::tolower(c)) {
      case 'm': case 'l': case 't': return 2;
      case 'h': case 'v': return 1;
      case 'c': return 6;
      case 's': case 'q': return 4;
      case 'a': return 7;
      default: return 0;
    }
  };
  auto finish_open = [&]() {
    if (!out.back().empty() && is_open(out.back())) {
      Path open = out.back();
      out.pop_back();
      stroke(out, open, style);
      out.emplace_back();
    } else if (!out.back().empty()) {
      out.emplace_back();
    }
  };
  auto run = [&]() {
    const bool rel = std::islower(cmd);
    const double* a = args.data();
    switch (std::tolower(cmd)) {
      case 'm':
        finish_open();
        x = rel ? x + a[0] : a[0], y = rel ? y + a[1] : a[1];
        out.back().push_back({x, y});
        cmd = rel ? 'l' : 'L';
        last_cubic = last_quad = false;
        break;
      case 'l':
        x = rel ? x + a[0] : a[0], y = rel ? y + a[1] : a[1];
        out.back().push_back({x, y});
        last_cubic = last_quad = false;
        break;
      case 'h':
        x = rel ? x + a[0] : a[0];
        out.back().push_back({x, y});
        last_cubic = last_quad = false;
        break;
      case 'v':
        y = rel ? y + a[0] : a[0];
        out.back().push_back({x, y});
        last_cubic = last_quad = false;
        break;
      case 'c':
      case 's': {
        // S: the first control point mirrors the previous cubic's second one.
        const bool smooth = std::tolower(cmd) == 's';
        if (!smooth) cx1 = rel ? x + a[0] : a[0], cy1 = rel ? y + a[1] : a[1];
        else if (last_cubic) cx1 = 2 * x - cx2, cy1 = 2 * y - cy2;
        else cx1 = x, cy1 = y;
        const double* b = smooth ? a : a + 2;
        cx2 = rel ? x + b[0] : b[0], cy2 = rel ? y + b[1] : b[1];
        const double xx = rel ? x + b[2] : b[2], yy = rel ? y + b[3] : b[3];
        cubic_to(out.back(), x, y, cx1, cy1, cx2, cy2, xx, yy);
        x = xx, y = yy, last_cubic = true, last_quad = false;
        break;
      }
      case 'q': {
        cx1 = rel ? x + a[0] : a[0], cy1 = rel ? y + a[1] : a[1];
        const double xx = rel ? x + a[2] : a[2], yy = rel ? y + a[3] : a[3];
        quad_to(out.back(), x, y, cx1, cy1, xx, yy);
        x = xx, y = yy, last_cubic = false, last_quad = true;
        break;
      }
      case 't': {
        if (last_quad) cx1 = 2 * x - cx1, cy1 = 2 * y - cy1;
        else cx1 = x, cy1 = y;
        const double xx = rel ? x + a[0] : a[0], yy = rel ? y + a[1] : a[1];
        quad_to(out.back(), x, y, cx1, cy1, xx, yy);
        x = xx, y = yy, last_cubic = false, last_quad = true;
        break;
      }
      case 'a': {
        const double xx = rel ? x + a[5] : a[5], yy = rel ? y + a[6] : a[6];
        arc_to(out.back(), x, y, std::fabs(a[0]), std::fabs(a[1]), xx, yy, a[2], a[3] > 0.5, a[4] > 0.5);
        x = xx, y = yy, last_cubic = last_quad = false;
        break;
      }
    }
    args.clear();
  };
  while (*p) {
    if (std::isspace(static_cast<unsigned char>(*p)) || *p == ',') {
      ++p;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(*p)) && *p != 'e' && *p != 'E') {
      cmd = *p++;
      args.clear();
      if (cmd == 'z' || cmd == 'Z') {
        if (!out.back().empty()) {
          const Eigen::Vector2d first = out.back()[0];
          out.back().push_back(first);
          x = first.x(), y = first.y();
        }
        out.emplace_back();
        closed = true;
        last_cubic = last_quad = false;
      }
      continue;
    }
    char* end;
    const double v = std::strtod(p, &end);
    if (end == p) {
      ++p;
      continue;
    }
    p = end;
    args.push_back(v);
    if (need(cmd) > 0 && int(args.size()) == need(cmd)) run();
  }
  while (!out.empty() && out.back().empty()) out.pop_back();
  if (!closed && !out.empty() && is_open(out.back())) {
    const Path open = out.back();
    out.pop_back();
    stroke(out, open, style);
  }
  return out;
}

void ellipse(Path& path, double x, double y, double rx, double ry) {
  for (unsigned long idx = 1; idx <= 40; ++idx) {
    const double a = idx * 360.0 / 40;
    path.push_back({rx * sin_degrees(a) + x, ry * cos_degrees(a) + y});
  }
}

std::string g6(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);  // boost::format's default precision
  return buf;
}

struct Element {
  std::string name;
  Attrs attrs;
};

Attrs parse_attrs(const std::string& s) {
  Attrs a;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const size_t k = i;
    while (i < s.size() && s[i] != '=' && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::string key = s.substr(k, i - k);
    while (i < s.size() && s[i] != '=') ++i;
    if (i >= s.size()) break;
    ++i;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i >= s.size()) break;
    const char q = s[i];
    if (q != '"' && q != '\'') break;
    const size_t end = s.find(q, i + 1);
    if (end == std::string::npos) break;
    a[key] = s.substr(i + 1, end - i - 1);
    i = end + 1;
  }
  // style="stroke-width: 2" gives the stroke width too.
  if (a.count("style")) {
    const std::string& st = a["style"];
    const size_t sw = st.find("stroke-width");
    if (sw != std::string::npos && !a.count("stroke-width")) {
      const size_t colon = st.find(':', sw);
      if (colon != std::string::npos) a["stroke-width"] = st.substr(colon + 1, st.find(';', colon) - colon - 1);
    }
  }
  return a;
}

struct Length {
  double number = 0;
  std::string unit = "?";  // "?" = not given
};
Length parse_length(const std::string& s) {
  Length l;
  if (s.empty()) return l;
  char* end;
  l.number = std::strtod(s.c_str(), &end);
  if (end == s.c_str()) return l;
  std::string u(end);
  u.erase(0, u.find_first_not_of(" "));
  l.unit = u;
  return l;
}

double to_mm(const Length& l, double viewbox, bool viewbox_valid, double dpi) {
  if (l.unit == "") return 25.4 * l.number / dpi;
  if (l.unit == "px") return 25.4 * l.number / 96.0;
  if (l.unit == "pt") return 25.4 * l.number / 72.0;
  if (l.unit == "pc") return 25.4 * l.number / 6.0;
  if (l.unit == "in") return 25.4 * l.number;
  if (l.unit == "cm") return 10 * l.number;
  if (l.unit == "mm") return l.number;
  if (l.unit == "?") return viewbox_valid ? 25.4 * viewbox / dpi : 0.0;
  return viewbox_valid ? viewbox : 0.0;  // em, ex, %
}

}  // namespace

Polygon2d import_svg(const std::filesystem::path& file, double dpi, bool center, const Resolution&) {
  std::ifstream f(file, std::ios::binary);
  if (!f.good()) throw MissingFile("Can't open import file '" + file.string() + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string xml = ss.str();
  if (xml.find("<svg") == std::string::npos) throw ImportFailure("not an SVG file (no <svg> element)");

  std::vector<Element> stack;
  std::vector<std::vector<Path>> shapes;  // per shape, in page (user) coordinates after transforms
  double width_mm = 0, height_mm = 0;
  Eigen::Vector2d scale(1, 1), align(0, 0), viewbox(0, 0);
  bool page_seen = false;
  for (size_t pos = xml.find('<'); pos != std::string::npos; pos = xml.find('<', pos + 1)) {
    if (xml.compare(pos, 4, "<!--") == 0) {
      pos = xml.find("-->", pos);
      if (pos == std::string::npos) break;
      continue;
    }
    if (xml[pos + 1] == '?' || xml[pos + 1] == '!') continue;
    const size_t end = xml.find('>', pos);
    if (end == std::string::npos) break;
    if (xml[pos + 1] == '/') {
      if (!stack.empty()) stack.pop_back();
      continue;
    }
    const bool self_closing = xml[end - 1] == '/';
    const std::string body = xml.substr(pos + 1, end - pos - 1 - (self_closing ? 1 : 0));
    const size_t name_end = body.find_first_of(" \t\r\n");
    std::string name = body.substr(0, name_end);
    if (const size_t colon = name.find(':'); colon != std::string::npos) name = name.substr(colon + 1);
    Element e{name, parse_attrs(name_end == std::string::npos ? "" : body.substr(name_end))};
    if (name == "svg" && !page_seen) {
      page_seen = true;
      const std::vector<double> vb = numbers(e.attrs["viewBox"]);
      const bool vb_valid = vb.size() == 4 && vb[2] > 0 && vb[3] > 0;
      width_mm = to_mm(parse_length(e.attrs["width"]), vb_valid ? vb[2] : 0, vb_valid, dpi);
      height_mm = to_mm(parse_length(e.attrs["height"]), vb_valid ? vb[3] : 0, vb_valid, dpi);
      if (vb_valid) {
        viewbox = {vb[0], vb[1]};
        scale = {width_mm / vb[2], height_mm / vb[3]};
        const std::string par = e.attrs["preserveAspectRatio"];
        if (par.find("none") == std::string::npos) {
          const bool slice = par.find("slice") != std::string::npos;
          const double s = slice ? std::max(scale.x(), scale.y()) : std::min(scale.x(), scale.y());
          scale = {s, s};
          auto al = [&](const char* min, const char* max, double page, double vbsize) {
            if (par.find(min) != std::string::npos) return 0.0;
            if (par.find(max) != std::string::npos) return page - s * vbsize;
            return page / 2.0 - s * vbsize / 2.0;  // Mid, the default
          };
          align = {al("xMin", "xMax", width_mm, vb[2]), al("YMin", "YMax", height_mm, vb[3])};
        }
      }
    }
    stack.push_back(e);
    std::vector<Path> paths;
    StrokeStyle style;
    {
      const double w = parse_number(e.attrs["stroke-width"]);
      style.width = w < 0.01 ? 1.0 : w;
      const std::string cap = e.attrs["stroke-linecap"], join = e.attrs["stroke-linejoin"];
      if (cap == "butt") style.cap = ClipperLib::etOpenButt;
      else if (cap == "round") style.cap = ClipperLib::etOpenRound;
      if (join == "bevel") style.join = ClipperLib::jtSquare;
      else if (join == "round") style.join = ClipperLib::jtRound;
    }
    if (name == "path") {
      paths = parse_path(e.attrs["d"], style);
    } else if (name == "rect") {
      const double x = parse_number(e.attrs["x"]), y = parse_number(e.attrs["y"]);
      const double w = parse_number(e.attrs["width"]), h = parse_number(e.attrs["height"]);
      double rx = parse_number(e.attrs["rx"]), ry = parse_number(e.attrs["ry"]);
      const bool has_rx = !(std::fabs(rx) < 1e-8), has_ry = !(std::fabs(ry) < 1e-8);
      if (has_rx || has_ry) {
        if (!has_rx) rx = ry;
        else if (!has_ry) ry = rx;
        rx = std::min(rx, w / 2), ry = std::min(ry, h / 2);
        const std::string d = "M " + g6(x + rx) + "," + g6(y) + " H " + g6(x + w - rx) + " A " + g6(rx) + "," + g6(ry) +
                              " 0 0,1 " + g6(x + w) + "," + g6(y + ry) + " V " + g6(y + h - ry) + " A " + g6(rx) + "," +
                              g6(ry) + " 0 0,1 " + g6(x + w - rx) + "," + g6(y + h) + " H " + g6(x + rx) + " A " + g6(rx) +
                              "," + g6(ry) + " 0 0,1 " + g6(x) + "," + g6(y + h - ry) + " V " + g6(y + ry) + " A " + g6(rx) +
                              "," + g6(ry) + " 0 0,1 " + g6(x + rx) + "," + g6(y) + " z";
        paths = parse_path(d, style);
      } else {
        paths.push_back({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}, {x, y}});
      }
    } else if (name == "circle") {
      paths.emplace_back();
      const double r = parse_number(e.attrs["r"]);
      ellipse(paths.back(), parse_number(e.attrs["cx"]), parse_number(e.attrs["cy"]), r, r);
    } else if (name == "ellipse") {
      paths.emplace_back();
      ellipse(paths.back(), parse_number(e.attrs["cx"]), parse_number(e.attrs["cy"]), parse_number(e.attrs["rx"]),
              parse_number(e.attrs["ry"]));
    } else if (name == "polygon" || name == "polyline") {
      const std::vector<double> v = numbers(e.attrs["points"]);
      Path path;
      for (size_t i = 0; i + 1 < v.size(); i += 2) path.push_back({v[i], v[i + 1]});
      if (name == "polygon") {
        if (!path.empty()) path.push_back(path[0]);
        paths.push_back(path);
      } else {
        stroke(paths, path, style);
      }
    } else if (name == "line") {
      stroke(paths, {{parse_number(e.attrs["x1"]), parse_number(e.attrs["y1"])}, {parse_number(e.attrs["x2"]), parse_number(e.attrs["y2"])}},
             style);
    }
    if (!paths.empty()) {
      // Transforms of this element and its ancestors (not the page), innermost first.
      std::vector<Eigen::Matrix3d> ms;
      for (size_t i = stack.size(); i-- > 1;) {
        const auto t = transforms(stack[i].attrs["transform"]);
        for (size_t k = t.size(); k-- > 0;) ms.push_back(t[k]);
      }
      for (Path& path : paths)
        for (Eigen::Vector2d& v : path) {
          Eigen::Vector3d r(v.x(), v.y(), 1);
          for (const auto& m : ms) r = m * r;
          v = {r.x(), r.y()};
        }
      shapes.push_back(std::move(paths));
    }
    if (self_closing) stack.pop_back();
  }
  // Page placement: scale, y flipped, origin at the bottom left (or the bounding box's center).
  Eigen::AlignedBox2d bbox;
  for (const auto& s : shapes)
    for (const auto& p : s)
      for (const auto& v : p) bbox.extend(Eigen::Vector2d(scale.x() * v.x(), scale.y() * v.y()));
  const double cx = center ? bbox.center().x() : -align.x();
  const double cy = center ? bbox.center().y() : height_mm - align.y();
  std::vector<Polygon2d> polys;
  for (const auto& s : shapes) {
    Polygon2d poly;
    for (const auto& p : s) {
      Outline2d o;
      for (const auto& v : p) o.vertices.push_back({scale.x() * (-viewbox.x() + v.x()) - cx, scale.y() * (-viewbox.y() - v.y()) + cy});
      poly.outlines.push_back(std::move(o));
    }
    polys.push_back(std::move(poly));
  }
  std::vector<const Polygon2d*> ptrs;
  for (const auto& p : polys) ptrs.push_back(&p);
  return clip(ptrs, ClipOp::kUnion);
}

}  // namespace csgeval::geometry
