// dxf_dim() and dxf_cross() (dxfdim.cc): a dimension's value, and the crossing of the first two
// single segments, read from a DXF file with the engine's DXF reader (OpenSCAD's DxfData with
// $fn = 36).
#include <cmath>
#include <filesystem>
#include <string>

#include "engine/geometry/degree_trig.hpp"
#include "engine/geometry/imports.hpp"
#include "base/diagnostics.hpp"
#include "scad/builtin_functions.hpp"
#include "scad/file_reference.hpp"

namespace csgeval::scad {

namespace {

namespace g = csgeval::geometry;
namespace fs = std::filesystem;

struct DxfArguments {
  std::string raw_file, file, layer, name;
  double origin_x = 0, origin_y = 0, scale = 1;
};

// The named arguments, each evaluated in turn; `name_allowed` for dxf_dim's name.
DxfArguments read_arguments(Interpreter& in, Context* call, const char* function, bool name_allowed) {
  DxfArguments a;
  for (std::size_t i = 0; i < in.argument_count(call); ++i) {
    const std::string n = in.argument_name(call, i) == kNoSymbol ? "" : in.symbols().name(in.argument_name(call, i));
    const Value v = in.argument(call, i);
    if (n == "file") {
      a.raw_file = v.to_string();
      a.file = name_allowed ? lookup_file(in, a.raw_file, in.folder(call)) : (fs::path(in.session.main_folder) / a.raw_file).string();
      if (!name_allowed && fs::path(a.raw_file).is_absolute()) a.file = a.raw_file;
    } else if (n == "layer") {
      a.layer = v.to_string();
    } else if (n == "origin") {
      bool ok = v.get_vec2(a.origin_x, a.origin_y);
      ok &= std::isfinite(a.origin_x) && std::isfinite(a.origin_y);
      if (!ok)
        in.warn(call->location, in.builtin_root.get(),
                std::string(function) + "(..., origin=" + v.to_echo_string() + ") could not be converted");
    } else if (n == "scale") {
      v.get_number(a.scale);
    } else if (n == "name" && name_allowed) {
      a.name = v.to_string();
    } else {
      in.warn(call->location, in.builtin_root.get(), std::string(function) + "(..., " + n + "=...) is not supported");
    }
  }
  return a;
}

// DxfData(36, 0, 0, file, layer, origin, scale), its own warnings shown as OpenSCAD's.
g::DxfData read(Interpreter& in, const DxfArguments& a) {
  g::DxfOptions options;
  options.layer = a.layer;
  options.origin_x = a.origin_x, options.origin_y = a.origin_y, options.scale = a.scale;
  options.res = g::Resolution{36, 0, 0};
  Warnings warnings;
  g::DxfData dxf = g::read_dxf(a.file, options, warnings);
  for (const std::string& w : warnings.messages())
    in.warn(Location{}, nullptr, w.rfind("WARNING: ", 0) == 0 ? w.substr(9) : w);
  return dxf;
}

Value dxf_dim(Interpreter& in, Context* call) {
  ++in.impure_events;
  const DxfArguments a = read_arguments(in, call, "dxf_dim", true);
  std::error_code ec;
  if (!fs::exists(a.file, ec)) {
    in.warn(call->location, in.builtin_root.get(), "Can't open DXF file '" + a.raw_file + "'!");
    return Value();
  }
  in.session.depend(a.file);
  for (const g::DxfData::Dimension& d : read(in, a).dimensions) {
    if (!a.name.empty() && d.name != a.name) continue;
    const auto& c = d.coords;
    switch (d.type & 7) {
      case 0: {  // rotated, horizontal or vertical
        const double x = c[4][0] - c[3][0], y = c[4][1] - c[3][1];
        return std::fabs(x * g::cos_degrees(d.angle) + y * g::sin_degrees(d.angle));
      }
      case 1: {  // aligned
        const double x = c[4][0] - c[3][0], y = c[4][1] - c[3][1];
        return std::sqrt(x * x + y * y);
      }
      case 2: {  // angular
        const double a1 = g::atan2_degrees(c[0][0] - c[5][0], c[0][1] - c[5][1]);
        const double a2 = g::atan2_degrees(c[4][0] - c[3][0], c[4][1] - c[3][1]);
        return std::fabs(a1 - a2);
      }
      case 3:
      case 4: {  // diameter or radius
        const double x = c[5][0] - c[0][0], y = c[5][1] - c[0][1];
        return std::sqrt(x * x + y * y);
      }
      case 6: return (d.type & 64) ? c[3][0] : c[3][1];  // ordinate
      default: break;
    }
    in.warn(call->location, in.builtin_root.get(),
            "Dimension '" + a.name + "' in '" + a.raw_file + "', layer '" + a.layer + "' has unsupported type!");
    return Value();
  }
  in.warn(call->location, in.builtin_root.get(),
          "Can't find dimension '" + a.name + "' in '" + a.raw_file + "', layer '" + a.layer + "'!");
  return Value();
}

Value dxf_cross(Interpreter& in, Context* call) {
  ++in.impure_events;
  const DxfArguments a = read_arguments(in, call, "dxf_cross", false);
  std::error_code ec;
  if (!fs::exists(a.file, ec)) {
    in.warn(call->location, in.builtin_root.get(), "Can't open DXF file '" + a.raw_file + "'!");
    return Value();
  }
  in.session.depend(a.file);
  const g::DxfData dxf = read(in, a);
  double c[4][2];
  std::size_t j = 0;
  for (const g::DxfData::Path& p : dxf.paths) {
    if (p.indices.size() != 2) continue;
    for (int end = 0; end < 2; ++end, ++j) c[j][0] = dxf.points[p.indices[end]].x, c[j][1] = dxf.points[p.indices[end]].y;
    if (j < 4) continue;
    const double x1 = c[0][0], y1 = c[0][1], x2 = c[1][0], y2 = c[1][1];
    const double x3 = c[2][0], y3 = c[2][1], x4 = c[3][0], y4 = c[3][1];
    const double dem = (y4 - y3) * (x2 - x1) - (x4 - x3) * (y2 - y1);
    if (dem == 0) break;
    const double ua = ((x4 - x3) * (y1 - y3) - (y4 - y3) * (x1 - x3)) / dem;
    return std::vector<Value>{x1 + ua * (x2 - x1), y1 + ua * (y2 - y1)};
  }
  in.warn(call->location, in.builtin_root.get(), "Can't find cross in '" + a.raw_file + "', layer '" + a.layer + "'!");
  return Value();
}

}  // namespace

extern const FunctionEntry kDxfFunctions[] = {{"dxf_dim", dxf_dim}, {"dxf_cross", dxf_cross}, {nullptr, nullptr}};

}  // namespace csgeval::scad
