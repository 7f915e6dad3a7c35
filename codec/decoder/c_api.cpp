// The C API of semiwave_decoder.h over StreamDecoder. No exception crosses the boundary:
// std::bad_alloc becomes SWV_ERROR_OUT_OF_MEMORY, anything else SWV_ERROR_INTERNAL.
#include <algorithm>
#include <new>
#include <vector>

#include "codec/decoder/semiwave_decoder.h"
#include "codec/decoder/stream_decoder.h"

struct swv_decoder {
  explicit swv_decoder(const swv_limits& limits) : impl(limits) {}
  semiwave::decoder::StreamDecoder impl;
  swv_status api_error = SWV_OK;  // an exception caught at the boundary (sticky)
};

namespace {

template <typename T>
void copy_positions(const std::vector<semiwave::Vec3>& positions, T* vertices) {
  for (const semiwave::Vec3& p : positions) {
    *vertices++ = static_cast<T>(p.x);
    *vertices++ = static_cast<T>(p.y);
    *vertices++ = static_cast<T>(p.z);
  }
}

// Sizes first (written even when the buffers are too small), then the copy.
template <typename T>
swv_status check_capacity(size_t vertices_needed, size_t triangles_needed, const T* vertices,
                          size_t vertex_capacity, const uint32_t* indices, size_t index_capacity,
                          size_t* vertex_count, size_t* triangle_count) {
  if (vertex_count) *vertex_count = vertices_needed;
  if (triangle_count) *triangle_count = triangles_needed;
  if ((vertices && vertex_capacity < vertices_needed) ||
      (indices && index_capacity < 3 * triangles_needed)) {
    return SWV_ERROR_BUFFER_TOO_SMALL;
  }
  return SWV_OK;
}

template <typename T>
swv_status copy_mesh(const swv_decoder* d, int level, T* vertices, size_t vertex_capacity,
                     uint32_t* indices, size_t index_capacity, size_t* vertex_count,
                     size_t* triangle_count) {
  if (d == nullptr) return SWV_ERROR_INVALID_ARGUMENT;
  if (level < 0 || level >= d->impl.levels_ready()) return SWV_ERROR_LEVEL_NOT_READY;
  const auto& positions = d->impl.positions(level);
  const swv_status s =
      check_capacity(positions.size(), d->impl.triangle_count(level), vertices, vertex_capacity,
                     indices, index_capacity, vertex_count, triangle_count);
  if (s != SWV_OK) return s;
  try {
    if (indices) d->impl.write_triangles(level, indices);
  } catch (const std::bad_alloc&) {
    return SWV_ERROR_OUT_OF_MEMORY;
  }
  if (vertices) copy_positions(positions, vertices);
  return SWV_OK;
}

template <typename T>
swv_status copy_predicted_mesh(const swv_decoder* d, int level, T* vertices, size_t vertex_capacity,
                               uint32_t* indices, size_t index_capacity, size_t* vertex_count,
                               size_t* triangle_count) {
  if (d == nullptr) return SWV_ERROR_INVALID_ARGUMENT;
  const auto& impl = d->impl;
  if (impl.levels_ready() == 0 || level < 0 || level >= impl.level_count()) {
    return SWV_ERROR_LEVEL_NOT_READY;
  }
  const swv_status s =
      check_capacity(impl.vertex_count(level), impl.triangle_count(level), vertices,
                     vertex_capacity, indices, index_capacity, vertex_count, triangle_count);
  try {
    if (s != SWV_OK || vertices == nullptr) {
      if (s == SWV_OK && indices) impl.write_triangles(level, indices);
      return s;
    }
    std::vector<semiwave::Vec3> positions;
    if (!impl.predicted_positions(level, &positions).is_ok()) return SWV_ERROR_INTERNAL;
    copy_positions(positions, vertices);
    if (indices) impl.write_triangles(level, indices);
    return SWV_OK;
  } catch (const std::bad_alloc&) {
    return SWV_ERROR_OUT_OF_MEMORY;
  } catch (...) {
    return SWV_ERROR_INTERNAL;
  }
}

template <typename T>
swv_status copy_adaptive_mesh(const swv_decoder* d, T* vertices, size_t vertex_capacity,
                              uint32_t* indices, size_t index_capacity, size_t* vertex_count,
                              size_t* triangle_count) {
  if (d == nullptr) return SWV_ERROR_INVALID_ARGUMENT;
  if (d->impl.levels_ready() == 0) return SWV_ERROR_LEVEL_NOT_READY;
  try {
    std::vector<semiwave::Vec3> positions;
    std::vector<uint32_t> triangles;
    d->impl.adaptive_mesh(&positions, &triangles);
    const swv_status s =
        check_capacity(positions.size(), triangles.size() / 3, vertices, vertex_capacity, indices,
                       index_capacity, vertex_count, triangle_count);
    if (s != SWV_OK) return s;
    if (vertices) copy_positions(positions, vertices);
    if (indices) std::copy(triangles.begin(), triangles.end(), indices);
    return SWV_OK;
  } catch (const std::bad_alloc&) {
    return SWV_ERROR_OUT_OF_MEMORY;
  } catch (...) {
    return SWV_ERROR_INTERNAL;
  }
}

}  // namespace

