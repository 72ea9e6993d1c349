// A sparse integer vector indexed by operand: a cell's winding numbers, or the jump of the
// winding numbers across a face (Zhou et al. 2016, 3.1: w_i per operand i). Entries sorted by
// operand, no zeros, so that equal vectors compare equal.
#pragma once

#include <algorithm>
#include <climits>
#include <cstdint>
#include <span>
#include <vector>

namespace csgeval::arrangement {

class WindingVector {
 public:
  struct Entry {  // (operand, value); trivial, so that it can live in the union below
    uint32_t first;
    int32_t second;
    friend bool operator==(const Entry&, const Entry&) = default;
    friend bool operator<(const Entry& a, const Entry& b) {
      return a.first != b.first ? a.first < b.first : a.second < b.second;
    }
  };

  WindingVector() = default;
  WindingVector(const WindingVector& o) { assign(o.data(), o.size_); }
  WindingVector(WindingVector&& o) noexcept { take(o); }
  WindingVector& operator=(const WindingVector& o) {
    if (this != &o) assign(o.data(), o.size_);
    return *this;
  }
  WindingVector& operator=(WindingVector&& o) noexcept {
    if (this != &o) {
      release();
      take(o);
    }
    return *this;
  }
  ~WindingVector() { release(); }

  static WindingVector unit(uint32_t operand, int32_t value) {
    WindingVector w;
    if (value != 0) w.inline_[w.size_++] = {operand, value};
    return w;
  }

  int32_t operator[](uint32_t operand) const {
    for (const Entry& e : entries())
      if (e.first == operand) return e.second;
    return 0;
  }
  bool is_zero() const { return size_ == 0; }
  std::span<const Entry> entries() const { return {data(), size_}; }

  // *this + scale * other
  void add(const WindingVector& other, int32_t scale = 1) {
    if (other.size_ == 0) return;
    if (other.size_ == 1) {  // the common case: one operand, in place
      add_entry(other.data()[0].first, scale * other.data()[0].second);
      return;
    }
    std::vector<Entry> out;
    out.reserve(size_ + other.size_);
    const Entry *a = data(), *b = other.data();
    uint32_t i = 0, j = 0;
    while (i < size_ || j < other.size_) {
      if (j == other.size_ || (i < size_ && a[i].first < b[j].first)) {
        out.push_back(a[i++]);
      } else if (i == size_ || b[j].first < a[i].first) {
        if (scale != 0) out.push_back({b[j].first, scale * b[j].second});
        ++j;
      } else {
        int32_t v = a[i].second + scale * b[j].second;
        if (v != 0) out.push_back({a[i].first, v});
        ++i;
        ++j;
      }
    }
    assign(out.data(), uint32_t(out.size()));
  }
  void add_entry(uint32_t operand, int32_t value) {
    Entry* d = data();
    Entry* it = std::lower_bound(d, d + size_, Entry{operand, INT32_MIN});
    if (it != d + size_ && it->first == operand) {
      it->second += value;
      if (it->second == 0) {
        std::copy(it + 1, d + size_, it);
        --size_;
      }
    } else if (value != 0) {
      size_t at = size_t(it - d);
      reserve(size_ + 1);
      d = data();
      std::copy_backward(d + at, d + size_, d + size_ + 1);
      d[at] = {operand, value};
      ++size_;
    }
  }
  // Whether a * this + b * other == 0 for the signs a, b: same_sign means a == b. (No copy.)
  bool cancels(const WindingVector& other, bool same_sign) const {
    if (size_ != other.size_) return false;
    const Entry *a = data(), *b = other.data();
    for (uint32_t i = 0; i < size_; ++i)
      if (a[i].first != b[i].first || a[i].second != (same_sign ? -b[i].second : b[i].second)) return false;
    return true;
  }

  friend bool operator==(const WindingVector& a, const WindingVector& b) {
    return a.size_ == b.size_ && std::equal(a.data(), a.data() + a.size_, b.data());
  }

 private:
  // Two entries inline (most faces and cells carry one or two operands, and an arrangement
  // holds one vector per face: 24 bytes each, no heap); more on the heap.
  static constexpr uint32_t kInline = 2;

  const Entry* data() const { return capacity_ > kInline ? heap_ : inline_; }
  Entry* data() { return capacity_ > kInline ? heap_ : inline_; }
  void release() {
    if (capacity_ > kInline) delete[] heap_;
    capacity_ = kInline;
    size_ = 0;
  }
  void take(WindingVector& o) {
    size_ = o.size_;
    capacity_ = o.capacity_;
    if (capacity_ > kInline)
      heap_ = o.heap_;
    else
      std::copy(o.inline_, o.inline_ + size_, inline_);
    o.capacity_ = kInline;
    o.size_ = 0;
  }
  void reserve(uint32_t n) {
    if (n <= capacity_) return;
    uint32_t cap = std::max(n, 2 * capacity_);
    Entry* fresh = new Entry[cap];
    std::copy(data(), data() + size_, fresh);
    if (capacity_ > kInline) delete[] heap_;
    heap_ = fresh;
    capacity_ = cap;
  }
  void assign(const Entry* from, uint32_t n) {
    if (n > capacity_) {
      size_ = 0;  // nothing to keep
      reserve(n);
    }
    std::copy(from, from + n, data());
    size_ = n;
  }

  uint32_t size_ = 0, capacity_ = kInline;
  union {
    Entry inline_[kInline];
    Entry* heap_;
  };
};

}  // namespace csgeval::arrangement
