// A point of the arrangement as predicates see it: its recipe, an interval enclosure, and
// exact coordinates computed only when a filter cannot decide. Predicates on lazy points:
// exact double arithmetic when every point is an input vertex, else interval filter, then GMP.
// Its exact value may be asked for from several threads at once (the first one computed is kept).
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <optional>

#include "engine/arrangement/point_key.hpp"
#include "kernel/predicates.hpp"

namespace csgeval::arrangement {

class LazyPoint {
 public:
  LazyPoint(const PointKey& key, const Soup& soup) : key_(key), soup_(&soup) {
    Vec3 known;
    const unsigned mask = double_coordinates(key, soup, known);
    if (mask == 7) {
      box_ = kernel::interval_point(known);
      doubles_ = true;
      return;
    }
    box_ = interval_of(key, soup);
    for (int k = 0; k < 3; ++k)
      if (mask & (1u << k)) box_.c[k] = kernel::Interval(known[k]);  // (a point interval: exact)
    if (!tight(box_)) box_ = kernel::interval_point(exact());  // near-degenerate
  }
  // A placeholder (an array's slot before it is assigned).
  LazyPoint() : key_(vertex_key(~0u)), soup_(nullptr), box_(kernel::interval_point(Vec3{})), doubles_(true) {}
  // An auxiliary point that is not in the soup (e.g. a bounding triangle's corner).
  explicit LazyPoint(Vec3 free_point)
      : key_(vertex_key(~0u)), soup_(nullptr), box_(kernel::interval_point(free_point)), doubles_(true) {}
  LazyPoint(LazyPoint&& o) noexcept
      : key_(o.key_),
        soup_(o.soup_),
        box_(o.box_),
        doubles_(o.doubles_),
        exact_(o.exact_.exchange(nullptr, std::memory_order_acq_rel)) {}
  LazyPoint& operator=(LazyPoint&& o) noexcept {
    if (this != &o) {
      key_ = o.key_;
      soup_ = o.soup_;
      box_ = o.box_;
      doubles_ = o.doubles_;
      delete exact_.exchange(o.exact_.exchange(nullptr, std::memory_order_acq_rel), std::memory_order_acq_rel);
    }
    return *this;
  }
  LazyPoint(const LazyPoint&) = delete;
  LazyPoint& operator=(const LazyPoint&) = delete;
  ~LazyPoint() { delete exact_.load(std::memory_order_acquire); }

  const PointKey& key() const { return key_; }
  bool in_soup() const { return soup_ != nullptr; }
  const Soup* soup() const { return soup_; }
  // Whether the exact coordinates are known to be doubles (an input vertex, a free point, or a
  // recipe that shows it: double_coordinates); then the box is that point. A coordinate the
  // recipe shows alone is a point interval in the box.
  bool has_doubles() const { return doubles_; }
  // Precondition: has_doubles().
  Vec3 doubles() const { return {box_.c[0].lo, box_.c[1].lo, box_.c[2].lo}; }
  const kernel::IntervalPoint3& box() const { return box_; }
  bool has_exact() const { return exact_.load(std::memory_order_acquire) != nullptr; }
  const kernel::ExactPoint3& exact() const {
    kernel::ExactPoint3* known = exact_.load(std::memory_order_acquire);
    if (known) return *known;
    auto fresh = std::make_unique<kernel::ExactPoint3>(doubles_ ? kernel::exact_point(doubles()) : exact_of(key_, *soup_));
    if (exact_.compare_exchange_strong(known, fresh.get(), std::memory_order_acq_rel, std::memory_order_acquire))
      return *fresh.release();
    return *known;  // another thread's, equal
  }

 private:
  // A box the filters can use: finite and narrow relative to its position.
  static bool tight(const kernel::IntervalPoint3& b) {
    for (const kernel::Interval& c : b.c) {
      if (!std::isfinite(c.lo) || !std::isfinite(c.hi)) return false;
      double w = c.hi - c.lo, m = std::max(std::fabs(c.lo), std::fabs(c.hi));
      if (!(w <= 0x1p-30 * m + 0x1p-900)) return false;
    }
    return true;
  }
  PointKey key_;
  const Soup* soup_;
  kernel::IntervalPoint3 box_;
  bool doubles_ = false;
  mutable std::atomic<kernel::ExactPoint3*> exact_{nullptr};
};

kernel::Sign orient2d(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, int axis);
// Its stages without exact coordinates: nullopt when only those can decide.
std::optional<kernel::Sign> orient2d_filtered(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, int axis);
kernel::Sign orient3d(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, const LazyPoint& d);
// Not perturbed: Zero when the four points are co-circular.
kernel::Sign incircle(const LazyPoint& a, const LazyPoint& b, const LazyPoint& c, const LazyPoint& d, int axis);
kernel::Sign lexicographic_compare(const LazyPoint& a, const LazyPoint& b);

// Each coordinate rounded to the nearest double: input vertices as they are, edge-plane
// crossings through short expansions when those can tell, else from the exact point.
Vec3 nearest_doubles(const LazyPoint& p);

}  // namespace csgeval::arrangement
