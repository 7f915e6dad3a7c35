#include "tools/semiwave/region_fetch.h"

#include <algorithm>
#include <string>

#include "format/byte_io.h"
#include "format/container.h"

namespace semiwave::cli {

bool region_box_meets(const swv_region_info& r, const double lo[3], const double hi[3]) {
  for (int k = 0; k < 3; ++k) {
    if (r.bbox_max[k] < lo[k] || r.bbox_min[k] > hi[k]) return false;
  }
  return true;
}

Status fetch_regions(const std::vector<uint8_t>& stream,
                     const std::function<bool(const swv_region_info&)>& select, Decoder* d,
                     RegionFetch* out, bool halo, int halo_levels_left_out) {
  *out = RegionFetch{};
  auto refused = [&](const std::string& what) {
    return Status(StatusCode::kMalformedInput, what + ": " + d->error_message());
  };
  auto fetch = [&](uint64_t begin, uint64_t end) {
    out->ranges.emplace_back(begin, end);
    out->bytes_fetched += end - begin;
    return d->feed(stream.data() + begin, end - begin);
  };
  // Up to the region index, a chunk at a time (a client reads each chunk's 8-byte header to
  // learn its length): preamble, HEAD, BASE and whatever sits between them.
  uint64_t pos = format::kPreambleSize;
  if (stream.size() < pos || fetch(0, pos) != SWV_OK) return refused("preamble");
  swv_region_index_info index;
  while (d->region_index(&index) != SWV_OK) {
    if (pos + format::kChunkHeaderSize > stream.size()) {
      return Status(StatusCode::kMalformedInput, "stream ends before its region index");
    }
    const uint32_t type = format::load_u32(&stream[pos]);
    if (d->levels_ready() > 0 && type != format::kChunkRegionIndex) {
      return Status(StatusCode::kUnsupportedFormat,
                    "no region index after the base mesh (encode with --format 2 --regions N)");
    }
    const uint64_t end = pos + format::kChunkOverhead + format::load_u32(&stream[pos + 4]);
    if (end > stream.size()) return Status(StatusCode::kMalformedInput, "stream truncated");
    if (fetch(pos, end) != SWV_OK) return refused("before the region index");
    pos = end;
  }
  out->region_count = index.region_count;
  std::vector<bool> wanted(index.region_count), in_halo(index.region_count, false);
  std::vector<uint32_t> stopped(index.region_count, 0);  // per halo region: levels left out
  std::vector<swv_region_info> infos(index.region_count);
  for (uint32_t r = 0; r < index.region_count; ++r) {
    if (d->region(r, &infos[r]) != SWV_OK) return refused("region " + std::to_string(r));
    wanted[r] = select(infos[r]);
  }
  if (halo) {
    std::vector<float> xyz;
    std::vector<uint32_t> base;
    if (d->mesh(0, &xyz, &base) != SWV_OK) return refused("base mesh");
    std::vector<bool> near(xyz.size() / 3, false);
    for (uint32_t r = 0; r < index.region_count; ++r) {
      for (size_t i = 3 * size_t{infos[r].first_face};
           wanted[r] && i < 3 * size_t{infos[r].first_face + infos[r].face_count}; ++i) {
        near[base[i]] = true;
      }
    }
    for (uint32_t r = 0; r < index.region_count; ++r) {
      for (size_t i = 3 * size_t{infos[r].first_face};
           !wanted[r] && i < 3 * size_t{infos[r].first_face + infos[r].face_count}; ++i) {
        if (near[base[i]]) wanted[r] = true, in_halo[r] = true, ++out->halo_regions;
      }
    }
  }
  for (uint32_t r = 0; r < index.region_count; ++r) {
    if (wanted[r]) out->selected.push_back(r);
  }
  // Levels 1 .. J - halo_levels_left_out, as a bit set.
  const int halo_finest = d->level_count() - 1 - std::max(0, halo_levels_left_out);
  const uint32_t halo_levels = halo_finest >= 1 ? (uint32_t{2} << halo_finest) - 2 : 0;
  for (uint32_t i = 0; i < index.chunk_count; ++i) {
    swv_indexed_chunk c;
    if (d->indexed_chunk(i, &c) != SWV_OK) return refused("indexed chunk " + std::to_string(i));
    if (!wanted[c.region]) continue;
    if (c.offset + c.size > stream.size()) break;  // a cut file: keep what arrived
    if (in_halo[c.region] && halo_levels_left_out > 0) {
      // A level's planes go in order: once a chunk of a halo region is left out, so are the
      // later chunks of that region refining any of its levels.
      if ((c.levels & ~halo_levels) != 0 || (c.levels & stopped[c.region]) != 0) {
        stopped[c.region] |= c.levels;
        continue;
      }
    }
    if (d->skip_to(c.offset) != SWV_OK || fetch(c.offset, c.offset + c.size) != SWV_OK) {
      return refused("indexed chunk " + std::to_string(i));
    }
  }
  if (index.end_offset + format::kChunkOverhead <= stream.size()) {
    if (d->skip_to(index.end_offset) != SWV_OK ||
        fetch(index.end_offset, index.end_offset + format::kChunkOverhead) != SWV_OK ||
        d->finish() != SWV_OK) {
      return refused("end chunk");
    }
    out->complete = true;
  }
  return Status::ok();
}

}  // namespace semiwave::cli
