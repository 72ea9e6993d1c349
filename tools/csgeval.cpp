// csgeval: the command line over the library (engine/model/evaluate_model.hpp, engine/io).
// Reads a .csg or a .scad file (csgeval's own OpenSCAD interpreter, or openscad's conversion with
// --frontend=openscad), evaluates it, writes the solid to each output; the outputs it does not
// make are handed to openscad. OpenSCAD 2021.01's command line.
// Exit status: 0 success, 1 error (message on stderr), 2 bad usage.
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <tbb/global_control.h>

#include "engine/model/evaluate_model.hpp"
#include "engine/compile/provenance.hpp"
#include "engine/io/exportable.hpp"
#include "engine/io/output_file.hpp"
#include "engine/io/representable.hpp"
#include "engine/io/write_mesh.hpp"
#include "engine/io/write_polygon.hpp"
#include "base/large_stack.hpp"
#include "base/version.hpp"
#include "base/diagnostics.hpp"
#include "parser/parse.hpp"
#include "tools/cli/build_info.hpp"
#include "tools/cli/command_line.hpp"
#include "tools/cli/dependencies.hpp"
#include "tools/cli/model_input.hpp"
#include "tools/cli/native_input.hpp"
#include "tools/cli/openscad_outputs.hpp"
#include "tools/cli/progress.hpp"
#include "tools/cli/stats_json.hpp"
#include "frontend/subprocess.hpp"

