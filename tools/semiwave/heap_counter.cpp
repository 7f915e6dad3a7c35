#include "tools/semiwave/heap_counter.h"

#include <malloc.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace semiwave::cli {
namespace {

// Never written while off, so the threads only share it read-only; the counters on lines of
// their own. Signed: a block from before the start freed after it lowers `live` below zero.
alignas(64) std::atomic<bool> counting{false};
alignas(64) std::atomic<int64_t> live{0};
alignas(64) std::atomic<int64_t> peak{0};

void* counted(void* p) {
  if (p == nullptr || !counting.load(std::memory_order_relaxed)) return p;
  const auto size = static_cast<int64_t>(malloc_usable_size(p));
  const int64_t now = live.fetch_add(size, std::memory_order_relaxed) + size;
  int64_t old = peak.load(std::memory_order_relaxed);
  while (now > old && !peak.compare_exchange_weak(old, now, std::memory_order_relaxed)) {
  }
  return p;
}

void* allocate(size_t size) {
  void* p = counted(std::malloc(size == 0 ? 1 : size));
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void* allocate_aligned(size_t size, std::align_val_t align) {
  void* p = nullptr;
  const size_t a =
      static_cast<size_t>(align) < sizeof(void*) ? sizeof(void*) : static_cast<size_t>(align);
  if (posix_memalign(&p, a, size == 0 ? 1 : size) != 0) throw std::bad_alloc();
  return counted(p);
}

void release(void* p) {
  if (p == nullptr) return;
  if (counting.load(std::memory_order_relaxed)) {
    live.fetch_sub(static_cast<int64_t>(malloc_usable_size(p)), std::memory_order_relaxed);
  }
  std::free(p);
}

}  // namespace

void heap_count_start() { counting.store(true); }
// Modulo 2^64, so differences of these are right even when `live` went below zero.
size_t heap_live_bytes() { return static_cast<size_t>(live.load(std::memory_order_relaxed)); }
size_t heap_peak_bytes() { return static_cast<size_t>(peak.load(std::memory_order_relaxed)); }
void heap_reset_peak() { peak.store(live.load(std::memory_order_relaxed)); }

}  // namespace semiwave::cli

using semiwave::cli::allocate;
using semiwave::cli::allocate_aligned;
using semiwave::cli::release;

void* operator new(size_t size) { return allocate(size); }
void* operator new[](size_t size) { return allocate(size); }
void* operator new(size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(size_t size, std::align_val_t align) { return allocate_aligned(size, align); }
void* operator new[](size_t size, std::align_val_t align) { return allocate_aligned(size, align); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, size_t) noexcept { release(p); }
void operator delete[](void* p, size_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, size_t, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
