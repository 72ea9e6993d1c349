// Process-wide allocator settings for a batch evaluation: glibc returns freed memory at the top
// of the heap to the system and serves large blocks with fresh mmap pages, so every phase of an
// arrangement that allocates its arrays anew pays for page faults again (about a tenth of a
// boolean's time). Keeping freed memory for reuse trades a higher resident size after the peak
// for that. Call once, at the start of main.
#pragma once

namespace csgeval {

void tune_allocator_for_batch_work();

}  // namespace csgeval
