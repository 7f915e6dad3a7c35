#include "codec/encoder/stream/stream_writer.h"

#include <zstd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include "codec/common/semi_regular.h"
#include "codec/common/semi_regular_layout.h"
#include "codec/encoder/parallel/parallel_for.h"
#include "codec/encoder/wavelet/basis_energy.h"
#include "codec/encoder/wavelet/closed_loop.h"
#include "format/byte_io.h"
#include "format/coefficient_layout.h"
#include "format/container.h"

namespace semiwave::stream {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct CCtxDeleter {
  void operator()(ZSTD_CCtx* c) const { ZSTD_freeCCtx(c); }
};

// Format 1.0 from the closed loop's result: the header, the LEVL chunks.
Result<std::vector<uint8_t>> write_levels(const StreamInput& input,
                                          const wavelet::ClosedLoopResult& loop,
                                          StreamStatistics* stats) {
  const StreamOptions& opt = input.options;
  const TriMesh& base = input.base.decoded;
  format::StreamHeader header;
  header.transform = static_cast<uint8_t>(opt.transform);
  header.update = static_cast<uint8_t>(opt.update);
  header.levels = static_cast<uint8_t>(opt.levels);
  header.base_vertex_count = static_cast<uint32_t>(base.positions.size());
  header.base_face_count = static_cast<uint32_t>(base.triangles.size());
  header.bbox_min = {input.bbox.min.x, input.bbox.min.y, input.bbox.min.z};
  header.bbox_max = {input.bbox.max.x, input.bbox.max.y, input.bbox.max.z};
  for (int j = 1; j <= opt.levels; ++j) {
    header.steps.push_back({loop.levels[j].steps.normal, loop.levels[j].steps.tangent});
  }
  return write_stream(header, input.base.draco_bytes, loop.levels, opt.writer, stats);
}

// Format 2.0 from the closed loop's result: the basis weights, the header, the layers.
Result<std::vector<uint8_t>> write_layered(const StreamInput& input,
                                           const SemiRegularHierarchy& hierarchy,
                                           const wavelet::ClosedLoopResult& loop,
                                           StreamStatistics* stats) {
  const StreamOptions& opt = input.options;
  const TriMesh& base = input.base.decoded;
  if (opt.quantization.level_ratio != 1.0) {
    return Status(StatusCode::kInvalidArgument,
                  "format 2.0 has one step for every level (level ratio 1)");
  }
  // Measured plane gains are shared among a plane's units in proportion to their estimates, all
  // of one level, so the level's basis energy cancels: it is needed for the linear order only.
  Result<std::vector<double>> weights = std::vector<double>(opt.levels + 1, 1.0);
  if (!opt.writer.layered.measured_plane_gains) {
    weights = wavelet::level_basis_energy(hierarchy, opt.transform, opt.update, loop.levels,
                                          loop.reconstruction);
    if (!weights.is_ok()) return weights.status();
  }
  auto layout = SemiRegularLayout::build(static_cast<uint32_t>(base.positions.size()),
                                         base.triangles, opt.levels);
  if (!layout.is_ok()) return layout.status();
  format::LayeredHeader header;
  header.transform = static_cast<uint8_t>(opt.transform);
  header.update = static_cast<uint8_t>(opt.update);
  header.levels = static_cast<uint8_t>(opt.levels);
  header.base_vertex_count = static_cast<uint32_t>(base.positions.size());
  header.base_face_count = static_cast<uint32_t>(base.triangles.size());
  const ComponentSteps steps =
      opt.levels > 0 ? loop.levels[1].steps
                     : wavelet::derive_steps(opt.quantization, input.bbox.diagonal(), 0)[0];
  header.step_normal = steps.normal;
  header.step_tangent = steps.tangent;
  const Vec3 lo = input.bbox.min, hi = input.bbox.max;
  header.bbox_min = {static_cast<float>(lo.x), static_cast<float>(lo.y), static_cast<float>(lo.z)};
  header.bbox_max = {static_cast<float>(hi.x), static_cast<float>(hi.y), static_cast<float>(hi.z)};
  const BaseRefinement& refinement = input.base_refinement;
  std::vector<QuantizedLevel> levels = loop.levels;
  if (refinement.step > 0) {
    if (!opt.writer.layered.measured_plane_gains) {
      return Status(StatusCode::kInvalidArgument,
                    "base units are ordered by measured plane gains only");
    }
    header.step_base = refinement.step;
    levels[0] = refinement.q;
  }
  LayeredStatistics layered;
  std::vector<std::vector<double>> plane_distortion;
  if (opt.writer.layered.measured_plane_gains) {
    auto d = wavelet::level_plane_distortion(hierarchy, opt.transform, opt.update, levels,
                                             loop.reconstruction, opt.writer.layered.threads,
                                             refinement.coarse);
    if (!d.is_ok()) return d.status();
    plane_distortion = std::move(d).value();
  }
  auto bytes = write_layered_stream(header, input.base.draco_bytes, layout.value(), levels,
                                    weights.value(), loop.reconstruction.back(), plane_distortion,
                                    opt.writer.layered, &layered);
  if (!bytes.is_ok()) return bytes.status();
  *stats = StreamStatistics{};
  stats->preamble_and_header_bytes = layered.header_bytes;
  stats->level_bytes = {layered.base_bytes};
  stats->region_index_bytes = layered.index_bytes;
  stats->level_packed_bytes = {0};
  stats->level_zero_run_parts = {0};
  stats->end_bytes = format::kChunkOverhead;
  stats->refinement_points = layered.refinement_points;
  stats->complete_bytes = layered.complete_bytes;
  stats->layer_entropy_bytes = layered.entropy_bytes;
  stats->layer_coded_bytes = layered.coded_bytes;
  return bytes;
}

}  // namespace

