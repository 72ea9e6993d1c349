#include "engine/mesh/fresh_pages.hpp"

#include <sys/mman.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>

namespace csgeval {

void fault_in_pages(void* data, size_t bytes) {
  // Under this, the faults cost little against what the caller does with the memory.
  constexpr size_t kWorthIt = size_t(16) << 20;
  constexpr size_t kChunk = size_t(8) << 20;
  if (bytes < kWorthIt) return;
#ifdef MADV_POPULATE_WRITE
  static const uintptr_t page = uintptr_t(sysconf(_SC_PAGESIZE));
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + page - 1) & ~(page - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(page - 1);
  if (end <= begin) return;
  tbb::parallel_for(size_t(0), (end - begin + kChunk - 1) / kChunk, [&](size_t i) {
    const uintptr_t from = begin + i * kChunk, to = std::min(end, from + kChunk);
    // (A refusal -- an older kernel, no memory to spare yet -- leaves the pages to fault one by one.)
    madvise(reinterpret_cast<void*>(from), to - from, MADV_POPULATE_WRITE);
  });
#else
  (void)data;
#endif
}

}  // namespace csgeval
