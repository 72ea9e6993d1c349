// Parser benchmark: throughput and Ast memory on the largest ThingiCSG file, and a ratio against
// OpenSCAD's own .csg round trip (`openscad -o out.csg in.csg` parses, instantiates the node tree
// and writes it back; it meshes nothing: openscad.cc writes FileFormat::CSG before any geometry).
//
//   parser_bench [--runs N] [--no-openscad] [FILE.csg ...]   (default: BOSL2/fractal_tree.csg)
//
// Memory is counted by replacing the global operator new/delete in this executable only: the live
// bytes (malloc_usable_size, so allocator rounding is included) after a parse are the Ast's.
#include <fcntl.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "parser/parse.hpp"

namespace {

// The benchmark's own allocation counters (the library has no global state; this program does).
std::atomic<std::size_t> g_live_bytes{0};
std::atomic<std::size_t> g_peak_bytes{0};

void count_allocation(void* p) {
  std::size_t live = g_live_bytes += malloc_usable_size(p);
  std::size_t peak = g_peak_bytes.load();
  while (live > peak && !g_peak_bytes.compare_exchange_weak(peak, live)) {
  }
}

}  // namespace

void* operator new(std::size_t size) {
  void* p = std::malloc(size ? size : 1);
  if (!p) throw std::bad_alloc();
  count_allocation(p);
  return p;
}
void operator delete(void* p) noexcept {
  if (!p) return;
  g_live_bytes -= malloc_usable_size(p);
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Figures {
  double parse_seconds;     // median
  double round_trip_seconds;  // median of parse + to_csg
  std::size_t ast_bytes;
  std::size_t peak_bytes;   // during parse
};

Figures measure(const std::string& text, const std::string& name, int runs) {
  Figures f{};
  std::vector<double> parse_times, round_trip_times;
  for (int i = 0; i < runs; ++i) {
    std::size_t before = g_live_bytes;
    g_peak_bytes = before;
    auto start = Clock::now();
    csgeval::parser::Ast ast = csgeval::parser::parse(text, name);
    parse_times.push_back(seconds_since(start));
    f.ast_bytes = g_live_bytes - before;
    f.peak_bytes = g_peak_bytes - before;
    std::string written = csgeval::parser::to_csg(ast);
    round_trip_times.push_back(seconds_since(start));
    if (written.empty() != text.empty()) std::printf("to_csg wrote nothing?\n");
  }
  f.parse_seconds = median(parse_times);
  f.round_trip_seconds = median(round_trip_times);
  return f;
}

std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return {};
  std::string text;
  char buffer[1 << 16];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  std::fclose(f);
  return text;
}

// Wall time of `openscad -o output input`, or a negative number when it fails.
double time_openscad(const std::string& input, const std::string& output) {
  std::fflush(stdout);  // or the child's exit would write our buffer a second time
  auto start = Clock::now();
  pid_t pid = fork();
  if (pid == 0) {
    int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execlp("openscad", "openscad", "-o", output.c_str(), input.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return seconds_since(start);
}

double best_openscad_time(const std::string& input, const std::string& output, int runs) {
  double best = -1;
  for (int i = 0; i < runs; ++i) {
    double t = time_openscad(input, output);
    if (t < 0) return -1;
    best = best < 0 ? t : std::min(best, t);
  }
  return best;
}

void compare_with_openscad(const std::string& path, const std::string& text, const Figures& ours, int runs) {
  // Absolute paths: OpenSCAD writes a relative output path beside the input.
  fs::path dir = fs::temp_directory_path() / ("csgeval-bench-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::string output = (dir / "out.csg").string();
  std::string empty = (dir / "empty.csg").string();
  std::fclose(std::fopen(empty.c_str(), "w"));
  double full = best_openscad_time(fs::absolute(path).string(), output, runs);
  double startup = best_openscad_time(empty, (dir / "empty-out.csg").string(), runs);
  if (full < 0 || startup < 0) {
    std::printf("  openscad: not run (not installed, or it failed)\n");
    fs::remove_all(dir);
    return;
  }
  bool same = csgeval::parser::to_csg(csgeval::parser::parse(read_file(output), "o")) ==
              csgeval::parser::to_csg(csgeval::parser::parse(text, "o"));
  std::printf("  openscad -o out.csg: %.3f s (of which %.3f s start-up on an empty file); its output %s\n",
              full, startup, same ? "has the same tree" : "DIFFERS from the input tree");
  std::printf("  ratio openscad / csgeval parse+to_csg: %.1fx (%.1fx without openscad's start-up)\n",
              full / ours.round_trip_seconds, (full - startup) / ours.round_trip_seconds);
  fs::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 10;
  bool with_openscad = true;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--no-openscad") {
      with_openscad = false;
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) files.push_back(std::string(CSGEVAL_CORPUS_DIR) + "/BOSL2/fractal_tree.csg");

  for (const std::string& path : files) {
    std::string text = read_file(path);
    if (text.empty()) {
      std::fprintf(stderr, "parser_bench: cannot read %s\n", path.c_str());
      return 1;
    }
    Figures f;
    try {
      f = measure(text, path, runs);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "parser_bench: %s\n", e.what());
      return 1;
    }
    double mb = double(text.size()) / 1e6;
    std::printf("%s: %.2f MB, %d runs\n", path.c_str(), mb, runs);
    std::printf("  parse: %.1f ms, %.0f MB/s; parse + to_csg: %.1f ms, %.0f MB/s\n", f.parse_seconds * 1e3,
                mb / f.parse_seconds, f.round_trip_seconds * 1e3, mb / f.round_trip_seconds);
    std::printf("  Ast memory: %.2f MB = %.2f x the file (peak during parse %.2f MB = %.2f x)\n",
                double(f.ast_bytes) / 1e6, double(f.ast_bytes) / double(text.size()),
                double(f.peak_bytes) / 1e6, double(f.peak_bytes) / double(text.size()));
    if (with_openscad) compare_with_openscad(path, text, f, std::max(1, runs / 3));
  }
  return 0;
}
