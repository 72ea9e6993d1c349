// Ranks of flagged items, found side by side: the items are cut into fixed blocks, each block's
// flags counted in parallel, the counts summed in order, then each block visited in parallel with
// the number of flagged items before it. The blocks do not depend on the thread count, so
// neither does anything built from the ranks (packed arrays, renumberings).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace csgeval {

inline constexpr size_t kScanBlock = size_t(1) << 14;

// The number of set flags before each block, found once: the total sizes an output before the
// blocks are visited.
class FlagRanks {
 public:
  explicit FlagRanks(std::span<const char> flags)
      : flags_(flags), rank_((flags.size() + kScanBlock - 1) / kScanBlock + 1, 0) {
    tbb::parallel_for(size_t(0), rank_.size() - 1, [&](size_t b) {
      const size_t begin = b * kScanBlock, end = std::min(flags_.size(), begin + kScanBlock);
      rank_[b + 1] = size_t(std::count_if(flags_.begin() + begin, flags_.begin() + end, [](char f) { return f != 0; }));
    });
    for (size_t b = 0; b + 1 < rank_.size(); ++b) rank_[b + 1] += rank_[b];
  }
  size_t total() const { return rank_.back(); }
  // visit(begin, end, rank) for each block [begin, end), side by side, rank being the number of
  // set flags before `begin`.
  template <class Visit>
  void visit(Visit visit) const {
    tbb::parallel_for(size_t(0), rank_.size() - 1, [&](size_t b) {
      const size_t begin = b * kScanBlock;
      visit(begin, std::min(flags_.size(), begin + kScanBlock), rank_[b]);
    });
  }

 private:
  std::span<const char> flags_;
  std::vector<size_t> rank_;  // rank_[b]: set flags before block b; the last, all of them
};

// FlagRanks(flags).visit(visit); returns the number of set flags.
template <class Visit>
size_t scan_flags(std::span<const char> flags, Visit visit) {
  const FlagRanks ranks(flags);
  ranks.visit(visit);
  return ranks.total();
}

// make(i) for each set flag i, in index order (counted, then placed side by side).
template <class Make>
auto pack_flagged(std::span<const char> flags, Make make) {
  const FlagRanks ranks(flags);
  std::vector<decltype(make(size_t(0)))> out(ranks.total());
  ranks.visit([&](size_t begin, size_t end, size_t rank) {
    for (size_t i = begin; i < end; ++i)
      if (flags[i]) out[rank++] = make(i);
  });
  return out;
}

}  // namespace csgeval
