#include "engine/geometry/memory_budget.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace csgeval::geometry {

namespace {

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
// Meshes index vertices with uint32_t and the meshing counts in int: beyond 2^31 of anything a
// node cannot be made, whatever memory there is.
constexpr double kMostIndexable = 2147483648.0;

double limit_of(int resource) {
  rlimit r{};
  if (getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return INFINITY;
  return double(r.rlim_cur);
}

double compute_machine_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  double memory = pages > 0 && page > 0 ? double(pages) * double(page) : INFINITY;
  return std::min({memory, limit_of(RLIMIT_AS), limit_of(RLIMIT_DATA)});
}

double budget_of(const Context& ctx);

std::string gib(double bytes) {
  const double g = bytes / kGiB;
  if (g >= 1e4) return short_number(g);
  char text[32];
  std::snprintf(text, sizeof text, g >= 10 ? "%.0f" : "%.2g", g);
  return text;
}

}  // namespace

double machine_memory() {
  static const double memory = compute_machine_memory();
  return memory;
}

namespace {
double budget_of(const Context& ctx) { return ctx.options.max_memory > 0 ? ctx.options.max_memory : machine_memory(); }
}  // namespace

std::string short_number(double x) {
  char text[48];
  if (!std::isfinite(x)) return "infinitely many";
  if (x < 1e6) {
    std::snprintf(text, sizeof text, "%.0f", x);
    return text;
  }
  int exponent = int(std::floor(std::log10(x)));
  double mantissa = x / std::pow(10.0, exponent);
  if (std::round(mantissa * 10) >= 100) mantissa /= 10, ++exponent;
  if (std::round(mantissa * 10) == 10) std::snprintf(text, sizeof text, "10^%d", exponent);
  else std::snprintf(text, sizeof text, "%.1fx10^%d", mantissa, exponent);
  return text;
}

std::string operand_count(size_t n) { return std::to_string(n) + (n == 1 ? " operand" : " operands"); }

void check_budget(const Context& ctx, parser::SourceLocation where, const std::string& call, const Estimate& e) {
  const double budget = budget_of(ctx);
  const std::string made = call + ": would make " + short_number(e.count) + " " + e.unit + " (about " + gib(e.bytes) + " GiB), ";
  if (e.bytes > budget) throw ctx.error(where, made + "over the memory budget (" + gib(budget) + " GiB; --max-memory)");
  if (e.one_mesh && e.count >= kMostIndexable) throw ctx.error(where, made + "more than a mesh can hold (2^31)");
}

void check_boolean_budget(const Context& ctx, size_t operands, size_t triangles) {
  const double budget = budget_of(ctx);
  const double bytes = double(triangles) * kBytesPerTriangle;
  if (bytes > budget)
    throw Error(ctx.file + ": the boolean of " + operand_count(operands) + " (" + short_number(double(triangles)) +
                " triangles) would need about " + gib(bytes) + " GiB, over the memory budget (" + gib(budget) +
                " GiB; --max-memory)");
}

Error out_of_memory(const parser::Node& node, const Context& ctx) {
  return ctx.error(node, node.name + "(): ran out of memory while meshing it (more than the machine has or the "
                                     "process may use; --max-memory refuses such nodes before they are meshed)");
}

}  // namespace csgeval::geometry
