// csgeval._csgeval: the public API (include/csgeval/csgeval.hpp) for Python, through nanobind. A
// Result's vertices and triangles are NumPy views of its own arrays (no copy; they keep the
// Result alive); csgeval.Error carries the file, line and column. csgeval/__init__.py is the
// documented Python surface over this module.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/function.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstring>

#include "csgeval/csgeval.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace {

PyObject* g_error = nullptr;

template <class T, size_t K>
using Array = nb::ndarray<nb::numpy, T, nb::shape<-1, K>, nb::c_contig>;

// A view of `rows` (a vector of std::array<T, K>) owned by `owner`.
template <class T, size_t K>
Array<const T, K> view(const std::vector<std::array<T, K>>& rows, nb::handle owner) {
  static const T empty[K] = {};
  return Array<const T, K>(rows.empty() ? empty : rows.data()->data(), {rows.size(), K}, owner);
}

// An array that owns a copy of `rows` (a mesh the boolean made, held by a capsule).
template <class T, size_t K>
Array<T, K> owned(std::vector<std::array<T, K>> rows) {
  auto* held = new std::vector<std::array<T, K>>(std::move(rows));
  nb::capsule owner(held, [](void* p) noexcept { delete static_cast<std::vector<std::array<T, K>>*>(p); });
  static T empty[K] = {};
  return Array<T, K>(held->empty() ? empty : held->data()->data(), {held->size(), K}, owner);
}

template <class T, size_t K>
std::vector<std::array<T, K>> rows_of(const nb::ndarray<const T, nb::shape<-1, K>, nb::c_contig, nb::device::cpu>& a) {
  std::vector<std::array<T, K>> rows(a.shape(0));
  if (!rows.empty()) std::memcpy(rows.data(), a.data(), rows.size() * sizeof(rows[0]));
  return rows;
}

csgeval::Options options_of(bool snap_to_grid, unsigned threads, bool strict, bool range_check, bool provenance,
                            bool through_openscad, const std::string& openscad,
                            const std::map<std::string, std::string>& defines) {
  csgeval::Options o;
  o.frontend = through_openscad ? csgeval::Options::Frontend::kOpenscad : csgeval::Options::Frontend::kNative;
  o.snap_to_grid = snap_to_grid;
  o.threads = threads;
  o.strict = strict;
  o.range_check = range_check;
  o.provenance = provenance;
  o.openscad = openscad;
  o.defines = defines;
  return o;
}

nb::dict stats_dict(const csgeval::Stats& s) {
  nb::dict d;
  d["seconds"] = s.seconds;
  d["seconds_meshing"] = s.seconds_meshing;
  d["seconds_booleans"] = s.seconds_booleans;
  d["leaves"] = s.leaves;
  d["input_triangles"] = s.input_triangles;
  d["boolean_calls"] = s.boolean_calls;
  d["dropped_operands"] = s.dropped_operands;
  d["same_operands"] = s.same_operands;
  d["arrangement_faces"] = s.arrangement_faces;
  return d;
}

const char* kind_name(csgeval::Warning::Kind k) {
  switch (k) {
    case csgeval::Warning::Kind::kWarning: return "warning";
    case csgeval::Warning::Kind::kError: return "error";
    case csgeval::Warning::Kind::kDeprecated: return "deprecated";
    case csgeval::Warning::Kind::kEcho: return "echo";
  }
  return "warning";
}

csgeval::WindingFunction function_of(nb::handle op) {
  using F = csgeval::WindingFunction;
  if (nb::isinstance<nb::str>(op)) {
    const std::string name = nb::cast<std::string>(op);
    if (name == "union") return F::union_of();
    if (name == "intersection") return F::intersection_of();
    if (name == "difference") return F::difference_of();
    throw nb::value_error("op: 'union', 'intersection', 'difference', an int k (inside at least k), or a callable");
  }
  if (nb::isinstance<nb::int_>(op)) return F::at_least(nb::cast<uint32_t>(op));
  if (!PyCallable_Check(op.ptr())) throw nb::type_error("op must be a str, an int or a callable");
  // The predicate runs on the engine's threads: each call takes the GIL.
  nb::object callable = nb::borrow(op);
  auto shared = std::make_shared<nb::object>(std::move(callable));
  return F::predicate([shared](std::span<const int32_t> w) {
    nb::gil_scoped_acquire gil;
    nb::tuple winding = nb::steal<nb::tuple>(PyTuple_New(Py_ssize_t(w.size())));
    for (size_t i = 0; i < w.size(); ++i) PyTuple_SET_ITEM(winding.ptr(), Py_ssize_t(i), PyLong_FromLong(w[i]));
    return nb::cast<bool>((*shared)(winding));
  });
}

}  // namespace

