// Live and peak bytes of every operator new in the CLI (the replacement operators in
// heap_counter.cpp), so benchmarks can report a decoder's peak memory exactly instead of
// reading the resident set, which the allocator's reuse of freed pages blurs. zstd's
// malloc-ed context (fixed size, about 100 KiB) is not counted. Counting is off until
// heap_count_start (bench-decode turns it on): every count is two atomic read-modify-writes on
// shared counters, and the encoder's threads allocating at once made 2 threads slower than 1.
#pragma once

#include <cstddef>

namespace semiwave::cli {

// Counts every operator new and delete from now on (blocks allocated before and freed later
// lower the live count: live and peak are meaningful as differences, which is how they are used).
void heap_count_start();
size_t heap_live_bytes();
size_t heap_peak_bytes();
// Makes the peak the current live size.
void heap_reset_peak();

}  // namespace semiwave::cli
