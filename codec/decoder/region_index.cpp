// StreamDecoder's region index (spec/FORMAT-2.md 4.3 and 7): the rIDX chunk, the position
// rule for the chunks after it, and skip_to, which lets a client feed only the indexed
// chunks of the groups it fetched, in the order it fetched them.
#include <algorithm>
#include <string>

#include "codec/decoder/stream_decoder.h"

namespace semiwave::decoder {

swv_status StreamDecoder::handle_region_index(const format::ChunkView& chunk) {
  const std::string label = chunk_label(chunk.type);
  if (have_index_) return fail(SWV_ERROR_MALFORMED, label + ": second region index");
  if (stage_ != Stage::kLevels || last_type_ != format::kChunkBaseMesh) {
    return fail(SWV_ERROR_MALFORMED, label + ": the region index must come right after 'BASE'");
  }
  std::string why;
  format::RegionIndex index;
  if (format::parse_region_index(chunk.payload, chunk.length, header_.base_face_count,
                                 header_.levels, &index, &why) != format::FormatStatus::kOk) {
    return fail(SWV_ERROR_MALFORMED, label + ": " + why);
  }
  // Offsets from the sizes: the indexed chunks follow the index back to back.
  std::vector<uint64_t> offsets(index.chunks.size() + 1);
  offsets[0] = unit_offset_ + chunk.total_size;
  for (size_t i = 0; i < index.chunks.size(); ++i) {
    offsets[i + 1] = offsets[i] + index.chunks[i].size;
  }
  indexed_fed_.assign(index.chunks.size(), 0);
  region_index_ = std::move(index);
  chunk_offsets_ = std::move(offsets);
  next_indexed_ = 0;
  index_chunk_number_ = chunk_index_;
  have_index_ = true;
  return SWV_OK;
}

swv_status StreamDecoder::check_indexed_position(const format::ChunkView& chunk) {
  if (next_indexed_ < region_index_.chunks.size()) {
    const format::IndexedChunk& c = region_index_.chunks[next_indexed_];
    if (indexed_fed_[next_indexed_]) {
      return fail(SWV_ERROR_MALFORMED,
                  chunk_label(chunk.type) + " at the offset of indexed chunk " +
                      std::to_string(next_indexed_) + ", which was fed already");
    }
    if (chunk.type != format::kChunkLayer || chunk.total_size != c.size) {
      return fail(SWV_ERROR_MALFORMED,
                  chunk_label(chunk.type) + " of " + std::to_string(chunk.total_size) +
                      " bytes where the region index has 'LAYR' chunk " +
                      std::to_string(next_indexed_) + " of " + std::to_string(c.size) + " bytes");
    }
    return SWV_OK;
  }
  if (chunk.type != format::kChunkEnd) {
    return fail(SWV_ERROR_MALFORMED, chunk_label(chunk.type) +
                                         ": after the region index's last chunk only 'DONE' "
                                         "may follow");
  }
  return SWV_OK;
}

swv_status StreamDecoder::skip_to(uint64_t offset) {
  if (error_ != SWV_OK) return error_;
  // A caller's bug, not the stream's: not sticky.
  if (!have_index_ || !pending_.empty() || stage_ == Stage::kDone) {
    return SWV_ERROR_INVALID_ARGUMENT;
  }
  const auto it = std::lower_bound(chunk_offsets_.begin(), chunk_offsets_.end(), offset);
  if (it == chunk_offsets_.end() || *it != offset) return SWV_ERROR_INVALID_ARGUMENT;
  const auto target = static_cast<size_t>(it - chunk_offsets_.begin());
  if (target < indexed_fed_.size() && indexed_fed_[target]) return SWV_ERROR_INVALID_ARGUMENT;
  if (offset > limits_.max_stream_bytes) {
    return fail(SWV_ERROR_LIMIT_EXCEEDED, "skip to byte " + std::to_string(offset) +
                                              " beyond max_stream_bytes (" +
                                              std::to_string(limits_.max_stream_bytes) + ")");
  }
  next_indexed_ = target;
  chunk_index_ = index_chunk_number_ + 1 + static_cast<uint32_t>(next_indexed_);
  bytes_fed_ = offset;
  unit_offset_ = offset;
  return SWV_OK;
}

}  // namespace semiwave::decoder
