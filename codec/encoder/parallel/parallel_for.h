// The encoder's threads: independent work items (tiles, charts, base faces, cells) run on up to
// N threads. Items are handed out in increasing order from one counter, and each item writes
// only its own outputs, so results do not depend on the thread count; callers merge per-item
// results in item order (deterministic reductions).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "codec/common/status.h"

namespace semiwave::parallel {

// All cores (std::thread::hardware_concurrency, at least 1).
inline int hardware_threads() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Threads to use for `requested` (0: all cores), never more than `items`, at least 1.
inline int resolve_threads(int requested, size_t items) {
  const int wanted = requested > 0 ? requested : hardware_threads();
  return static_cast<int>(
      std::max<size_t>(1, std::min<size_t>(static_cast<size_t>(wanted), items)));
}

// Called after items complete with the number done so far (under a lock, from any worker).
using ItemProgress = std::function<void(size_t done, size_t total)>;

// Progress of a stage's steps: `step` names the work ("tiles", "level 2 regions"), `done` of
// `total` items.
using StepProgress = std::function<void(const std::string& step, size_t done, size_t total)>;

// What a stage needs to run its items: the thread count (0: all cores) and a progress report.
struct Options {
  int threads = 1;
  StepProgress progress;  // may be empty; called from any worker, one call at a time

  ItemProgress progress_for(std::string step) const {
    if (!progress) return {};
    return [report = progress, name = std::move(step)](size_t done, size_t total) {
      report(name, done, total);
    };
  }
};

// Runs body(i) for every i in [0, count) on resolve_threads(threads, count) threads, the caller's
// included. Returns the error of the lowest failing item (every item below it has run, since
// items are taken in order; items after a failure are skipped), so the result is the same for
// any thread count. A body must not throw.
inline Status parallel_for(size_t count, int threads, const std::function<Status(size_t)>& body,
                           const ItemProgress& progress = {}) {
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::vector<Status> errors;  // (item, status) of failures, merged below
  std::vector<size_t> error_items;
  std::mutex lock;
  size_t done = 0;
  auto work = [&] {
    for (;;) {
      if (failed.load(std::memory_order_relaxed)) return;
      const size_t i = next.fetch_add(1);
      if (i >= count) return;
      Status s = body(i);
      std::lock_guard<std::mutex> guard(lock);
      if (!s.is_ok()) {
        errors.push_back(std::move(s));
        error_items.push_back(i);
        failed = true;
      }
      ++done;
      if (progress) progress(done, count);
    }
  };
  const int n = resolve_threads(threads, count);
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(n - 1));
  for (int t = 1; t < n; ++t) {
    try {
      pool.emplace_back(work);
    } catch (...) {  // no thread to be had: the others (and this one) take its items
      break;
    }
  }
  work();
  for (std::thread& t : pool) t.join();
  if (errors.empty()) return Status::ok();
  const size_t first = static_cast<size_t>(
      std::min_element(error_items.begin(), error_items.end()) - error_items.begin());
  return errors[first];
}

}  // namespace semiwave::parallel