Result<std::vector<uint8_t>> write_stream(const format::StreamHeader& header,
                                          const std::vector<uint8_t>& draco_bytes,
                                          const std::vector<QuantizedLevel>& levels,
                                          const WriterOptions& options, StreamStatistics* stats) {
  if (options.zstd_level < 1 || options.zstd_level > ZSTD_maxCLevel()) {
    return Status(StatusCode::kInvalidArgument,
                  "zstd level must be in 1.." + std::to_string(ZSTD_maxCLevel()));
  }
  if (options.coefficient_coding > format::kCodingPerPartLayout) {
    return Status(StatusCode::kInvalidArgument,
                  "unknown coefficient coding " + std::to_string(options.coefficient_coding));
  }
  if (levels.size() != static_cast<size_t>(header.levels) + 1 ||
      header.steps.size() != header.levels) {
    return Status(StatusCode::kInvalidArgument, "stream writer: levels and header disagree");
  }
  StreamStatistics local;
  StreamStatistics& st = stats ? *stats : local;
  st = StreamStatistics{};
  st.level_bytes.assign(levels.size(), 0);
  st.level_packed_bytes.assign(levels.size(), 0);
  st.level_zero_run_parts.assign(levels.size(), 0);

  format::ByteWriter out;
  format::write_preamble(out);
  format::StreamHeader written = header;
  written.coefficient_coding = options.coefficient_coding;
  const std::vector<uint8_t> head = format::serialize_header(written);
  format::write_chunk(out, format::kChunkHeader, head.data(), head.size());
  st.preamble_and_header_bytes = out.size();
  format::write_chunk(out, format::kChunkBaseMesh, draco_bytes.data(), draco_bytes.size());
  st.level_bytes[0] = out.size() - st.preamble_and_header_bytes;

  // Every part of every level: its frame is coded on the writer's threads, then the chunks are
  // written in order (zstd's output depends only on the input and the parameters, so the
  // stream does not depend on the threads).
  struct Part {
    size_t level = 0, first = 0, count = 0, parts = 0, index = 0;
    std::vector<uint8_t> frame;
    size_t packed_bytes = 0;
    bool zero_runs = false;
  };
  std::vector<Part> parts;
  for (size_t j = 1; j < levels.size(); ++j) {
    const QuantizedLevel& q = levels[j];
    if (q.tangent.size() != q.size() || q.bitangent.size() != q.size() || q.size() == 0) {
      return Status(StatusCode::kInvalidArgument,
                    "stream writer: level " + std::to_string(j) + " arrays differ or are empty");
    }
    const size_t n = q.size();
    const size_t per_part = options.max_vertices_per_chunk ? options.max_vertices_per_chunk : n;
    const size_t count = (n + per_part - 1) / per_part;
    if (count > 0xFFFF) {
      return Status(StatusCode::kInvalidArgument, "stream writer: more than 65535 parts");
    }
    for (size_t p = 0; p < count; ++p) {
      Part part;
      part.level = j;
      part.first = p * per_part;
      part.count = std::min(per_part, n - part.first);
      part.parts = count;
      part.index = p;
      parts.push_back(std::move(part));
    }
  }
  // Coding 1: both layouts, the smaller frame kept (planar on a tie, so a dense part costs only
  // the layout byte more than in coding 0). Item 2 i + l: part i in layout l.
  const size_t layouts = options.coefficient_coding == format::kCodingPerPartLayout ? 2 : 1;
  std::vector<std::vector<uint8_t>> frames(layouts * parts.size());
  std::vector<size_t> packed_bytes(frames.size(), 0);
  // zstd contexts, each used by one item at a time and freed with the writer (reused: a
  // context keeps its workspace between frames).
  std::mutex pool_lock;
  std::vector<std::unique_ptr<ZSTD_CCtx, CCtxDeleter>> pool;
  const Status coded =
      parallel::parallel_for(frames.size(), options.threads, [&](size_t item) -> Status {
        const Part& part = parts[item / layouts];
        const uint8_t layout =
            item % layouts == 0 ? format::kLayoutPlanar : format::kLayoutZeroRuns;
        const QuantizedLevel& q = levels[part.level];
        std::unique_ptr<ZSTD_CCtx, CCtxDeleter> cctx;
        {
          std::lock_guard<std::mutex> guard(pool_lock);
          if (!pool.empty()) {
            cctx = std::move(pool.back());
            pool.pop_back();
          }
        }
        if (!cctx) cctx.reset(ZSTD_createCCtx());
        if (!cctx) return Status(StatusCode::kInternal, "cannot create a zstd context");
        ZSTD_CCtx_reset(cctx.get(), ZSTD_reset_session_and_parameters);
        ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_compressionLevel, options.zstd_level);
        ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_contentSizeFlag, 1);
        ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_checksumFlag, 0);  // the chunk CRC covers it
        const int32_t* components[3] = {q.normal.data() + part.first, q.tangent.data() + part.first,
                                        q.bitangent.data() + part.first};
        std::vector<uint8_t> packed;
        format::pack_part_content(options.coefficient_coding, layout, components, part.count,
                                  &packed);
        std::vector<uint8_t>& frame = frames[item];
        frame.resize(ZSTD_compressBound(packed.size()));
        const size_t z =
            ZSTD_compress2(cctx.get(), frame.data(), frame.size(), packed.data(), packed.size());
        if (ZSTD_isError(z)) {
          return Status(StatusCode::kInternal, std::string("zstd: ") + ZSTD_getErrorName(z));
        }
        frame.resize(z);
        frame.shrink_to_fit();  // the bound, reserved above, is kept for every part otherwise
        packed_bytes[item] = packed.size();
        std::lock_guard<std::mutex> guard(pool_lock);
        pool.push_back(std::move(cctx));
        return Status::ok();
      });
  if (!coded.is_ok()) return coded;
  for (size_t i = 0; i < parts.size(); ++i) {
    for (size_t l = 0; l < layouts; ++l) {
      std::vector<uint8_t>& frame = frames[layouts * i + l];
      if (parts[i].frame.empty() || frame.size() < parts[i].frame.size()) {
        std::swap(parts[i].frame, frame);
        parts[i].packed_bytes = packed_bytes[layouts * i + l];
        parts[i].zero_runs = l == 1;
      }
      std::vector<uint8_t>().swap(frame);
    }
  }
  for (Part& part : parts) {
    const size_t start = out.size();
    format::ByteWriter chunk;
    format::LevelChunkHeader h;
    h.level = static_cast<uint8_t>(part.level);
    h.part = static_cast<uint16_t>(part.index);
    h.part_count = static_cast<uint16_t>(part.parts);
    h.first_vertex = static_cast<uint32_t>(part.first);
    h.vertex_count = static_cast<uint32_t>(part.count);
    format::write_level_chunk_header(chunk, h);
    std::vector<uint8_t> payload = std::move(chunk.bytes());
    payload.insert(payload.end(), part.frame.begin(), part.frame.end());
    format::write_chunk(out, format::kChunkLevel, payload.data(), payload.size());
    st.level_packed_bytes[part.level] += part.packed_bytes;
    if (part.zero_runs) ++st.level_zero_run_parts[part.level];
    st.level_bytes[part.level] += out.size() - start;
    std::vector<uint8_t>().swap(part.frame);
  }
  format::write_chunk(out, format::kChunkEnd, nullptr, 0);
  st.end_bytes = format::kChunkOverhead;
  return std::move(out.bytes());
}

