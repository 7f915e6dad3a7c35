// Stable sort of edge records by their 64-bit key (lower vertex << 32 | higher vertex), the
// step that groups a mesh's triangle sides into edges in repair and report. A counting sort by
// the lower vertex, then each vertex's few records by the higher one: linear in the records
// plus the vertices, where a comparison sort of the 3F records took a sixth of reading a
// 1.2M-triangle scan.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace semiwave::mesh_internal {

// Reorders `records` (each with a `uint64_t key`) exactly as std::stable_sort by key would.
// Precondition: every key's lower vertex (key >> 32) is below `vertex_count`.
// Cost: O(records + vertex_count) time, one extra copy of the records and vertex_count + 1
// counters of memory.
template <typename Record>
void stable_sort_by_edge_key(std::vector<Record>* records, size_t vertex_count) {
  std::vector<uint32_t> start(vertex_count + 1, 0);
  for (const Record& r : *records) ++start[(r.key >> 32) + 1];
  for (size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<Record> sorted(records->size());
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (const Record& r : *records) sorted[fill[r.key >> 32]++] = r;
  }
  // Within one lower vertex: by key (the higher vertex), stable; a vertex has a handful of
  // records, except in fans of very high valence, which take the library's sort.
  constexpr uint32_t kInsertionLimit = 32;
  for (size_t v = 0; v < vertex_count; ++v) {
    Record* first = sorted.data() + start[v];
    Record* last = sorted.data() + start[v + 1];
    if (last - first <= 1) continue;
    if (static_cast<uint32_t>(last - first) > kInsertionLimit) {
      std::stable_sort(first, last, [](const Record& a, const Record& b) { return a.key < b.key; });
      continue;
    }
    for (Record* i = first + 1; i < last; ++i) {
      const Record r = *i;
      Record* j = i;
      for (; j > first && (j - 1)->key > r.key; --j) *j = *(j - 1);
      *j = r;
    }
  }
  records->swap(sorted);
}

}  // namespace semiwave::mesh_internal
