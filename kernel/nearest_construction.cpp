#include "kernel/nearest_construction.hpp"

#include <cmath>

#include "kernel/expansion.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::kernel {

namespace {

// Zero or |v| in [2^-100, 2^100]: products of four differences of such numbers, and their
// rounding errors, stay far from underflow and overflow, so every expansion below is exact.
bool moderate(double v) {
  double a = std::fabs(v);
  return a == 0.0 || (a >= 0x1p-100 && a <= 0x1p100);
}

// Compressed expansions longer than this send the point to GMP (they are rare: the values
// need only a few doubles each); it bounds every buffer below.
constexpr int kShort = 16;

// E = X - c W, exactly (e needs 3 kShort slots).
int offset(const double* x, int xn, const double* w, int wn, double c, double* e) {
  double cw[2 * kShort];
  int ncw = scale_expansion(w, wn, -c, cw);
  return expansion_sum(x, xn, cw, ncw, e);
}

// Sign of E - h W, exactly.
Sign shifted_sign(const double* e, int en, const double* w, int wn, double h) {
  double hw[2 * kShort], u[5 * kShort];
  int nhw = scale_expansion(w, wn, -h, hw);
  return expansion_sign(u, expansion_sum(e, en, hw, nhw, u));
}

// The double nearest to X / W (W's sign is sw), or nullopt at or near a tie or zero.
std::optional<double> nearest_quotient(const double* x, int xn, const double* w, int wn, Sign sw) {
  if (xn == 0) return 0.0;  // exactly zero (a point on a coordinate plane)
  double c = estimate(x, xn) / estimate(w, wn), w_estimate = std::fabs(estimate(w, wn));
  for (int attempt = 0; attempt < 4; ++attempt) {
    if (!std::isfinite(c) || c == 0 || !moderate(c)) return std::nullopt;  // (gaps change near 0)
    double below = c - std::nextafter(c, -INFINITY), above = std::nextafter(c, INFINITY) - c;
    // c is nearest when -below / 2 < X / W - c < above / 2, i.e. when E = X - c W lies
    // strictly between -below / 2 |W| and above / 2 |W| (signs per W's). The estimates of E and
    // W are within 2^-50 of their values: a clear margin decides without more expansions.
    double e[3 * kShort];
    int en = offset(x, xn, w, wn, c, e);
    double d = estimate(e, en) * (sw == Sign::Negative ? -1.0 : 1.0);  // ~ (X / W - c) |W|
    double margin = 0x1p-40 * (std::fabs(d) + 0.5 * std::max(below, above) * w_estimate);
    if (d > -0.5 * below * w_estimate + margin && d < 0.5 * above * w_estimate - margin) return c;
    Sign low = sw * shifted_sign(e, en, w, wn, -0.5 * below);  // sign of X / W - (c - below / 2)
    Sign high = sw * shifted_sign(e, en, w, wn, 0.5 * above);  // sign of X / W - (c + above / 2)
    if (low == Sign::Positive && high == Sign::Negative) return c;
    if (low == Sign::Zero || high == Sign::Zero) return std::nullopt;  // a tie
    c = low == Sign::Negative ? std::nextafter(c, -INFINITY) : std::nextafter(c, INFINITY);
  }
  return std::nullopt;
}

// det[a-d; b-d; c-d], compressed; -1 when longer than kShort.
int short_determinant(Vec3 a, Vec3 b, Vec3 c, Vec3 d, double* out) {
  double raw[192], compressed[192];
  int n = compress(raw, orient3d_determinant(a, b, c, d, raw), compressed);
  if (n > kShort) return -1;
  for (int i = 0; i < n; ++i) out[i] = compressed[i];
  return n;
}

}  // namespace

std::optional<Vec3> segment_plane_nearest(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
  for (Vec3 v : {p, q, a, b, c})
    for (int k = 0; k < 3; ++k)
      if (!moderate(v[k])) return std::nullopt;
  // With S(d) = det[a-d; b-d; c-d], t = S(p) / (S(p) - S(q)) along p -> q, so the point is
  // X / W with X = q S(p) - p S(q) and W = S(p) - S(q).
  double sp[kShort], sq[kShort];
  int np = short_determinant(a, b, c, p, sp), nq = short_determinant(a, b, c, q, sq);
  if (np < 0 || nq < 0) return std::nullopt;
  double neg_sq[kShort], sum[4 * kShort], w[4 * kShort];
  for (int i = 0; i < nq; ++i) neg_sq[i] = -sq[i];
  int nw = compress(sum, expansion_sum(sp, np, neg_sq, nq, sum), w);
  Sign sw = expansion_sign(w, nw);
  if (sw == Sign::Zero || nw > kShort) return std::nullopt;
  Vec3 out;
  for (int k = 0; k < 3; ++k) {
    double a1[2 * kShort], a2[2 * kShort], x[4 * kShort];
    int n1 = scale_expansion(sp, np, q[k], a1), n2 = scale_expansion(sq, nq, -p[k], a2);
    int nx = compress(sum, expansion_sum(a1, n1, a2, n2, sum), x);
    if (nx > kShort) return std::nullopt;
    std::optional<double> r = nearest_quotient(x, nx, w, nw, sw);
    if (!r) return std::nullopt;
    out[k] = *r;
  }
  return out;
}

}  // namespace csgeval::kernel