Result<EncodedStream> encode_stream(const StreamInput& input) {
  const StreamOptions& opt = input.options;
  if (opt.levels < 0 || opt.levels > format::kMaxLevels) {
    return Status(StatusCode::kInvalidArgument,
                  "levels must be in 0.." + std::to_string(format::kMaxLevels));
  }
  const TriMesh& base = input.base.decoded;
  auto hierarchy_or = SemiRegularHierarchy::build(static_cast<uint32_t>(base.positions.size()),
                                                  base.triangles, opt.levels);
  if (!hierarchy_or.is_ok()) return hierarchy_or.status();
  const SemiRegularHierarchy& hierarchy = hierarchy_or.value();
  const double diagonal = input.bbox.diagonal();
  if (!(diagonal > 0.0) || !std::isfinite(diagonal)) {
    return Status(StatusCode::kInvalidArgument, "stream: bounding box diagonal must be positive");
  }
  const std::vector<ComponentSteps> steps =
      wavelet::derive_steps(opt.quantization, diagonal, opt.levels);

  if (opt.writer.format_major != format::kMajorVersion &&
      opt.writer.format_major != format::kLayeredMajorVersion) {
    return Status(StatusCode::kInvalidArgument, "format major version " +
                                                    std::to_string(opt.writer.format_major) +
                                                    ": the writer has 1 and 2");
  }
  if (input.base_refinement.step > 0 &&
      (opt.writer.format_major != format::kLayeredMajorVersion ||
       input.base_refinement.coarse.size() != base.positions.size() ||
       input.base_refinement.q.size() != base.positions.size())) {
    return Status(StatusCode::kInvalidArgument,
                  "stream: base units are format 2.0's, one per base vertex");
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto loop = wavelet::encode_closed_loop(hierarchy, base.positions, input.target, opt.transform,
                                          opt.update, steps, opt.quantization.deadzone);
  if (!loop.is_ok()) return loop.status();
  EncodedStream result;
  const auto t1 = std::chrono::steady_clock::now();
  auto bytes = opt.writer.format_major == format::kLayeredMajorVersion
                   ? write_layered(input, hierarchy, loop.value(), &result.stats)
                   : write_levels(input, loop.value(), &result.stats);
  if (!bytes.is_ok()) return bytes.status();
  result.stats.entropy_seconds = seconds_since(t1);
  result.stats.closed_loop_seconds = std::chrono::duration<double>(t1 - t0).count();
  result.bytes = std::move(bytes).value();
  result.reconstruction = std::move(loop.value().reconstruction);
  result.levels = std::move(loop.value().levels);
  return result;
}

}  // namespace semiwave::stream
