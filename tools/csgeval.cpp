// csgeval: the command line over the library (engine/compile/evaluate_model.hpp, engine/io).
// Reads a .csg (or, through openscad, a .scad) file, evaluates it, writes the solid.
// Exit status: 0 success, 1 error (message on stderr), 2 bad usage.
#include <pthread.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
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
#include "tools/cli/command_line.hpp"
#include "tools/cli/native_frontend.hpp"
#include "tools/cli/progress.hpp"
#include "tools/cli/scad_input.hpp"
#include "tools/cli/stats_json.hpp"

namespace {

using csgeval::Error;
using csgeval::geometry::Dimension;
using csgeval::tools::CommandLine;
namespace io = csgeval::io;

constexpr int kSuccess = 0, kFailure = 1, kBadUsage = 2;

// The temporary output file, for the signal handler: a killed run leaves no partial file.
char g_temporary[4096];

extern "C" void remove_temporary_and_die(int sig) {
  if (g_temporary[0]) unlink(g_temporary);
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
void check_exportable(const csgeval::compile::Model& model, const CommandLine& cl) {
  const bool empty = model.dimension == Dimension::kNone ||
                     (model.dimension == Dimension::k3 && model.mesh.empty()) ||
                     (model.dimension == Dimension::k2 && model.polygon.empty());
  if (empty) throw Error(cl.input + ": the top level object is empty");
  if (!cl.format) return;
  if (io::is_2d(*cl.format) && model.dimension != Dimension::k2)
    throw Error(cl.input + ": the top level object is not a 2D object; " + std::string(io::format_name(*cl.format)) +
                " needs a 2D result");
  if (!io::is_2d(*cl.format) && model.dimension != Dimension::k3)
    throw Error(cl.input + ": the top level object is not a 3D object; write a 2D result as .svg or .dxf");
}

int run(const CommandLine& cl, const csgeval::tools::Frontend& frontend, csgeval::Warnings& warnings) {
  if (cl.help) {
    print_to_stdout(std::string(csgeval::tools::kHelp) + "\n" + csgeval::tools::kFrontendHelp);
    return kSuccess;
  }
  if (cl.version) {
    print_to_stdout(std::string(csgeval::version_string()) + "\n");
    return kSuccess;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<tbb::global_control> threads;
  if (cl.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, size_t(cl.threads));
  csgeval::tools::Progress progress(!cl.quiet);
  csgeval::tools::RunTimes times;
  progress.phase("reading");
  const csgeval::parser::Ast ast = csgeval::tools::read_model(cl.input, frontend, cl.quiet);
  times.parse = seconds_since(t0);
  if (frontend.export_csg) csgeval::tools::write_exported_csg(ast, frontend);
  if (cl.dump_ast) print_to_stdout(csgeval::parser::to_csg(ast));
  if (!cl.output && !cl.stats) return kSuccess;

  std::optional<io::OutputFile> out;
  if (cl.output) {
    out.emplace(*cl.output);  // an unwritable output fails now, before the work
    std::strncpy(g_temporary, out->temporary().c_str(), sizeof g_temporary - 1);
  }
  csgeval::compile::ModelOptions options;
  options.geometry.snap_to_grid = !cl.no_snap;
  options.on_phase = [&progress](const std::string& what) { progress.phase(what); };
  csgeval::compile::ModelStats stats;
  std::filesystem::path folder = std::filesystem::path(cl.input).parent_path();
  if (folder.empty()) folder = ".";
  csgeval::compile::Model model = csgeval::compile::evaluate_model(ast, folder, warnings, options, &stats);
  check_exportable(model, cl);

  if (out) {
    auto t = std::chrono::steady_clock::now();
    progress.phase("rounding to the output's precision");
    const csgeval::TriangleMesh mesh =
        model.dimension == Dimension::k3 ? io::make_representable(model.mesh, io::precision_of(*cl.format))
                                         : csgeval::TriangleMesh{};
    times.representable = seconds_since(t);
    t = std::chrono::steady_clock::now();
    io::FaceColors colors;
    if (cl.colors && model.dimension == Dimension::k3) {
      progress.phase("face colors");
      for (const auto& c : csgeval::compile::face_colors(mesh, model.compiled)) colors.push_back(c);
    }
    progress.phase("writing");
    out->commit([&](std::ostream& o) {
      if (model.dimension == Dimension::k2) io::write_polygon(model.polygon, *cl.format, o);
      else io::write_mesh(mesh, *cl.format, o, cl.colors ? &colors : nullptr);
    });
    g_temporary[0] = 0;
    times.write = seconds_since(t);
  }
  times.total = seconds_since(t0);
  if (cl.stats) {
    const std::string line =
        csgeval::tools::stats_json(cl.input, model, stats, times, warnings.messages().size()) + "\n";
    if (cl.output && *cl.output == "-") std::fputs(line.c_str(), stderr);
    else print_to_stdout(line);
  }
  return kSuccess;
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
  csgeval::tools::Frontend frontend;
  try {
    std::vector<std::string_view> args(argv + 1, argv + argc);
    frontend = csgeval::tools::take_frontend_options(args);
    if (frontend.export_only_input)
      return run_with_large_stack([&] { return csgeval::tools::export_csg_only(frontend); });
    cl = csgeval::tools::parse_command_line(args);
  } catch (const csgeval::tools::UsageError& e) {
    std::fprintf(stderr, "csgeval: %s\nTry 'csgeval --help'.\n", e.message.c_str());
    return kBadUsage;
  }
  csgeval::Warnings warnings;
  auto print_warnings = [&] {
    if (!cl.quiet)
      for (const std::string& w : warnings.messages()) std::fprintf(stderr, "%s\n", w.c_str());
  };
  return run_with_large_stack([&]() -> int {
    try {
      const int status = run(cl, frontend, warnings);
      print_warnings();
      return status;
    } catch (const std::exception& e) {
      print_warnings();
      std::fprintf(stderr, "csgeval: %s\n", e.what());
      return kFailure;
    }
  });
}
