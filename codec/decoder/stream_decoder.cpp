#include "codec/decoder/stream_decoder.h"

#include <zstd.h>

#include <algorithm>
#include <string>

#include "codec/decoder/coefficient_frame.h"
#include "codec/decoder/draco_base_mesh.h"
#include "codec/decoder/region_ranges.h"

namespace semiwave::decoder {

swv_limits resolve_limits(const swv_limits* limits) {
  swv_limits out;
  swv_limits_default(&out);
  if (limits == nullptr) return out;
  if (limits->max_stream_bytes) out.max_stream_bytes = limits->max_stream_bytes;
  if (limits->max_chunk_bytes) out.max_chunk_bytes = limits->max_chunk_bytes;
  if (limits->max_vertices) out.max_vertices = limits->max_vertices;
  if (limits->max_faces) out.max_faces = limits->max_faces;
  if (limits->max_levels)
    out.max_levels = std::min<uint32_t>(limits->max_levels, format::kMaxLevels);
  return out;
}

StreamDecoder::StreamDecoder(const swv_limits& limits) : limits_(limits) {}

StreamDecoder::~StreamDecoder() { ZSTD_freeDCtx(zstd_); }

swv_status StreamDecoder::fail(swv_status code, const std::string& what) {
  error_ = code;
  error_message_ = what;
  pending_.clear();
  pending_.shrink_to_fit();
  return code;
}

std::string StreamDecoder::chunk_label(uint32_t type) const {
  std::string s =
      "chunk #" + std::to_string(chunk_index_) + " '" + format::chunk_type_name(type) + "'";
  if (label_level_ >= 0) s += " (level " + std::to_string(label_level_) + ")";
  return s + " at byte " + std::to_string(unit_offset_);
}

swv_status StreamDecoder::feed(const uint8_t* data, size_t size) {
  if (error_ != SWV_OK) return error_;
  if (size == 0) return SWV_OK;
  if (data == nullptr) return SWV_ERROR_INVALID_ARGUMENT;  // caller's bug: not sticky
  const swv_status s = feed_units(data, size);
  // Format 2.0: the units these bytes completed are applied once, whatever their number
  // (also when a later chunk failed: the units before it stay).
  if (layered_ && dirty_from_ <= finest_received_) {
    const swv_status r = resynthesize();
    if (s == SWV_OK) return r;
  }
  return s;
}

swv_status StreamDecoder::feed_units(const uint8_t* data, size_t size) {
  if (size > limits_.max_stream_bytes - bytes_fed_) {
    return fail(SWV_ERROR_LIMIT_EXCEEDED, "stream longer than max_stream_bytes (" +
                                              std::to_string(limits_.max_stream_bytes) + ")");
  }
  size_t used = 0, needed = 0;
  // Complete the unit whose first bytes arrived earlier, a few bytes at a time (the header
  // first, then exactly the rest of the chunk): pending_ never exceeds one chunk.
  while (!pending_.empty() && size > 0) {
    if (swv_status s = step(pending_.data(), pending_.size(), &used, &needed)) return s;
    if (used == 0) {
      const size_t take = std::min(needed - pending_.size(), size);
      pending_.insert(pending_.end(), data, data + take);
      data += take;
      size -= take;
      bytes_fed_ += take;
      if (swv_status s = step(pending_.data(), pending_.size(), &used, &needed)) return s;
    }
    if (used != 0) pending_.clear();
  }
  while (size > 0) {
    if (stage_ == Stage::kDone) {
      return fail(SWV_ERROR_TRAILING_DATA, std::to_string(size) +
                                               " bytes after the end chunk, at byte " +
                                               std::to_string(bytes_fed_));
    }
    if (swv_status s = step(data, size, &used, &needed)) return s;
    if (used == 0) {
      pending_.assign(data, data + size);  // size < needed <= one chunk
      bytes_fed_ += size;
      return SWV_OK;
    }
    data += used;
    size -= used;
    bytes_fed_ += used;
  }
  return SWV_OK;
}

swv_status StreamDecoder::finish() {
  if (error_ != SWV_OK) return error_;
  if (stage_ == Stage::kDone) return SWV_OK;
  std::string where = pending_.empty()
                          ? "before chunk #" + std::to_string(chunk_index_)
                          : "inside " + std::string(stage_ == Stage::kPreamble
                                                        ? "the preamble"
                                                        : "chunk #" + std::to_string(chunk_index_));
  return fail(SWV_ERROR_TRUNCATED, "stream truncated after " + std::to_string(bytes_fed_) +
                                       " bytes (" + where + "); " + std::to_string(levels_ready()) +
                                       " levels complete");
}

swv_status StreamDecoder::step(const uint8_t* data, size_t size, size_t* used, size_t* needed) {
  *used = 0;
  if (stage_ == Stage::kPreamble) {
    switch (format::parse_preamble(data, size, &preamble_)) {
      case format::FormatStatus::kOk:
        *used = format::kPreambleSize;
        unit_offset_ = format::kPreambleSize;
        layered_ = preamble_.major == format::kLayeredMajorVersion;
        stage_ = Stage::kHeader;
        return SWV_OK;
      case format::FormatStatus::kNeedMoreData:
        *needed = format::kPreambleSize;
        return SWV_OK;
      case format::FormatStatus::kNotAStream:
        return fail(
            SWV_ERROR_NOT_A_STREAM,
            "not a Semiwave stream (it must start with the bytes 53 57 56 1A, \"SWV\\x1A\")");
      case format::FormatStatus::kUnsupportedVersion:
        return fail(SWV_ERROR_UNSUPPORTED_VERSION,
                    "format major version " + std::to_string(preamble_.major) +
                        " not supported (this decoder reads major versions 1 and 2)");
      default:
        return fail(SWV_ERROR_MALFORMED, "reserved preamble bytes are not zero");
    }
  }
  format::ChunkView chunk;
  const format::FormatStatus framing =
      format::parse_chunk(data, size, limits_.max_chunk_bytes, &chunk);
  // A LEVL chunk's message names the level it should hold, even when its bytes are corrupt.
  label_level_ = chunk.type == format::kChunkLevel && stage_ == Stage::kLevels &&
                         levels_ready() <= header_.levels
                     ? levels_ready()
                     : -1;
  switch (framing) {
    case format::FormatStatus::kNeedMoreData:
      *needed = size < format::kChunkHeaderSize ? format::kChunkHeaderSize : chunk.total_size;
      return SWV_OK;
    case format::FormatStatus::kLimitExceeded:
      return fail(SWV_ERROR_LIMIT_EXCEEDED, chunk_label(chunk.type) + ": payload of " +
                                                std::to_string(chunk.length) +
                                                " bytes above max_chunk_bytes (" +
                                                std::to_string(limits_.max_chunk_bytes) + ")");
    case format::FormatStatus::kChecksumMismatch:
      return fail(SWV_ERROR_CHECKSUM, chunk_label(chunk.type) + ": checksum mismatch (corrupt)");
    case format::FormatStatus::kOk:
      break;
    default:
      return fail(SWV_ERROR_INTERNAL, "unexpected framing status");
  }
  if (swv_status s = handle_chunk(chunk)) return s;
  last_type_ = chunk.type;
  *used = chunk.total_size;
  unit_offset_ += chunk.total_size;
  ++chunk_index_;
  return SWV_OK;
}

swv_status StreamDecoder::handle_chunk(const format::ChunkView& chunk) {
  const std::string label = chunk_label(chunk.type);
  // Format 1.0 has LEVL, format 2.0 LAYR; the other three are shared.
  const bool known = chunk.type == format::kChunkHeader || chunk.type == format::kChunkBaseMesh ||
                     chunk.type == format::kChunkEnd ||
                     chunk.type == (layered_ ? format::kChunkLayer : format::kChunkLevel);
  if (stage_ == Stage::kHeader) {
    if (chunk.type != format::kChunkHeader) {
      return fail(SWV_ERROR_MALFORMED, label + ": the first chunk must be 'HEAD'");
    }
    return layered_ ? handle_layered_header(chunk) : handle_header(chunk);
  }
  if (layered_ && chunk.type == format::kChunkRegionIndex) return handle_region_index(chunk);
  if (have_index_) {
    if (swv_status s = check_indexed_position(chunk)) return s;
  }
  if (!known) {
    if (format::is_ancillary(chunk.type)) return SWV_OK;  // skippable by definition
    return fail(SWV_ERROR_UNSUPPORTED_FEATURE, label + ": unknown critical chunk type");
  }
  if (chunk.type == format::kChunkHeader) {
    return fail(SWV_ERROR_MALFORMED, label + ": second 'HEAD' chunk");
  }
  if (stage_ == Stage::kBase) {
    if (chunk.type != format::kChunkBaseMesh) {
      return fail(SWV_ERROR_MALFORMED, label + ": expected the 'BASE' chunk");
    }
    return handle_base(chunk);
  }
  if (chunk.type == format::kChunkBaseMesh) {
    return fail(SWV_ERROR_MALFORMED, label + ": second 'BASE' chunk");
  }
  // Stage::kLevels
  if (chunk.type == format::kChunkLevel) return handle_level(chunk);
  if (chunk.type == format::kChunkLayer) {
    const swv_status s = handle_layer(chunk);
    if (s == SWV_OK && have_index_) indexed_fed_[next_indexed_++] = 1;
    return s;
  }
  if (layered_) {  // any prefix of the layers is a complete 2.0 stream
    if (chunk.length != 0) return fail(SWV_ERROR_MALFORMED, label + ": end chunk not empty");
    stage_ = Stage::kDone;
    return SWV_OK;
  }
  if (levels_ready() != header_.levels + 1 || chunk.length != 0) {
    return fail(
        SWV_ERROR_MALFORMED,
        label + ": end chunk " +
            (chunk.length ? "not empty" : "before level " + std::to_string(levels_ready())));
  }
  stage_ = Stage::kDone;
  return SWV_OK;
}

swv_status StreamDecoder::handle_header(const format::ChunkView& chunk) {
  const std::string label = chunk_label(chunk.type);
  std::string why;
  const format::FormatStatus parsed =
      format::parse_header(chunk.payload, chunk.length, &header_, &why);
  if (parsed != format::FormatStatus::kOk) return fail_header(parsed, label + ": " + why);
  return accept_header(label);
}

swv_status StreamDecoder::fail_header(format::FormatStatus parsed, const std::string& what) {
  return fail(parsed == format::FormatStatus::kUnsupportedFeature ? SWV_ERROR_UNSUPPORTED_FEATURE
                                                                  : SWV_ERROR_MALFORMED,
              what);
}

swv_status StreamDecoder::accept_header(const std::string& label) {
  if (header_.levels > limits_.max_levels) {
    return fail(SWV_ERROR_LIMIT_EXCEEDED,
                label + ": " + std::to_string(header_.levels) + " levels above max_levels");
  }
  const uint64_t finest_faces = format::level_face_count(header_.base_face_count, header_.levels);
  if (header_.base_vertex_count > limits_.max_vertices || finest_faces > limits_.max_faces) {
    return fail(SWV_ERROR_LIMIT_EXCEEDED, label + ": " + std::to_string(finest_faces) +
                                              " faces at level " + std::to_string(header_.levels) +
                                              " (or the base's " +
                                              std::to_string(header_.base_vertex_count) +
                                              " vertices) above the decoder's limits");
  }
  have_header_ = true;
  stage_ = Stage::kBase;
  return SWV_OK;
}

swv_status StreamDecoder::handle_base(const format::ChunkView& chunk) {
  const std::string label = chunk_label(chunk.type);
  Result<TriMesh> base = decode_draco_base_mesh(chunk.payload, chunk.length);
  if (!base.is_ok()) return fail(SWV_ERROR_BASE_MESH, label + ": " + base.status().message());
  TriMesh& mesh = base.value();
  if (mesh.positions.size() != header_.base_vertex_count ||
      mesh.triangles.size() != header_.base_face_count) {
    return fail(SWV_ERROR_BASE_MESH,
                label + ": Draco returned " + std::to_string(mesh.positions.size()) +
                    " vertices and " + std::to_string(mesh.triangles.size()) +
                    " faces, the header says " + std::to_string(header_.base_vertex_count) +
                    " and " + std::to_string(header_.base_face_count));
  }
  auto layout = SemiRegularLayout::build(header_.base_vertex_count, mesh.triangles, header_.levels,
                                         limits_.max_faces);
  if (!layout.is_ok()) {
    return fail(layout.status().code() == StatusCode::kLimitExceeded ? SWV_ERROR_LIMIT_EXCEEDED
                                                                     : SWV_ERROR_BASE_MESH,
                label + ": " + layout.status().message());
  }
  layout_ = std::make_unique<SemiRegularLayout>(std::move(layout).value());
  if (layout_->vertex_count(header_.levels) > limits_.max_vertices) {
    return fail(SWV_ERROR_LIMIT_EXCEEDED,
                label + ": " + std::to_string(layout_->vertex_count(header_.levels)) +
                    " vertices at level " + std::to_string(header_.levels) + " above max_vertices");
  }
  positions_.reserve(header_.levels + 1);
  if (layered_ && layered_header_.step_base > 0) base_decoded_ = mesh.positions;
  positions_.push_back(std::move(mesh.positions));
  if (layered_) {
    edge_starts_ = first_edge_of_faces(*layout_);
    received_.resize(header_.levels + 1);
    lowest_plane_.resize(header_.levels + 1);
  }
  stage_ = Stage::kLevels;
  return SWV_OK;
}

swv_status StreamDecoder::handle_level(const format::ChunkView& chunk) {
  const std::string label = chunk_label(chunk.type);
  format::LevelChunkHeader h;
  std::string why;
  switch (format::parse_level_chunk_header(chunk.payload, chunk.length, &h, &why)) {
    case format::FormatStatus::kOk:
      break;
    case format::FormatStatus::kUnsupportedFeature:
      return fail(SWV_ERROR_UNSUPPORTED_FEATURE, label + ": " + why);
    default:
      return fail(SWV_ERROR_MALFORMED, label + ": " + why);
  }
  const int level = levels_ready();
  if (level > header_.levels) {
    return fail(SWV_ERROR_MALFORMED,
                label + ": more levels than the header's " + std::to_string(header_.levels));
  }
  if (h.level != level) {
    return fail(SWV_ERROR_MALFORMED, label + ": holds level " + std::to_string(h.level) +
                                         ", expected level " + std::to_string(level));
  }
  const uint32_t new_count = layout_->vertex_count(level) - layout_->vertex_count(level - 1);
  if (next_part_ == 0) {
    part_count_ = h.part_count;
    next_vertex_ = 0;
    coefficients_.reset(new int32_t[3 * size_t{new_count}]);
    coefficients_level_size_ = new_count;
  }
  if (h.part_count != part_count_ || h.part != next_part_) {
    return fail(SWV_ERROR_MALFORMED, label + ": part " + std::to_string(h.part) + " of " +
                                         std::to_string(h.part_count) + ", expected part " +
                                         std::to_string(next_part_) + " of " +
                                         std::to_string(part_count_));
  }
  const bool last = h.part + 1 == h.part_count;
  if (h.first_vertex != next_vertex_ || h.vertex_count == 0 ||
      h.vertex_count > new_count - next_vertex_ ||
      (last && h.first_vertex + h.vertex_count != new_count)) {
    return fail(SWV_ERROR_MALFORMED,
                label + ": vertex range [" + std::to_string(h.first_vertex) + ", +" +
                    std::to_string(h.vertex_count) + ") does not continue the level's " +
                    std::to_string(new_count) + " new vertices at " + std::to_string(next_vertex_));
  }
  if (zstd_ == nullptr) {
    zstd_ = ZSTD_createDCtx();
    if (zstd_ == nullptr) return fail(SWV_ERROR_OUT_OF_MEMORY, "cannot create a zstd context");
  }
  int32_t* const normal = coefficients_.get() + h.first_vertex;
  int32_t* const out[3] = {normal, normal + new_count, normal + 2 * static_cast<size_t>(new_count)};
  const Status s = decode_coefficient_frame(
      zstd_, header_.coefficient_coding, chunk.payload + format::kLevelChunkHeaderSize,
      chunk.length - format::kLevelChunkHeaderSize, h.vertex_count, &scratch_, out);
  if (!s.is_ok()) return fail(SWV_ERROR_COEFFICIENTS, label + ": " + s.message());
  ++next_part_;
  next_vertex_ += h.vertex_count;
  if (!last) return SWV_OK;
  next_part_ = 0;
  return refine();
}

swv_status StreamDecoder::refine() {
  const int level = levels_ready();
  const std::string label = chunk_label(format::kChunkLevel);
  LevelCoefficients c;
  c.steps = {header_.steps[level - 1][0], header_.steps[level - 1][1]};
  Status s = validate_steps(c.steps);
  if (!s.is_ok()) return fail(SWV_ERROR_MALFORMED, label + ": " + s.message());
  const size_t n = coefficients_level_size_;
  c.normal = coefficients_.get();
  c.tangent = c.normal + n;
  c.bitangent = c.normal + 2 * n;
  std::vector<Vec3> fine;
  s = synthesize(level, positions_.back(), c, &fine);
  if (s.code() == StatusCode::kMalformedInput) {
    return fail(SWV_ERROR_MALFORMED, label + ": coefficients give non-finite positions");
  }
  if (!s.is_ok()) return fail(SWV_ERROR_INTERNAL, label + ": " + s.message());
  positions_.push_back(std::move(fine));
  // The next level is larger: give the memory back rather than keep this level's size.
  coefficients_.reset();
  coefficients_level_size_ = 0;
  return SWV_OK;
}

}  // namespace semiwave::decoder