NB_MODULE(_csgeval, m) {
  m.doc() = "csgeval's C++ API (use the csgeval package)";
  g_error = PyErr_NewExceptionWithDoc("csgeval.Error", "csgeval's error: .file, .line, .column, .message",
                                      PyExc_RuntimeError, nullptr);
  m.attr("Error") = nb::handle(g_error);
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const csgeval::Error& e) {
      nb::object err = nb::steal(PyObject_CallFunction(g_error, "s", e.what()));
      nb::setattr(err, "file", nb::str(e.file().c_str()));
      nb::setattr(err, "line", nb::int_(e.line()));
      nb::setattr(err, "column", nb::int_(e.column()));
      nb::setattr(err, "message", nb::str(e.message().c_str()));
      PyErr_SetObject(g_error, err.ptr());
    }
  });

  m.def("version", &csgeval::version);

  nb::class_<csgeval::Warning>(m, "Warning")
      .def_prop_ro("kind", [](const csgeval::Warning& w) { return kind_name(w.kind); })
      .def_ro("file", &csgeval::Warning::file)
      .def_ro("line", &csgeval::Warning::line)
      .def_ro("column", &csgeval::Warning::column)
      .def_ro("message", &csgeval::Warning::message)
      .def("text", &csgeval::Warning::text)
      .def("__repr__", [](const csgeval::Warning& w) { return w.text(); });

  nb::class_<csgeval::Result>(m, "Result")
      .def_prop_ro("dimension",
                   [](const csgeval::Result& r) {
                     return r.dimension() == csgeval::Dimension::k3 ? 3 : r.dimension() == csgeval::Dimension::k2 ? 2 : 0;
                   })
      .def_prop_ro("vertices", [](const csgeval::Result& r) { return view(r.mesh().vertices, nb::find(r)); })
      .def_prop_ro("triangles", [](const csgeval::Result& r) { return view(r.mesh().triangles, nb::find(r)); })
      .def_prop_ro("outlines",
                   [](const csgeval::Result& r) {
                     nb::list out;
                     for (const auto& o : r.polygons().outlines)
                       out.append(nb::make_tuple(view(o.vertices, nb::find(r)), o.positive));
                     return out;
                   })
      .def_prop_ro("warnings", [](const csgeval::Result& r) { return r.warnings(); })
      .def_prop_ro("stats", [](const csgeval::Result& r) { return stats_dict(r.stats()); })
      .def_prop_ro("sources",
                   [](const csgeval::Result& r) {
                     nb::list out;
                     for (const csgeval::Source& s : r.sources())
                       out.append(nb::make_tuple(s.node, s.line, s.column, s.color));
                     return out;
                   })
      .def_prop_ro("volume", [](const csgeval::Result& r) { return r.mesh().volume(); })
      .def_prop_ro("area", [](const csgeval::Result& r) {
        return r.dimension() == csgeval::Dimension::k2 ? r.polygons().area() : r.mesh().area();
      })
      .def("write", [](const csgeval::Result& r, const std::string& file, const std::string& format) {
        r.write(file, format);
      }, "file"_a, "format"_a = "")
      .def("encode", [](const csgeval::Result& r, const std::string& format) {
        const std::string bytes = r.encode(format);
        return nb::bytes(bytes.data(), bytes.size());
      }, "format"_a);

  m.def("evaluate_file",
        [](const std::string& file, bool snap, unsigned threads, bool strict, bool range_check, bool provenance,
           bool through_openscad, const std::string& openscad, const std::map<std::string, std::string>& defines) {
          const csgeval::Options o =
              options_of(snap, threads, strict, range_check, provenance, through_openscad, openscad, defines);
          nb::gil_scoped_release release;
          return csgeval::evaluate_file(file, o);
        },
        "file"_a, "snap_to_grid"_a, "threads"_a, "strict"_a, "range_check"_a, "provenance"_a, "through_openscad"_a,
        "openscad"_a, "defines"_a);
  m.def("evaluate_text",
        [](const std::string& text, bool scad, const std::string& name, const std::string& folder, bool snap,
           unsigned threads, bool strict, bool range_check, bool provenance, bool through_openscad,
           const std::string& openscad, const std::map<std::string, std::string>& defines) {
          csgeval::Options o =
              options_of(snap, threads, strict, range_check, provenance, through_openscad, openscad, defines);
          o.name = name;
          o.folder = folder;
          nb::gil_scoped_release release;
          return scad ? csgeval::evaluate_scad(text, o) : csgeval::evaluate_csg(text, o);
        },
        "text"_a, "scad"_a, "name"_a, "folder"_a, "snap_to_grid"_a, "threads"_a, "strict"_a, "range_check"_a,
        "provenance"_a, "through_openscad"_a, "openscad"_a, "defines"_a);

  using Vertices = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
  using Triangles = nb::ndarray<const uint32_t, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
  m.def("boolean",
        [](const std::vector<std::pair<Vertices, Triangles>>& operands, nb::handle op, unsigned threads) {
          std::vector<csgeval::Mesh> meshes;
          for (const auto& [v, t] : operands) meshes.push_back({rows_of<double, 3>(v), rows_of<uint32_t, 3>(t)});
          const csgeval::WindingFunction f = function_of(op);
          csgeval::Mesh result;
          {
            nb::gil_scoped_release release;
            result = csgeval::boolean(meshes, f, threads);
          }
          return nb::make_tuple(owned(std::move(result.vertices)), owned(std::move(result.triangles)));
        },
        "operands"_a, "op"_a, "threads"_a = 0);
}
