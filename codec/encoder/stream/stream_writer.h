// The stream encoder (pins.md "stream"): runs the wavelet engineer's closed loop on the
// Draco-decoded base and writes the format 1.0 bytes (spec/FORMAT.md). The reconstruction
// it returns for level k is bit for bit what semiwave_decoder returns for level k.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/quantization.h"
#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/common/wavelet.h"
#include "codec/encoder/stream/base_mesh_coder.h"
#include "codec/encoder/stream/layered_writer.h"
#include "codec/encoder/wavelet/quantize.h"
#include "format/chunks.h"

namespace semiwave::stream {

// Default zstd level: chosen by measurement (spec/FORMAT.md section 9.3).
inline constexpr int kDefaultZstdLevel = 22;

struct WriterOptions {
  int zstd_level = kDefaultZstdLevel;  // 1..22
  // HEAD.coefficient_coding (spec/FORMAT.md 5): 0 planar varints in every part; 1 (default:
  // 0.3-13 % fewer LEVL bytes on the dev meshes, section 9.5) a layout byte per part, the
  // writer compressing both the planar and the zero-run layout and keeping the smaller
  // (planar on a tie).
  uint8_t coefficient_coding = format::kCodingPerPartLayout;
  // 0: one LEVL chunk per level; otherwise a level is split into parts of at most this many
  // new vertices (contiguous ranges), so a viewer can refine by region as bytes arrive.
  uint32_t max_vertices_per_chunk = 0;
  // 1: format 1.0 (one chunk group per level, zstd); 2: format 2.0 (spec/FORMAT-2.md:
  // bit-plane units over all levels, every LAYR chunk a refinement point), with `layered`.
  // The 1.0 fields above do not apply to 2.0.
  uint8_t format_major = 1;
  LayeredOptions layered;
  // Threads coding the 1.0 parts' frames (0: all cores; the stream does not depend on it).
  int threads = 0;
};

struct StreamOptions {
  int levels = 4;  // J
  // Butterfly-normal by measurement (bench-wavelet, J = 5): 34% fewer bits than linear at equal
  // PSNR on bunny00, 11% on camel; linear wins by 15% on CAD (fandisk); Loop loses everywhere.
  WaveletTransform transform = WaveletTransform::kButterflyNormal;
  WaveletUpdate update = WaveletUpdate::kNone;
  wavelet::QuantizationOptions quantization;  // steps relative to the bbox diagonal
  WriterOptions writer;
};

struct StreamInput {
  CodedBaseMesh base;
  BaseRefinement base_refinement;  // format 2.0, plain streams only
  // Finest-level positions, V_J of them, in the order of
  // SemiRegularHierarchy::build(V0, base.decoded.triangles, levels).
  std::vector<Vec3> target;
  BoundingBox bbox;  // of the encoder's input mesh: goes in the header and scales the steps
  StreamOptions options;
};

struct StreamStatistics {
  size_t preamble_and_header_bytes = 0;
  std::vector<size_t>
      level_bytes;  // [0] the BASE chunk, [j] level j's LEVL chunks (framing included)
  std::vector<size_t> level_packed_bytes;    // [j] coefficient bytes before zstd ([0] = 0)
  std::vector<size_t> level_zero_run_parts;  // [j] parts of level j in the zero-run layout
  size_t end_bytes = 0;
  // Format 2.0: the stream offset after each LAYR chunk (its refinement points; level_bytes
  // then holds only [0], the BASE chunk), and the size without WriterOptions' cut.
  std::vector<size_t> refinement_points;
  size_t complete_bytes = 0;
  double layer_entropy_bytes = 0;  // LayeredStatistics::entropy_bytes and coded_bytes
  size_t layer_coded_bytes = 0;
  size_t region_index_bytes = 0;  // the rIDX chunk of a region stream, framing included
  double closed_loop_seconds = 0, entropy_seconds = 0;
};

struct EncodedStream {
  std::vector<uint8_t> bytes;
  std::vector<std::vector<Vec3>> reconstruction;  // [j]: the decoder's level j, j = 0..J
  std::vector<QuantizedLevel> levels;             // [j] for j = 1..J; [0] empty
  StreamStatistics stats;
};

// Fails with kInvalidArgument (bad options, target of the wrong size), kInvalidMesh (the
// decoded base is not an oriented manifold) or the closed loop's error.
Result<EncodedStream> encode_stream(const StreamInput& input);

// The byte writer alone: preamble, HEAD, BASE, LEVL chunks of levels 1..J, DONE.
// Preconditions: header.levels == levels.size() - 1, levels[j].size() is level j's new
// vertex count, header.steps[j-1] equals levels[j].steps. The HEAD written carries
// options.coefficient_coding (header.coefficient_coding is ignored). Fills *stats if given.
Result<std::vector<uint8_t>> write_stream(const format::StreamHeader& header,
                                          const std::vector<uint8_t>& draco_bytes,
                                          const std::vector<QuantizedLevel>& levels,
                                          const WriterOptions& options,
                                          StreamStatistics* stats = nullptr);

}  // namespace semiwave::stream