namespace {

using csgeval::Error;
using csgeval::geometry::Dimension;
using csgeval::tools::CommandLine;
namespace io = csgeval::io;

constexpr int kSuccess = 0, kFailure = 1, kBadUsage = 2;

// The temporary output files, for the signal handler: a killed run leaves no partial file.
constexpr int kMaxTemporaries = 64;
char g_temporaries[kMaxTemporaries][4096];

extern "C" void remove_temporary_and_die(int sig) {
  for (auto& t : g_temporaries)
    if (t[0]) unlink(t);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void print_to_stdout(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
    throw Error("cannot write to stdout");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void check_exportable(const csgeval::compile::Model& model, const std::string& input, io::Format format) {
  const bool empty = (model.dimension == Dimension::k3 && model.mesh.empty()) ||
                     (model.dimension == Dimension::k2 && model.polygon.empty());
  io::check_exportable(model.dimension, empty, format, input);
}

// --hardwarnings: the first warning of csgeval's stage ends the run (openscad's stage already
// stopped at its own).
void stop_at_a_warning(const CommandLine& cl, const csgeval::Warnings& warnings, const std::string& input) {
  if (cl.hardwarnings && std::any_of(warnings.messages().begin(), warnings.messages().end(),
                                     [](const std::string& m) { return m.starts_with("WARNING: "); }))
    throw Error(input + ": a warning, and --hardwarnings stops at the first warning");
}

struct Written {
  std::vector<std::unique_ptr<io::OutputFile>> files;  // one per output csgeval makes, in order
};

// Every output csgeval makes, opened before the work so that an unwritable one fails first.
Written open_outputs(const CommandLine& cl) {
  Written w;
  for (const csgeval::tools::Output& o : cl.outputs) {
    if (!o.format) continue;
    if (w.files.size() == kMaxTemporaries) throw Error("more than 64 outputs");
    char* slot = g_temporaries[w.files.size()];
    w.files.push_back(std::make_unique<io::OutputFile>(
        o.file, [slot](const std::string& name) { std::strncpy(slot, name.c_str(), 4095); }));
  }
  return w;
}

void write_output(const csgeval::compile::Model& model, const csgeval::tools::Output& o, io::OutputFile& file,
                  const CommandLine& cl, csgeval::tools::Progress& progress, csgeval::tools::RunTimes& times) {
  progress.phase("rounding to the output's precision");
  const auto t0 = std::chrono::steady_clock::now();
  const csgeval::TriangleMesh mesh = model.dimension == Dimension::k3
                                         ? io::make_representable(model.mesh, io::precision_of(*o.format))
                                         : csgeval::TriangleMesh{};
  times.representable += seconds_since(t0);
  io::FaceColors colors;
  if (cl.colors && model.dimension == Dimension::k3) {
    progress.phase("face colors");
    for (const auto& c : csgeval::compile::face_colors(mesh, model.compiled)) colors.push_back(c);
  }
  progress.phase("writing");
  file.commit([&](std::ostream& out) {
    if (model.dimension == Dimension::k2) io::write_polygon(model.polygon, *o.format, out);
    else io::write_mesh(mesh, *o.format, out, cl.colors ? &colors : nullptr);
  });
}

// -d: the last output (OpenSCAD writes the file once per output, the last one remains; else
// --export-csg's file) depends on every file the model read; written, as OpenSCAD does, before
// the geometry is evaluated.
void write_dependencies(const CommandLine& cl, const csgeval::tools::ModelInput& model) {
  if (!cl.deps_file) return;
  const std::string& last = cl.outputs.empty() ? *cl.export_csg : cl.outputs.back().file;
  csgeval::tools::write_dependency_file(*cl.deps_file, last == "-" ? "<stdout>" : last, model.dependencies);
}

// -o X.csg from the native front end: the tree as OpenSCAD 2021.01 writes it (6 digits).
bool written_as_csg(const CommandLine& cl, const csgeval::tools::Output& o) {
  return !o.format && o.openscad_format == "csg" && csgeval::tools::writes_csg_itself(cl);
}

void write_csg_outputs(const CommandLine& cl, const csgeval::parser::Ast& ast) {
  for (const csgeval::tools::Output& o : cl.outputs) {
    if (!written_as_csg(cl, o)) continue;
    CommandLine one = cl;
    one.export_csg = o.file;
    one.csg_digits = 6;
    csgeval::tools::write_exported_csg(one, ast);
  }
}

// The outputs openscad makes, run after csgeval's; 1 when one of them failed.
int make_the_rest_with_openscad(const CommandLine& cl, const csgeval::tools::ModelInput& input) {
  int status = kSuccess;
  for (const csgeval::tools::Output& o : cl.outputs)
    if (!o.format && !written_as_csg(cl, o) && csgeval::tools::make_with_openscad(cl, o, input.stdin_copy, false) != 0)
      status = kFailure;
  return status;
}

// Reads, evaluates and writes the model: the work after the command line.
int render(const CommandLine& cl, bool evaluates_geometry, csgeval::Warnings& warnings,
           csgeval::tools::Progress& progress, std::chrono::steady_clock::time_point t0) {
  csgeval::tools::RunTimes times;
  csgeval::frontend::TemporaryFolder scratch;
  progress.phase("reading");
  const csgeval::tools::ModelInput input = csgeval::tools::read_model(cl, scratch.path, warnings);
  times.parse = seconds_since(t0);
  if (cl.dump_ast) print_to_stdout(csgeval::parser::to_csg(input.ast));
  if (cl.export_csg) csgeval::tools::write_exported_csg(cl, input.ast);
  write_csg_outputs(cl, input.ast);
  write_dependencies(cl, input);
  if (!evaluates_geometry) return make_the_rest_with_openscad(cl, input);

  Written written = open_outputs(cl);
  csgeval::compile::ModelOptions options;
  options.geometry.snap_to_grid = !cl.no_snap;
  options.geometry.strict = cl.strict;  // --hardwarnings stops after evaluation, at a WARNING only
  options.geometry.max_memory = cl.max_memory;
  // OpenSCAD's range warnings: for a .scad, openscad printed them while converting it.
  options.geometry.range_check = cl.check_parameter_ranges && !input.through_openscad;
  options.face_provenance = cl.colors;
  options.on_phase = [&progress](const std::string& what) { progress.phase(what); };
  csgeval::compile::ModelStats stats;
  csgeval::compile::Model model = csgeval::compile::evaluate_model(input.ast, input.folder, warnings, options, &stats);
  stop_at_a_warning(cl, warnings, input.name);

  const auto t = std::chrono::steady_clock::now();
  size_t k = 0;
  for (const csgeval::tools::Output& o : cl.outputs) {
    if (!o.format) continue;
    check_exportable(model, input.name, *o.format);
    write_output(model, o, *written.files[k], cl, progress, times);
    g_temporaries[k++][0] = 0;
  }
  times.write = seconds_since(t) - times.representable;
  const int status = make_the_rest_with_openscad(cl, input);
  times.total = seconds_since(t0);
  if (cl.stats) {
    const std::string line =
        csgeval::tools::stats_json(input.name, model, stats, times, warnings.messages().size()) + "\n";
    const bool result_on_stdout = cl.export_csg == "-" || std::any_of(cl.outputs.begin(), cl.outputs.end(),
                                                                    [](const auto& o) { return o.file == "-"; });
    if (result_on_stdout) std::fputs(line.c_str(), stderr);
    else print_to_stdout(line);
  }
  return status;
}

int run(const CommandLine& cl, csgeval::Warnings& warnings) {
  if (cl.help) {
    print_to_stdout(csgeval::tools::kHelp);
    return kSuccess;
  }
  if (cl.version) {
    print_to_stdout(std::string(csgeval::version_string()) + "\n");
    return kSuccess;
  }
  if (cl.info) {
    print_to_stdout(csgeval::tools::build_info());
    return kSuccess;
  }
  const bool evaluates_geometry =
      cl.stats || std::any_of(cl.outputs.begin(), cl.outputs.end(), [](const auto& o) { return bool(o.format); });
  const bool makes_any = evaluates_geometry || cl.dump_ast || cl.export_csg ||
                         std::any_of(cl.outputs.begin(), cl.outputs.end(),
                                     [&cl](const auto& o) { return written_as_csg(cl, o); });
  if (cl.animate || !makes_any) return csgeval::tools::run_all_with_openscad(cl) == 0 ? kSuccess : kFailure;

  const auto t0 = std::chrono::steady_clock::now();
  std::optional<tbb::global_control> threads;
  if (cl.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, size_t(cl.threads));
  csgeval::tools::Progress progress(!cl.quiet);
  try {
    return render(cl, evaluates_geometry, warnings, progress, t0);
  } catch (const std::bad_alloc&) {  // the phases that name their node or boolean said so already
    throw Error(cl.input + ": ran out of memory while " + progress.current() + " (more than the machine has or the " +
                "process may use)");
  } catch (const std::length_error&) {  // a std::vector asked for more than it can index
    throw Error(cl.input + ": ran out of memory while " + progress.current() + " (more than a vector can hold)");
  }
}

// The tree walks recurse once per nesting level: a large stack (base/large_stack.hpp).
int run_with_large_stack(const std::function<int()>& body) {
  int status = kFailure;
  csgeval::run_with_large_stack([&] { status = body(); });
  return status;
}

// One process, one model: memory it frees is soon asked for again (each leaf's meshing, each
// phase's arrays). glibc would give large blocks back to the kernel and take fresh, zeroed pages
// for the next (a page fault per 4 KiB); kept, they are reused. Blocks up to 32 MiB (glibc's
// largest setting) come from the heap, which is not trimmed. Measured one thread: fibo_sphere_100
// 6.56 -> 6.21 s, linkCup_Fine 3.42 -> 3.24 s, YAF_body4grommet 7.19 -> 6.99 s; peak memory
// within a few percent. (The library leaves the allocator as its host configured it.)
void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
}

}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory();
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, remove_temporary_and_die);
  CommandLine cl;
  try {
    cl = csgeval::tools::parse_command_line(std::vector<std::string_view>(argv + 1, argv + argc));
  } catch (const csgeval::tools::UsageError& e) {
    std::fprintf(stderr, "csgeval: %s\nTry 'csgeval --help'.\n", e.message.c_str());
    return kBadUsage;
  }
  if (!cl.quiet)
    for (const std::string& n : cl.notices) std::fprintf(stderr, "%s\n", n.c_str());
  csgeval::Warnings warnings;
  auto print_warnings = [&] {
    // -q prints only the ERROR messages, as OpenSCAD's; --hardwarnings stops at the first
    // warning: the later messages are not printed.
    for (const std::string& m : warnings.messages()) {
      const bool warning = m.starts_with("WARNING: ");
      if (!cl.quiet || m.starts_with("ERROR: ")) std::fprintf(stderr, "%s\n", m.c_str());
      if (warning && cl.hardwarnings) break;
    }
  };
  return run_with_large_stack([&]() -> int {
    try {
      const int status = run(cl, warnings);
      print_warnings();
      return status;
    } catch (const std::exception& e) {
      print_warnings();
      std::fprintf(stderr, "csgeval: %s\n", e.what());
      return kFailure;
    }
  });
}
