// The decoder behind the C API (semiwave_decoder.h): an incremental state machine over the
// chunks of a stream. C++ callers inside Semiwave (the CLI, tests) may use it directly; the
// contract is the C API's (see there): sticky errors, limits checked before allocation,
// level j built from level j-1 in time linear in level j's size.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "codec/common/lattice_synthesis.h"
#include "codec/common/quantization.h"
#include "codec/common/semi_regular.h"
#include "codec/common/semi_regular_layout.h"
#include "codec/common/tri_mesh.h"
#include "codec/common/wavelet.h"
#include "codec/decoder/semiwave_decoder.h"
#include "format/bitplane_coding.h"
#include "format/chunks.h"
#include "format/container.h"
#include "format/layered_chunks.h"
#include "format/region_index.h"

struct ZSTD_DCtx_s;

namespace semiwave::decoder {

// swv_limits with zero fields replaced by the defaults (and max_levels capped at 12).
swv_limits resolve_limits(const swv_limits* limits);

class StreamDecoder {
 public:
  explicit StreamDecoder(const swv_limits& limits);
  ~StreamDecoder();
  StreamDecoder(const StreamDecoder&) = delete;
  StreamDecoder& operator=(const StreamDecoder&) = delete;

  swv_status feed(const uint8_t* data, size_t size);
  swv_status finish();

  int levels_ready() const { return static_cast<int>(positions_.size()); }
  int level_count() const { return have_header_ ? header_.levels + 1 : 0; }
  bool have_header() const { return have_header_; }
  const format::StreamHeader& header() const { return header_; }
  uint8_t format_major() const { return preamble_.major; }
  uint8_t format_minor() const { return preamble_.minor; }
  // Format 2.0 only: the number of refinement units applied so far.
  uint64_t units_applied() const { return units_applied_; }
  bool complete() const { return stage_ == Stage::kDone; }

  // Preconditions: level < levels_ready().
  const std::vector<Vec3>& positions(int level) const { return positions_[level]; }
  // Vertex and triangle counts of any level 0..J once the base mesh is in
  // (levels_ready() > 0), and its triangles (3 indices each) written into out: the index
  // buffer is not kept, it is written once, where the caller wants it.
  size_t vertex_count(int level) const { return layout_->vertex_count(level); }
  size_t triangle_count(int level) const { return layout_->face_count(level); }
  void write_triangles(int level, uint32_t* out) const { layout_->write_triangles(level, out); }
  const SemiRegularLayout& layout() const { return *layout_; }

  // Threads for the synthesis of each level (1, the default, runs on the caller's thread;
  // the output does not depend on it; a build without threads ignores it).
  void set_threads(int threads) { threads_ = threads < 1 ? 1 : threads; }

  // Positions of level `level` (0..J) as the decoder can show them now: a ready level as
  // decoded; a later one synthesized from the finest ready level with the missing
  // coefficients taken as zero. Fails (kInvalidArgument) before the base mesh or for a level
  // outside 0..J. The decoder's state is unchanged; cost linear in the level's size.
  Status predicted_positions(int level, std::vector<Vec3>* out) const;

  // Format 2.0 region streams (region_index.cpp): the index once its chunk is in (else null),
  // the stream offset of indexed chunk i (i = chunk count: the end of the last one), and a
  // jump to any indexed chunk not yet fed, in any order (swv_decoder_skip_to's contract).
  const format::RegionIndex* region_index() const { return have_index_ ? &region_index_ : nullptr; }
  uint64_t indexed_chunk_offset(size_t i) const { return chunk_offsets_[i]; }
  swv_status skip_to(uint64_t offset);

  // The adaptive mesh (adaptive_mesh.cpp, spec/FORMAT-2.md 7): every base face at
  // face_level (the finest level with a unit on it in 2.0, the finest ready level in 1.0),
  // from the finest ready level's positions, the coarse side of each base edge between two
  // levels split to the finer side's points (a fan from the opposite corner, or from a new
  // centroid vertex appended after the level's vertices when two or three sides split).
  // Preconditions: levels_ready() > 0. Linear in the output.
  int face_level(uint32_t f) const;
  void adaptive_mesh(std::vector<Vec3>* positions, std::vector<uint32_t>* triangles) const;

  swv_status error() const { return error_; }
  const std::string& error_message() const { return error_message_; }
  // Bytes accepted so far (the stream offset of the next byte).
  uint64_t bytes_fed() const { return bytes_fed_; }

 private:
  enum class Stage { kPreamble, kHeader, kBase, kLevels, kDone };

