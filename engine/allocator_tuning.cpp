#include "engine/allocator_tuning.hpp"

#include <malloc.h>

namespace csgeval {

void tune_allocator_for_batch_work() {
#ifdef M_TRIM_THRESHOLD
  mallopt(M_MMAP_THRESHOLD, 32 << 20);   // blocks up to 32 MiB (glibc's maximum) from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);    // keep up to 1 GiB of freed heap
  mallopt(M_TOP_PAD, 64 << 20);          // grow the heap in 64 MiB steps
#endif
}

}  // namespace csgeval
