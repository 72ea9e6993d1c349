// A sparse integer vector indexed by operand: a cell's winding numbers, or the jump of the
// winding numbers across a face (Zhou et al. 2016, 3.1: w_i per operand i). Entries sorted by
// operand, no zeros, so that equal vectors compare equal.
#pragma once

#include <algorithm>
#include <climits>
#include <cstdint>
#include <utility>

// GCC 12 misreads boost's inline-buffer copies as overreads (-Wstringop-overread).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-overread"
#include <boost/container/small_vector.hpp>
#pragma GCC diagnostic pop

namespace csgeval::arrangement {

class WindingVector {
 public:
  using Entry = std::pair<uint32_t, int32_t>;  // (operand, value)
  // Inline room for two operands: most faces and cells carry one or two, and an arrangement
  // copies one vector per face, so they must not each cost a heap allocation.
  using Entries = boost::container::small_vector<Entry, 2>;

  WindingVector() = default;
  static WindingVector unit(uint32_t operand, int32_t value) {
    WindingVector w;
    if (value != 0) w.entries_.push_back({operand, value});
    return w;
  }

  int32_t operator[](uint32_t operand) const {
    for (const Entry& e : entries_)
      if (e.first == operand) return e.second;
    return 0;
  }
  bool is_zero() const { return entries_.empty(); }
  const Entries& entries() const { return entries_; }

  // *this + scale * other
  void add(const WindingVector& other, int32_t scale = 1) {
    if (other.entries_.empty()) return;
    if (other.entries_.size() == 1) {  // the common case: one operand, in place
      add_entry(other.entries_[0].first, scale * other.entries_[0].second);
      return;
    }
    Entries out;
    out.reserve(entries_.size() + other.entries_.size());
    size_t i = 0, j = 0;
    while (i < entries_.size() || j < other.entries_.size()) {
      if (j == other.entries_.size() || (i < entries_.size() && entries_[i].first < other.entries_[j].first)) {
        out.push_back(entries_[i++]);
      } else if (i == entries_.size() || other.entries_[j].first < entries_[i].first) {
        out.push_back({other.entries_[j].first, scale * other.entries_[j].second});
        ++j;
      } else {
        int32_t v = entries_[i].second + scale * other.entries_[j].second;
        if (v != 0) out.push_back({entries_[i].first, v});
        ++i;
        ++j;
      }
    }
    entries_ = std::move(out);
  }
  void add_entry(uint32_t operand, int32_t value) {
    auto it = std::lower_bound(entries_.begin(), entries_.end(), Entry{operand, INT32_MIN});
    if (it != entries_.end() && it->first == operand) {
      it->second += value;
      if (it->second == 0) entries_.erase(it);
    } else if (value != 0) {
      entries_.insert(it, {operand, value});
    }
  }
  // Whether a * this + b * other == 0 for the signs a, b: same_sign means a == b. (No copy.)
  bool cancels(const WindingVector& other, bool same_sign) const {
    if (entries_.size() != other.entries_.size()) return false;
    for (size_t i = 0; i < entries_.size(); ++i)
      if (entries_[i].first != other.entries_[i].first ||
          entries_[i].second != (same_sign ? -other.entries_[i].second : other.entries_[i].second))
        return false;
    return true;
  }
  WindingVector negated() const {
    WindingVector w = *this;
    for (Entry& e : w.entries_) e.second = -e.second;
    return w;
  }

  friend bool operator==(const WindingVector&, const WindingVector&) = default;

 private:
  Entries entries_;
};

}  // namespace csgeval::arrangement
