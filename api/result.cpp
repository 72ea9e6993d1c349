// Result's accessors and writers: the engine's writers (engine/io) over the public data.
#include <sstream>

#include "api/result_data.hpp"
#include "engine/io/exportable.hpp"
#include "engine/io/output_file.hpp"
#include "engine/io/representable.hpp"
#include "engine/io/write_mesh.hpp"
#include "engine/io/write_polygon.hpp"

namespace csgeval {

namespace {

io::Format format_of(std::string_view name, const std::filesystem::path& file) {
  const std::optional<io::Format> f = name.empty() ? io::format_from_path(file) : io::format_from_name(name);
  if (!f)
    throw Error(name.empty() ? "'" + file.string() + "': unknown output format (use stl, binstl, off, obj, amf, 3mf, svg, dxf)"
                             : "unknown output format '" + std::string(name) + "' (stl, binstl, off, obj, amf, 3mf, svg, dxf)");
  return *f;
}

geometry::Dimension engine_dimension(Dimension d) {
  return d == Dimension::k3 ? geometry::Dimension::k3 : d == Dimension::k2 ? geometry::Dimension::k2
                                                                             : geometry::Dimension::kNone;
}

void encode_to(const Result::Data& d, io::Format format, std::ostream& out) {
  const bool empty = d.dimension == Dimension::k3 ? d.mesh.empty() : d.polygons.empty();
  io::check_exportable(engine_dimension(d.dimension), empty, format, d.name);
  if (d.dimension == Dimension::k2) return io::write_polygon(api::to_engine(d.polygons), format, out);
  const TriangleMesh mesh = io::make_representable(api::to_engine(d.mesh), io::precision_of(format));
  // Colors only where the format keeps the mesh as it is (double precision: the same triangles).
  io::FaceColors colors;
  for (const Source& s : d.sources) colors.push_back(s.color);
  const bool with_colors = !d.sources.empty() && io::precision_of(format) == io::Precision::kDouble;
  io::write_mesh(mesh, format, out, with_colors ? &colors : nullptr);
}

}  // namespace

Result::Result(std::shared_ptr<const Data> data) : data_(std::move(data)) {}

Dimension Result::dimension() const { return data_->dimension; }
const Mesh& Result::mesh() const { return data_->mesh; }
const Polygons& Result::polygons() const { return data_->polygons; }
const std::vector<Warning>& Result::warnings() const { return data_->warnings; }
const std::vector<Source>& Result::sources() const { return data_->sources; }
const Stats& Result::stats() const { return data_->stats; }

void Result::write(const std::filesystem::path& file, std::string_view format) const {
  api::as_api_errors([&] {
    const io::Format f = format_of(format, file);
    io::OutputFile out(file.string());
    out.commit([&](std::ostream& s) { encode_to(*data_, f, s); });
  });
}

std::string Result::encode(std::string_view format) const {
  std::ostringstream s;
  api::as_api_errors([&] { encode_to(*data_, format_of(format, {}), s); });
  return s.str();
}

}  // namespace csgeval
