// A region stream fed as a viewer fetching by HTTP range would (spec/FORMAT-2.md 4.3): the
// stream up to the end of its region index, then only the indexed chunks of the regions it
// selects, each after Decoder::skip_to, then DONE. The bytes it skips are never read.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "codec/common/status.h"
#include "codec/decoder/semiwave_decoder.hpp"

namespace semiwave::cli {

struct RegionFetch {
  uint32_t region_count = 0;
  std::vector<uint32_t> selected;                     // regions fetched, ascending
  uint32_t halo_regions = 0;                          // of them, added as the halo
  std::vector<std::pair<uint64_t, uint64_t>> ranges;  // byte ranges read, [begin, end)
  uint64_t bytes_fetched = 0;                         // their total
  bool complete = false;                              // DONE was fed
};

// Feeds `d` (fresh) from `stream` with the regions whose info `select` accepts, and with
// `halo` also every region sharing a base vertex with them (the neighbours whose coefficients
// the selected regions' boundary vertices and stencils need for the full stream's quality
// there). Fails with kUnsupportedFormat for a stream without a region index, kMalformedInput
// when the decoder refuses a byte (its message included).
//
// `halo_levels_left_out` (with `halo`): a halo region's chunks that refine any of the finest
// `halo_levels_left_out` levels are not fetched (the region's own finest level reads its
// neighbours' coarser levels through the stencils; only its boundary vertices owned by a neighbour
// miss their finest details). 0: all of them, the full stream's quality in the selected regions
// exactly.
Status fetch_regions(const std::vector<uint8_t>& stream,
                     const std::function<bool(const swv_region_info&)>& select, Decoder* d,
                     RegionFetch* out, bool halo = false, int halo_levels_left_out = 0);

// Whether region r's box meets the box [lo, hi] (closed boxes).
bool region_box_meets(const swv_region_info& r, const double lo[3], const double hi[3]);

}  // namespace semiwave::cli