  // Consumes one unit (the preamble or one chunk) from data[0, size) if it is complete.
  // *used = its size, 0 if it needs more bytes (then *needed = bytes it needs in total).
  swv_status step(const uint8_t* data, size_t size, size_t* used, size_t* needed);
  swv_status handle_chunk(const format::ChunkView& chunk);
  swv_status handle_header(const format::ChunkView& chunk);
  // A header parser's refusal: an unknown value is a feature, anything else corruption.
  swv_status fail_header(format::FormatStatus parsed, const std::string& what);
  // The limits of the header in header_ (either format), then the next stage.
  swv_status accept_header(const std::string& label);
  swv_status handle_base(const format::ChunkView& chunk);
  swv_status handle_level(const format::ChunkView& chunk);
  swv_status refine();  // level positions_.size() from the one before
  swv_status feed_units(const uint8_t* data, size_t size);
  // Format 2.0 (layered_levels.cpp): the compact header, a layer chunk, and the
  // re-synthesis of the levels the units applied since the last one touched.
  swv_status handle_layered_header(const format::ChunkView& chunk);
  swv_status handle_layer(const format::ChunkView& chunk);
  swv_status resynthesize();
  // Level `level`'s current coefficients in halves of a step (section 6), zero where none.
  void twice_reconstruction(int level, QuantizedLevel* q) const;
  // The region index (only right after BASE), and the rule for every chunk after it: the
  // next indexed LAYR chunk with its indexed size, or DONE after the last one.
  swv_status handle_region_index(const format::ChunkView& chunk);
  swv_status check_indexed_position(const format::ChunkView& chunk);
  // Level `level` from `coarse` (the stream's transform and update; coefficients null: zero).
  Status synthesize(int level, const std::vector<Vec3>& coarse, const QuantizedLevel* quantized,
                    std::vector<Vec3>* fine) const;
  // The same from the coefficients of LevelCoefficients (normal null: zero).
  Status synthesize(int level, const std::vector<Vec3>& coarse, const LevelCoefficients& c,
                    std::vector<Vec3>* fine) const;
  swv_status fail(swv_status code, const std::string& what);
  std::string chunk_label(uint32_t type) const;

  swv_limits limits_;
  Stage stage_ = Stage::kPreamble;
  swv_status error_ = SWV_OK;
  std::string error_message_;

  std::vector<uint8_t> pending_;  // an incomplete unit, while its bytes arrive
  uint64_t bytes_fed_ = 0;
  uint64_t unit_offset_ = 0;  // stream offset of the unit being decoded
  uint32_t chunk_index_ = 0;  // index of the chunk being decoded (the preamble is not one)
  int label_level_ = -1;      // level of the LEVL chunk being decoded, for messages
  uint32_t last_type_ = 0;    // type of the last chunk accepted (0 before the first)

  format::Preamble preamble_;
  format::StreamHeader header_;
  bool have_header_ = false;
  std::unique_ptr<SemiRegularLayout> layout_;
  // Explicit per-level lists, built only for the lifting updates (their rules need them).
  mutable std::unique_ptr<SemiRegularHierarchy> hierarchy_;
  int threads_ = 1;
  std::vector<std::vector<Vec3>> positions_;  // one per ready level

  // The level being assembled from its parts: its normal, tangent and bitangent planes of
  // coefficients_level_size_ each. Not zero-filled: every part's decoding writes all of its
  // range, and a level is synthesized only once every part is in.
  std::unique_ptr<int32_t[]> coefficients_;
  size_t coefficients_level_size_ = 0;
  uint16_t part_count_ = 0;
  uint16_t next_part_ = 0;
  uint32_t next_vertex_ = 0;
  std::vector<uint8_t> scratch_;
  ZSTD_DCtx_s* zstd_ = nullptr;

  // Format 2.0 state. received_[j][c]: sign and magnitude bits received of level j's
  // coefficients, and lowest_plane_[j][f]: the last plane received for level j in base face
  // f (kNoPlane before its first unit); both allocated when level j's first unit arrives.
  static constexpr uint8_t kNoPlane = 0xFF;
  bool layered_ = false;
  format::LayeredHeader layered_header_;
  std::vector<uint32_t> edge_starts_;
  std::vector<std::array<std::vector<int32_t>, 3>> received_;
  std::vector<std::vector<uint8_t>> lowest_plane_;
  std::vector<Vec3> base_decoded_;  // BASE's coordinates, when level-0 units may refine them
  int dirty_from_ = 1 << 30;        // lowest level whose positions are stale
  int finest_received_ = 0;         // finest level with at least one unit
  uint64_t units_applied_ = 0;
  // The last unit applied and the models its scan ended with, where a continuation unit
  // (spec/FORMAT-2.md 4.2) starts.
  bool have_last_unit_ = false;
  format::LayerUnit last_unit_;
  format::PlaneContexts last_models_;

  // Region index: chunk_offsets_[i] is indexed chunk i's stream offset (one more entry: the
  // end of the last); next_indexed_ the chunk expected next; indexed_fed_[i] whether chunk i
  // has been applied (a skip may go back to one that has not).
  bool have_index_ = false;
  format::RegionIndex region_index_;
  std::vector<uint64_t> chunk_offsets_;
  std::vector<uint8_t> indexed_fed_;
  size_t next_indexed_ = 0;
  uint32_t index_chunk_number_ = 0;  // chunk_index_ of the index chunk
};

}  // namespace semiwave::decoder
