// Live and peak bytes of every operator new in the CLI (the replacement operators in
// heap_counter.cpp), so benchmarks can report a decoder's peak memory exactly instead of
// reading the resident set, which the allocator's reuse of freed pages blurs. zstd's
// malloc-ed context (fixed size, about 100 KiB) is not counted.
#pragma once

#include <cstddef>

namespace semiwave::cli {

size_t heap_live_bytes();
size_t heap_peak_bytes();
// Makes the peak the current live size.
void heap_reset_peak();

}  // namespace semiwave::cli
