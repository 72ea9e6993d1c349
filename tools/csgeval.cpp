// csgeval: the command line over the library (engine/compile/evaluate_model.hpp, engine/io).
// Reads a .csg (or, through openscad, a .scad) file, evaluates it, writes the solid to each
// output; the outputs it does not make are handed to openscad. OpenSCAD 2021.01's command line.
// Exit status: 0 success, 1 error (message on stderr), 2 bad usage.
#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <tbb/global_control.h>

#include "engine/compile/evaluate_model.hpp"
#include "engine/compile/provenance.hpp"
#include "engine/io/output_file.hpp"
#include "engine/io/representable.hpp"
#include "engine/io/write_mesh.hpp"
#include "engine/io/write_polygon.hpp"
#include "engine/version.hpp"
#include "parser/diagnostics.hpp"
#include "parser/parse.hpp"
#include "tools/cli/build_info.hpp"
#include "tools/cli/command_line.hpp"
#include "tools/cli/dependencies.hpp"
#include "tools/cli/model_input.hpp"
#include "tools/cli/openscad_outputs.hpp"
#include "tools/cli/progress.hpp"
#include "tools/cli/stats_json.hpp"
#include "tools/cli/subprocess.hpp"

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

// OpenSCAD's checkAndExport: the format's dimension must be the result's, and it must not be empty.
void check_exportable(const csgeval::compile::Model& model, const std::string& input, io::Format format) {
  const bool empty = model.dimension == Dimension::kNone ||
                     (model.dimension == Dimension::k3 && model.mesh.empty()) ||
                     (model.dimension == Dimension::k2 && model.polygon.empty());
  if (empty) throw Error(input + ": the top level object is empty");
  if (io::is_2d(format) && model.dimension != Dimension::k2)
    throw Error(input + ": the top level object is not a 2D object; " + std::string(io::format_name(format)) +
                " needs a 2D result");
  if (!io::is_2d(format) && model.dimension != Dimension::k3)
    throw Error(input + ": the top level object is not a 3D object; write a 2D result as .svg or .dxf");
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
    w.files.push_back(std::make_unique<io::OutputFile>(o.file));
    std::strncpy(g_temporaries[w.files.size() - 1], w.files.back()->temporary().c_str(), 4095);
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

// -d: the last output (OpenSCAD writes the file once per output, the last one remains) depends
// on every file the model read; written, as OpenSCAD does, before the geometry is evaluated.
void write_dependencies(const CommandLine& cl, const csgeval::tools::ModelInput& model) {
  if (!cl.deps_file) return;
  const std::string& last = cl.outputs.back().file;
  csgeval::tools::write_dependency_file(*cl.deps_file, last == "-" ? "<stdout>" : last, model.dependencies);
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
  const bool makes_any = cl.stats || cl.dump_ast ||
                         std::any_of(cl.outputs.begin(), cl.outputs.end(), [](const auto& o) { return bool(o.format); });
  if (cl.animate || !makes_any) return csgeval::tools::run_all_with_openscad(cl) == 0 ? kSuccess : kFailure;

  const auto t0 = std::chrono::steady_clock::now();
  std::optional<tbb::global_control> threads;
  if (cl.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, size_t(cl.threads));
  csgeval::tools::Progress progress(!cl.quiet);
  csgeval::tools::RunTimes times;
  csgeval::tools::TemporaryFolder scratch;
  progress.phase("reading");
  const csgeval::tools::ModelInput input = csgeval::tools::read_model(cl, scratch.path, warnings);
  times.parse = seconds_since(t0);
  if (cl.dump_ast) print_to_stdout(csgeval::parser::to_csg(input.ast));
  if (cl.outputs.empty() && !cl.stats) return kSuccess;
  write_dependencies(cl, input);

  Written written = open_outputs(cl);
  csgeval::compile::ModelOptions options;
  options.geometry.snap_to_grid = !cl.no_snap;
  options.geometry.strict = cl.strict;  // --hardwarnings stops after evaluation, at a WARNING only
  // OpenSCAD's range warnings: for a .scad, openscad printed them while converting it.
  options.geometry.range_check = cl.check_parameter_ranges && !input.through_openscad;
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
  int status = kSuccess;
  for (const csgeval::tools::Output& o : cl.outputs)
    if (!o.format && csgeval::tools::make_with_openscad(cl, o, input.stdin_copy, false) != 0) status = kFailure;
  times.total = seconds_since(t0);
  if (cl.stats) {
    const std::string line =
        csgeval::tools::stats_json(input.name, model, stats, times, warnings.messages().size()) + "\n";
    const bool result_on_stdout =
        std::any_of(cl.outputs.begin(), cl.outputs.end(), [](const auto& o) { return o.file == "-"; });
    if (result_on_stdout) std::fputs(line.c_str(), stderr);
    else print_to_stdout(line);
  }
  return status;
}

struct Job {
  std::function<int()> body;
  int status = kFailure;
};

// The tree walks recurse once per nesting level (the parser allows 10 000): a large stack.
int run_with_large_stack(std::function<int()> body) {
  Job job{std::move(body)};
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, size_t(512) << 20);
  pthread_t thread;
  auto entry = [](void* p) -> void* {
    Job* j = static_cast<Job*>(p);
    j->status = j->body();
    return nullptr;
  };
  if (pthread_create(&thread, &attr, entry, &job) != 0) {
    pthread_attr_destroy(&attr);
    return job.body();
  }
  pthread_attr_destroy(&attr);
  pthread_join(thread, nullptr);
  return job.status;
}

}  // namespace

int main(int argc, char** argv) {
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