extern "C" {

void swv_limits_default(swv_limits* limits) {
  if (limits == nullptr) return;
  limits->max_stream_bytes = uint64_t{1} << 30;
  limits->max_chunk_bytes = uint32_t{1} << 28;
  limits->max_vertices = uint32_t{1} << 25;
  limits->max_faces = uint32_t{1} << 26;
  limits->max_levels = 12;
}

swv_decoder* swv_decoder_create(const swv_limits* limits) {
  try {
    return new swv_decoder(semiwave::decoder::resolve_limits(limits));
  } catch (...) {
    return nullptr;
  }
}

void swv_decoder_destroy(swv_decoder* decoder) { delete decoder; }

swv_status swv_decoder_set_threads(swv_decoder* decoder, int threads) {
  if (decoder == nullptr || threads < 1) return SWV_ERROR_INVALID_ARGUMENT;
  decoder->impl.set_threads(threads);
  return SWV_OK;
}

swv_status swv_decoder_feed(swv_decoder* decoder, const uint8_t* data, size_t size) {
  if (decoder == nullptr) return SWV_ERROR_INVALID_ARGUMENT;
  if (decoder->api_error != SWV_OK) return decoder->api_error;
  try {
    return decoder->impl.feed(data, size);
  } catch (const std::bad_alloc&) {
    return decoder->api_error = SWV_ERROR_OUT_OF_MEMORY;
  } catch (...) {
    return decoder->api_error = SWV_ERROR_INTERNAL;
  }
}

swv_status swv_decoder_finish(swv_decoder* decoder) {
  if (decoder == nullptr) return SWV_ERROR_INVALID_ARGUMENT;
  if (decoder->api_error != SWV_OK) return decoder->api_error;
  try {
    return decoder->impl.finish();
  } catch (...) {
    return decoder->api_error = SWV_ERROR_OUT_OF_MEMORY;
  }
}

int swv_decoder_levels_ready(const swv_decoder* decoder) {
  return decoder ? decoder->impl.levels_ready() : 0;
}

int swv_decoder_level_count(const swv_decoder* decoder) {
  return decoder ? decoder->impl.level_count() : 0;
}

int swv_decoder_complete(const swv_decoder* decoder) {
  return decoder && decoder->impl.complete() ? 1 : 0;
}

swv_status swv_decoder_header_info(const swv_decoder* decoder, swv_header_info* info) {
  if (decoder == nullptr || info == nullptr) return SWV_ERROR_INVALID_ARGUMENT;
  if (!decoder->impl.have_header()) return SWV_ERROR_LEVEL_NOT_READY;
  const auto& h = decoder->impl.header();
  info->format_major = decoder->impl.format_major();
  info->format_minor = decoder->impl.format_minor();
  info->transform = h.transform;
  info->update = h.update;
  info->levels = h.levels;
  info->base_vertex_count = h.base_vertex_count;
  info->base_face_count = h.base_face_count;
  for (int k = 0; k < 3; ++k) {
    info->bbox_min[k] = h.bbox_min[k];
    info->bbox_max[k] = h.bbox_max[k];
  }
  return SWV_OK;
}

swv_status swv_decoder_mesh(const swv_decoder* decoder, int level, float* vertices,
                            size_t vertex_capacity, uint32_t* indices, size_t index_capacity,
                            size_t* vertex_count, size_t* triangle_count) {
  return copy_mesh(decoder, level, vertices, vertex_capacity, indices, index_capacity, vertex_count,
                   triangle_count);
}

swv_status swv_decoder_mesh_double(const swv_decoder* decoder, int level, double* vertices,
                                   size_t vertex_capacity, uint32_t* indices, size_t index_capacity,
                                   size_t* vertex_count, size_t* triangle_count) {
  return copy_mesh(decoder, level, vertices, vertex_capacity, indices, index_capacity, vertex_count,
                   triangle_count);
}

swv_status swv_decoder_predicted_mesh(const swv_decoder* decoder, int level, float* vertices,
                                      size_t vertex_capacity, uint32_t* indices,
                                      size_t index_capacity, size_t* vertex_count,
                                      size_t* triangle_count) {
  return copy_predicted_mesh(decoder, level, vertices, vertex_capacity, indices, index_capacity,
                             vertex_count, triangle_count);
}

swv_status swv_decoder_predicted_mesh_double(const swv_decoder* decoder, int level,
                                             double* vertices, size_t vertex_capacity,
                                             uint32_t* indices, size_t index_capacity,
                                             size_t* vertex_count, size_t* triangle_count) {
  return copy_predicted_mesh(decoder, level, vertices, vertex_capacity, indices, index_capacity,
                             vertex_count, triangle_count);
}

swv_status swv_decoder_error(const swv_decoder* decoder) {
  if (decoder == nullptr) return SWV_ERROR_INVALID_ARGUMENT;
  return decoder->api_error != SWV_OK ? decoder->api_error : decoder->impl.error();
}

const char* swv_decoder_error_message(const swv_decoder* decoder) {
  if (decoder == nullptr) return "";
  if (decoder->api_error != SWV_OK) return swv_decoder_error_name(decoder->api_error);
  return decoder->impl.error_message().c_str();
}

const char* swv_decoder_error_name(swv_status code) {
  switch (code) {
    case SWV_OK:
      return "ok";
    case SWV_ERROR_NOT_A_STREAM:
      return "not a Semiwave stream";
    case SWV_ERROR_UNSUPPORTED_VERSION:
      return "unsupported format version";
    case SWV_ERROR_UNSUPPORTED_FEATURE:
      return "unsupported feature";
    case SWV_ERROR_CHECKSUM:
      return "checksum mismatch";
    case SWV_ERROR_MALFORMED:
      return "malformed stream";
    case SWV_ERROR_TRUNCATED:
      return "truncated stream";
    case SWV_ERROR_TRAILING_DATA:
      return "trailing data after the end chunk";
    case SWV_ERROR_LIMIT_EXCEEDED:
      return "limit exceeded";
    case SWV_ERROR_BASE_MESH:
      return "invalid base mesh";
    case SWV_ERROR_COEFFICIENTS:
      return "invalid coefficient data";
    case SWV_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case SWV_ERROR_BUFFER_TOO_SMALL:
      return "buffer too small";
    case SWV_ERROR_LEVEL_NOT_READY:
      return "level not ready";
    case SWV_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case SWV_ERROR_INTERNAL:
      return "internal error";
  }
  return "unknown status";
}

}  // extern "C"

