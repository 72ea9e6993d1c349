// How many segments a circle gets: OpenSCAD 2021.01's Calc::get_fragments_from_r and the slice
// counts of a twisted or scaled linear_extrude (calc.cc).
#pragma once

namespace csgeval::geometry {

// 2^-20: OpenSCAD's GRID_FINE, the snapping grid and the smallest radius that gets more than
// 3 fragments.
constexpr double kGridFine = 0.00000095367431640625;

// $fn, $fa, $fs as OpenSCAD reads them ($fa and $fs already clamped to >= 0.01).
struct Resolution {
  double fn = 0, fa = 12, fs = 2;
};

// The counts as exact integers in doubles, for any input (the memory budget's estimates), and
// as OpenSCAD's ints (the meshing, once the budget has passed the node).
double fragments_from_r(double r, const Resolution& res);
double helix_slices(double r_sqr, double height, double twist, const Resolution& res);
double conical_helix_slices(double r_sqr, double height, double twist, double scale, const Resolution& res);
double diagonal_slices(double delta_sqr, double height, const Resolution& res);

int get_fragments_from_r(double r, const Resolution& res);
int get_helix_slices(double r_sqr, double height, double twist, const Resolution& res);
int get_conical_helix_slices(double r_sqr, double height, double twist, double scale,
                             const Resolution& res);
int get_diagonal_slices(double delta_sqr, double height, const Resolution& res);

}  // namespace csgeval::geometry
