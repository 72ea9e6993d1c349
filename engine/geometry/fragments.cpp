#include "engine/geometry/fragments.hpp"

#include <algorithm>
#include <cmath>

namespace csgeval::geometry {
namespace {
constexpr double kDeg2Rad = 0.017453292519943295769;

double helix_arc_length(double r_sqr, double height, double twist) {
  const double t = twist * kDeg2Rad;
  const double c = height / t;
  return t * std::sqrt(r_sqr + c * c);
}
double archimedes_length(double a, double theta) {
  return 0.5 * a * (theta * std::sqrt(1 + theta * theta) + std::asinh(theta));
}
}  // namespace

// A full circle gets $fn segments (at least 3) when $fn > 0; otherwise the finer of the $fa and
// $fs limits, at least 5. Below the grid, or with a non-finite $fn, 3.
double fragments_from_r(double r, const Resolution& res) {
  if (r < kGridFine || std::isinf(res.fn) || std::isnan(res.fn)) return 3;
  if (res.fn > 0.0) return res.fn >= 3 ? std::trunc(res.fn) : 3;
  return std::ceil(std::fmax(std::fmin(360.0 / res.fa, r * 2 * M_PI / res.fs), 5));
}

// At least 3 slices per 360 degrees of twist (180 per slice cannot be manifold).
double helix_slices(double r_sqr, double height, double twist, const Resolution& res) {
  twist = std::fabs(twist);
  const double min_slices = std::max(std::ceil(twist / 120.0), 1.0);
  if (std::sqrt(r_sqr) < kGridFine || std::isinf(res.fn) || std::isnan(res.fn)) return min_slices;
  if (res.fn > 0.0) return std::max(std::ceil(twist / 360.0 * res.fn), min_slices);
  const double fa_slices = std::ceil(twist / res.fa);
  const double fs_slices = std::ceil(helix_arc_length(r_sqr, height, twist) / res.fs);
  return std::max(std::min(fa_slices, fs_slices), min_slices);
}

// Twist with a uniform scale: the path of a vertex is a conical helix (an Archimedes spiral
// in projection).
double conical_helix_slices(double r_sqr, double height, double twist, double scale, const Resolution& res) {
  twist = std::fabs(twist);
  const double r = std::sqrt(r_sqr);
  const double min_slices = std::max(std::ceil(twist / 120.0), 1.0);
  if (r < kGridFine || std::isinf(res.fn) || std::isnan(res.fn)) return min_slices;
  if (res.fn > 0.0) return std::max(std::ceil(twist * res.fn / 360), min_slices);
  const double rads = twist * kDeg2Rad;
  const double angle_end = scale > 1 ? rads * scale / (scale - 1) : rads / (1 - scale);
  const double angle_start = angle_end - rads;
  const double a = r / angle_end;
  const double spiral = archimedes_length(a, angle_end) - archimedes_length(a, angle_start);
  const double total = std::sqrt(spiral * spiral + height * height);
  const double fs_slices = std::ceil(total / res.fs);
  const double fa_slices = std::ceil(twist / res.fa);
  return std::max(std::min(fa_slices, fs_slices), min_slices);
}

// Non-uniform scale without twist: $fn slices, or the longest vertex path divided by $fs.
double diagonal_slices(double delta_sqr, double height, const Resolution& res) {
  constexpr double min_slices = 1;
  if (std::sqrt(delta_sqr) < kGridFine || std::isinf(res.fn) || std::isnan(res.fn)) return min_slices;
  if (res.fn > 0.0) return std::max(std::trunc(res.fn), min_slices);
  return std::max(std::ceil(std::sqrt(delta_sqr + height * height) / res.fs), min_slices);
}

// OpenSCAD's int results. The nodes whose counts could leave int's range (sphere, cylinder,
// circle, the extrusions, offset) are refused by the memory budget before they are meshed
// (size_estimate.hpp): beyond int's range they would be over any budget.
int get_fragments_from_r(double r, const Resolution& res) { return static_cast<int>(fragments_from_r(r, res)); }
int get_helix_slices(double r_sqr, double height, double twist, const Resolution& res) {
  return static_cast<int>(helix_slices(r_sqr, height, twist, res));
}
int get_conical_helix_slices(double r_sqr, double height, double twist, double scale, const Resolution& res) {
  return static_cast<int>(conical_helix_slices(r_sqr, height, twist, scale, res));
}
int get_diagonal_slices(double delta_sqr, double height, const Resolution& res) {
  return static_cast<int>(diagonal_slices(delta_sqr, height, res));
}

}  // namespace csgeval::geometry