extern "C" {

swv_status swv_decoder_region_index(const swv_decoder* decoder, swv_region_index_info* info) {
  if (decoder == nullptr || info == nullptr) return SWV_ERROR_INVALID_ARGUMENT;
  const semiwave::format::RegionIndex* index = decoder->impl.region_index();
  if (index == nullptr) return SWV_ERROR_LEVEL_NOT_READY;
  info->region_count = static_cast<uint32_t>(index->groups.size());
  info->chunk_count = static_cast<uint32_t>(index->chunks.size());
  info->layers_offset = decoder->impl.indexed_chunk_offset(0);
  info->end_offset = decoder->impl.indexed_chunk_offset(index->chunks.size());
  return SWV_OK;
}

swv_status swv_decoder_region(const swv_decoder* decoder, uint32_t region, swv_region_info* info) {
  if (decoder == nullptr || info == nullptr) return SWV_ERROR_INVALID_ARGUMENT;
  const semiwave::format::RegionIndex* index = decoder->impl.region_index();
  if (index == nullptr) return SWV_ERROR_LEVEL_NOT_READY;
  if (region >= index->groups.size()) return SWV_ERROR_INVALID_ARGUMENT;
  const semiwave::format::RegionGroup& g = index->groups[region];
  info->first_face = g.first_face;
  info->face_count = g.face_count;
  for (int k = 0; k < 3; ++k) {
    info->bbox_min[k] = g.bbox_min[k];
    info->bbox_max[k] = g.bbox_max[k];
  }
  return SWV_OK;
}

swv_status swv_decoder_indexed_chunk(const swv_decoder* decoder, uint32_t chunk,
                                     swv_indexed_chunk* info) {
  if (decoder == nullptr || info == nullptr) return SWV_ERROR_INVALID_ARGUMENT;
  const semiwave::format::RegionIndex* index = decoder->impl.region_index();
  if (index == nullptr) return SWV_ERROR_LEVEL_NOT_READY;
  if (chunk >= index->chunks.size()) return SWV_ERROR_INVALID_ARGUMENT;
  info->offset = decoder->impl.indexed_chunk_offset(chunk);
  info->size = index->chunks[chunk].size;
  info->region = index->chunks[chunk].group;
  info->levels = index->chunks[chunk].levels;
  return SWV_OK;
}

swv_status swv_decoder_adaptive_mesh(const swv_decoder* decoder, float* vertices,
                                     size_t vertex_capacity, uint32_t* indices,
                                     size_t index_capacity, size_t* vertex_count,
                                     size_t* triangle_count) {
  return copy_adaptive_mesh(decoder, vertices, vertex_capacity, indices, index_capacity,
                            vertex_count, triangle_count);
}

swv_status swv_decoder_adaptive_mesh_double(const swv_decoder* decoder, double* vertices,
                                            size_t vertex_capacity, uint32_t* indices,
                                            size_t index_capacity, size_t* vertex_count,
                                            size_t* triangle_count) {
  return copy_adaptive_mesh(decoder, vertices, vertex_capacity, indices, index_capacity,
                            vertex_count, triangle_count);
}

swv_status swv_decoder_skip_to(swv_decoder* decoder, uint64_t offset) {
  if (decoder == nullptr) return SWV_ERROR_INVALID_ARGUMENT;
  if (decoder->api_error != SWV_OK) return decoder->api_error;
  try {
    return decoder->impl.skip_to(offset);
  } catch (...) {
    return decoder->api_error = SWV_ERROR_INTERNAL;
  }
}

}  // extern "C"
