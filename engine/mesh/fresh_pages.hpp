// Large buffers' fresh pages, faulted in side by side. A vector of hundreds of megabytes (an
// arrangement's faces, its edge fans) is first written by one serial pass -- resize's
// construction -- and where faults are dear (a virtual machine's, as the benchmarks run in)
// most of that pass is the kernel handing out and zeroing one page per fault. Asking the
// kernel for the pages in big chunks from every thread first (madvise MADV_POPULATE_WRITE,
// Linux 5.14) takes a fraction of that; where the kernel cannot, nothing changes but the time.
#pragma once

#include <cstddef>
#include <vector>

namespace csgeval {

// Faults in the pages within [data, data + bytes) (whole pages only); small ranges are left.
void fault_in_pages(void* data, size_t bytes);

// v.resize(n), its new elements' pages faulted in first.
template <class T>
void resize_with_fresh_pages(std::vector<T>& v, size_t n) {
  if (n > v.capacity()) v.reserve(n);
  if (n > v.size()) fault_in_pages(v.data() + v.size(), (n - v.size()) * sizeof(T));
  v.resize(n);
}

}  // namespace csgeval
