// Numbers distinct keys 0, 1, 2 ... in order of first insertion, for the loops that look up
// millions of points or grid cells (grid snapping, a hull's repeated points). The keys are kept
// densely in that order; the hash table (open addressing, linear probing, power-of-two capacity,
// at most half full) holds only their 32-bit numbers, so that it stays small in cache.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace csgeval::geometry {

template <class Key, class Hash>
class FlatIndex {
 public:
  static constexpr uint32_t kAbsent = ~uint32_t(0);

  explicit FlatIndex(size_t expected = 8) {
    size_t capacity = 16;
    while (capacity < 2 * expected) capacity *= 2;
    table_.assign(capacity, kAbsent);
  }

  size_t size() const { return keys_.size(); }
  const Key& key(uint32_t i) const { return keys_[i]; }
  std::vector<Key>& keys() { return keys_; }

  // The number of k, or kAbsent.
  uint32_t find(const Key& k) const {
    for (size_t i = Hash{}(k) & mask();; i = (i + 1) & mask()) {
      const uint32_t n = table_[i];
      if (n == kAbsent || keys_[n] == k) return n;
    }
  }

  // The number of k, numbering it next when it is new (then `inserted`).
  uint32_t insert(const Key& k, bool* inserted = nullptr) {
    if (2 * (keys_.size() + 1) > table_.size()) grow();
    for (size_t i = Hash{}(k) & mask();; i = (i + 1) & mask()) {
      uint32_t& n = table_[i];
      if (n == kAbsent) {
        n = uint32_t(keys_.size());
        keys_.push_back(k);
        if (inserted) *inserted = true;
        return n;
      }
      if (keys_[n] == k) {
        if (inserted) *inserted = false;
        return n;
      }
    }
  }

 private:
  size_t mask() const { return table_.size() - 1; }
  void grow() {
    table_.assign(table_.size() * 2, kAbsent);
    for (uint32_t n = 0; n < keys_.size(); ++n) {
      size_t i = Hash{}(keys_[n]) & mask();
      while (table_[i] != kAbsent) i = (i + 1) & mask();
      table_[i] = n;
    }
  }

  std::vector<uint32_t> table_;
  std::vector<Key> keys_;
};

// A 64-bit mix of three 64-bit words (the finalizer of splitmix64 between them).
inline uint64_t mix3(uint64_t a, uint64_t b, uint64_t c) {
  uint64_t h = a * 0x9E3779B97F4A7C15ull;
  h = (h ^ (h >> 29) ^ b) * 0xBF58476D1CE4E5B9ull;
  h = (h ^ (h >> 32) ^ c) * 0x94D049BB133111EBull;
  return h ^ (h >> 31);
}

}  // namespace csgeval::geometry
