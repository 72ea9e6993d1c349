// A hash table from keys to 32-bit values with open addressing (linear probing, power-of-two
// capacity, at most half full): one array of slots, no node per entry, for the loops that look
// up millions of points or grid cells (grid snapping, a hull's repeated points). Entries are
// never removed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace csgeval::geometry {

template <class Key, class Hash>
class FlatIndex {
 public:
  static constexpr size_t kAbsent = ~size_t(0);

  explicit FlatIndex(size_t expected = 8) {
    size_t capacity = 16;
    while (capacity < 2 * expected) capacity *= 2;
    slots_.resize(capacity);
  }

  size_t size() const { return size_; }

  // The slot holding k, or kAbsent.
  size_t find(const Key& k) const {
    for (size_t i = Hash{}(k) & mask();; i = (i + 1) & mask()) {
      const Slot& s = slots_[i];
      if (s.value == kEmpty) return kAbsent;
      if (s.key == k) return i;
    }
  }
  const Key& key(size_t slot) const { return slots_[slot].key; }
  uint32_t value(size_t slot) const { return slots_[slot].value; }

  // The value stored for k, storing `value` when k is new (then `inserted`).
  uint32_t insert(const Key& k, uint32_t value, bool* inserted = nullptr) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    for (size_t i = Hash{}(k) & mask();; i = (i + 1) & mask()) {
      Slot& s = slots_[i];
      if (s.value == kEmpty) {
        s = {k, value};
        ++size_;
        if (inserted) *inserted = true;
        return value;
      }
      if (s.key == k) {
        if (inserted) *inserted = false;
        return s.value;
      }
    }
  }

 private:
  static constexpr uint32_t kEmpty = ~uint32_t(0);  // not a storable value
  struct Slot {
    Key key{};
    uint32_t value = kEmpty;
  };
  size_t mask() const { return slots_.size() - 1; }
  void grow() {
    std::vector<Slot> old(slots_.size() * 2);
    old.swap(slots_);
    size_ = 0;
    for (const Slot& s : old)
      if (s.value != kEmpty) insert(s.key, s.value);
  }

  std::vector<Slot> slots_;
  size_t size_ = 0;
};

// A 64-bit mix of three 64-bit words (the finalizer of splitmix64 between them).
inline uint64_t mix3(uint64_t a, uint64_t b, uint64_t c) {
  uint64_t h = a * 0x9E3779B97F4A7C15ull;
  h = (h ^ (h >> 29) ^ b) * 0xBF58476D1CE4E5B9ull;
  h = (h ^ (h >> 32) ^ c) * 0x94D049BB133111EBull;
  return h ^ (h >> 31);
}

}  // namespace csgeval::geometry
