/* Semiwave stream decoder: C API (usable from C and C++; the C++ wrapper is
 * semiwave_decoder.hpp). Links against Draco, zstd and the C++ standard library only.
 *
 * A stream (spec/FORMAT.md) is a header, a Draco-coded base mesh (level 0), then one
 * coefficient chunk group per refinement level 1..J. Feed bytes as they arrive, in pieces
 * of any size; after each feed, levels_ready() says how many levels (0..J+1) can be read.
 *
 * Contract, for every call:
 *   - Never reads outside the buffers passed in, whatever the bytes (fuzzed).
 *   - Every count and length in the stream is checked against the swv_limits BEFORE
 *     anything is allocated from it; memory stays within O(limits): the positions of every
 *     decoded level (about 32 bytes per finest-level vertex) plus the level being decoded's
 *     coefficients (12 bytes per new vertex) and the largest chunk (the current chunk is
 *     buffered only while it is incomplete).
 *   - Errors are sticky: after the first error, feed() does nothing and returns it; levels
 *     completed before the error stay readable. swv_decoder_error_message() names the
 *     chunk (index, type, byte offset) and the problem.
 *   - A stream cut short is not an error until swv_decoder_finish() is called; the levels
 *     complete so far are readable either way.
 * Cost: refining level j-1 to level j happens inside the feed() that completes level j's
 * last coefficient chunk, in time linear in level j's size; it reuses level j-1 and never
 * redoes work. The connectivity is implicit: it follows from the base mesh (checked once,
 * when it arrives) and the regular grid inside each base face, and a level's triangles are
 * written straight into the caller's buffer by swv_decoder_mesh. Not thread-safe per context;
 * distinct contexts are independent. */
#ifndef SEMIWAVE_DECODER_H_
#define SEMIWAVE_DECODER_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum swv_status {
  SWV_OK = 0,
  SWV_ERROR_NOT_A_STREAM = 1,        /* wrong magic: not a Semiwave stream */
  SWV_ERROR_UNSUPPORTED_VERSION = 2, /* a major version this decoder does not know */
  SWV_ERROR_UNSUPPORTED_FEATURE = 3, /* unknown critical chunk, transform or coding */
  SWV_ERROR_CHECKSUM = 4,            /* a chunk's CRC-32 does not match: corrupt bytes */
  SWV_ERROR_MALFORMED = 5,           /* a field out of range, reserved bits set, bad order */
  SWV_ERROR_TRUNCATED = 6,           /* finish() before the end chunk */
  SWV_ERROR_TRAILING_DATA = 7,       /* bytes after the end chunk */
  SWV_ERROR_LIMIT_EXCEEDED = 8,      /* the stream declares more than the limits allow */
  SWV_ERROR_BASE_MESH = 9,           /* Draco could not decode the base mesh, or it is invalid */
  SWV_ERROR_COEFFICIENTS = 10,       /* a zstd frame or its coefficient layout is invalid */
  SWV_ERROR_INVALID_ARGUMENT = 11,   /* the caller passed a bad argument */
  SWV_ERROR_BUFFER_TOO_SMALL = 12,   /* mesh(): capacity below the level's size */
  SWV_ERROR_LEVEL_NOT_READY = 13,    /* mesh(): level >= levels_ready() */
  SWV_ERROR_OUT_OF_MEMORY = 14,
  SWV_ERROR_INTERNAL = 15 /* a bug */
} swv_status;

/* Resource limits, all checked before allocation. Zero fields take the defaults. */
typedef struct swv_limits {
  uint64_t max_stream_bytes; /* total bytes fed; default 1 GiB */
  uint32_t max_chunk_bytes;  /* payload of any one chunk; default 256 MiB */
  uint32_t max_vertices;     /* vertices of the finest level; default 2^25 */
  uint32_t max_faces;        /* faces of the finest level; default 2^26 */
  uint32_t max_levels;       /* refinement levels J (at most 12); default 12 */
} swv_limits;

typedef struct swv_decoder swv_decoder;

/* Header fields, available once the header chunk is in (see swv_decoder_header_info). */
typedef struct swv_header_info {
  uint32_t format_major, format_minor;
  uint32_t transform; /* 0 linear, 1 Loop, 2 butterfly, 3 butterfly-normal, 4 Loop-crease,
                         5 butterfly-normal-crease */
  uint32_t update;    /* 0 none, 1 edge-eighth, 2 Loop vertex rule (lifting update) */
  uint32_t levels;    /* J: the stream holds levels 0..J */
  uint32_t base_vertex_count, base_face_count;
  double bbox_min[3], bbox_max[3];
} swv_header_info;

/* Fills *limits with the defaults. */
void swv_limits_default(swv_limits* limits);

/* A new decoder; limits may be NULL (defaults). NULL only when out of memory. O(1). */
swv_decoder* swv_decoder_create(const swv_limits* limits);
/* Frees everything; NULL is a no-op. */
void swv_decoder_destroy(swv_decoder* decoder);
/* Threads (>= 1) for the synthesis of each level, split by groups of base faces; default 1
 * (the caller's thread only). The output is bit-identical for any count; a build without
 * thread support (e.g. wasm32-wasi) accepts the call and stays on one thread. Returns
 * SWV_ERROR_INVALID_ARGUMENT for a NULL decoder or threads < 1. */
swv_status swv_decoder_set_threads(swv_decoder* decoder, int threads);

/* Appends the next `size` bytes of the stream (data may be NULL when size is 0). Decodes
 * every chunk these bytes complete. Returns SWV_OK (also when a chunk is still incomplete)
 * or the (sticky) error. Cost: CRC over the bytes, plus the decoding of completed chunks. */
swv_status swv_decoder_feed(swv_decoder* decoder, const uint8_t* data, size_t size);

/* Declares the end of input: SWV_OK if the end chunk was seen, SWV_ERROR_TRUNCATED
 * otherwise (the completed levels stay readable; the error becomes sticky). */
swv_status swv_decoder_finish(swv_decoder* decoder);

/* Number of levels that can be read: level k is ready for k < levels_ready. 0 until the
 * base mesh is decoded, J + 1 when the stream is complete. O(1). */
int swv_decoder_levels_ready(const swv_decoder* decoder);
/* J + 1 once the header is in, 0 before. O(1). */
int swv_decoder_level_count(const swv_decoder* decoder);
/* SWV_OK and *info filled once the header is in; SWV_ERROR_LEVEL_NOT_READY before. */
swv_status swv_decoder_header_info(const swv_decoder* decoder, swv_header_info* info);
/* 1 after the end chunk has been read, else 0. */
int swv_decoder_complete(const swv_decoder* decoder);

/* Mesh of a ready level: vertex positions (x, y, z per vertex, float or double) and
 * triangles (3 indices each, counter-clockwise, 0-based). Capacities are counts of vertices
 * and of indices (3 per triangle). Size query: pass NULL buffers (capacities ignored) and
 * read *vertex_count and *triangle_count. Either buffer may be NULL to skip it. Fails with
 * SWV_ERROR_LEVEL_NOT_READY or SWV_ERROR_BUFFER_TOO_SMALL (counts still written) and
 * writes nothing into the buffers then. Cost: one copy of the level. */
swv_status swv_decoder_mesh(const swv_decoder* decoder, int level, float* vertices,
                            size_t vertex_capacity, uint32_t* indices, size_t index_capacity,
                            size_t* vertex_count, size_t* triangle_count);
swv_status swv_decoder_mesh_double(const swv_decoder* decoder, int level, double* vertices,
                                   size_t vertex_capacity, uint32_t* indices, size_t index_capacity,
                                   size_t* vertex_count, size_t* triangle_count);

/* Any level 0..J as the decoder can show it now, for a viewer that wants full resolution
 * before the fine layers arrive: a ready level exactly as swv_decoder_mesh returns it; a
 * level beyond the ready ones predicted from the finest ready level by the stream's
 * transform with every missing coefficient taken as zero (spec/FORMAT.md section 7). Same
 * buffer contract as swv_decoder_mesh; the size query (NULL vertex buffer) does no work.
 * Fails with SWV_ERROR_LEVEL_NOT_READY before the base mesh is in or for a level outside
 * 0..J. The decoder's state is unchanged. Cost: synthesizing the missing levels, linear in
 * the target level's size, on every call (keep the result rather than ask twice). */
swv_status swv_decoder_predicted_mesh(const swv_decoder* decoder, int level, float* vertices,
                                      size_t vertex_capacity, uint32_t* indices,
                                      size_t index_capacity, size_t* vertex_count,
                                      size_t* triangle_count);
swv_status swv_decoder_predicted_mesh_double(const swv_decoder* decoder, int level,
                                             double* vertices, size_t vertex_capacity,
                                             uint32_t* indices, size_t index_capacity,
                                             size_t* vertex_count, size_t* triangle_count);

/* Region streams (format 2.0 written with face groups, spec/FORMAT-2.md 4.3): an index right
 * after the base mesh lists the groups of base faces (regions), a box per region, and the
 * size and region of every coefficient chunk after it, which follow the index back to back.
 * A viewer fetches the stream up to the end of the index, then, by byte range, only the
 * chunks of the regions it sees, each fed after swv_decoder_skip_to(its offset); those
 * regions are refined, the others keep zero details (no cracks: every level is one mesh).
 * Other regions' chunks may follow later, in any order: nothing is decoded twice. */
typedef struct swv_region_index_info {
  uint32_t region_count;  /* groups of base faces, >= 1 */
  uint32_t chunk_count;   /* coefficient chunks after the index */
  uint64_t layers_offset; /* stream offset of the first of them: the byte after the index */
  uint64_t end_offset;    /* stream offset after the last of them (where 'DONE' is, if sent) */
} swv_region_index_info;

typedef struct swv_region_info {
  uint32_t first_face, face_count; /* base faces [first_face, first_face + face_count) */
  float bbox_min[3], bbox_max[3];  /* contains the region's finest-level positions once the
                                      whole stream is in (informative: prefixes may differ) */
} swv_region_info;

typedef struct swv_indexed_chunk {
  uint64_t offset; /* stream offset of the chunk's first byte */
  uint32_t size;   /* bytes to fetch, framing included */
  uint32_t region; /* the region whose coefficients it refines */
  uint32_t levels; /* bit j set: it refines level j (a viewer fetches a neighbour's coarser
                      levels only) */
} swv_indexed_chunk;

/* SWV_OK and *info filled once the index chunk is in; SWV_ERROR_LEVEL_NOT_READY before it or
 * for a stream without one. O(1). */
swv_status swv_decoder_region_index(const swv_decoder* decoder, swv_region_index_info* info);
/* Region `region` (< region_count) and indexed chunk `chunk` (< chunk_count, in stream
 * order); SWV_ERROR_LEVEL_NOT_READY without an index, SWV_ERROR_INVALID_ARGUMENT for an index
 * out of range or a NULL pointer. O(1). */
swv_status swv_decoder_region(const swv_decoder* decoder, uint32_t region, swv_region_info* info);
swv_status swv_decoder_indexed_chunk(const swv_decoder* decoder, uint32_t chunk,
                                     swv_indexed_chunk* info);
/* Declares that the next byte fed is stream byte `offset`, which must be the offset of an
 * indexed chunk not yet fed (before or after the last one fed: regions in any order, e.g. the
 * ones on screen first), or end_offset (to feed 'DONE', after which nothing more); the bytes
 * skipped are never asked for. Allowed only after the index and between chunks (no partial
 * chunk fed). Misuse returns SWV_ERROR_INVALID_ARGUMENT and changes nothing (not sticky); an
 * offset past max_stream_bytes is SWV_ERROR_LIMIT_EXCEEDED (sticky). Every chunk fed after the
 * index is still checked against it: the indexed size, levels and region, and the plane order
 * of each region's levels (SWV_ERROR_MALFORMED): feed one region's chunks in stream order,
 * leaving out only, per level, all those after the first left out (swv_indexed_chunk.levels
 * says which levels a chunk refines). O(log chunk_count). */
swv_status swv_decoder_skip_to(swv_decoder* decoder, uint64_t offset);

/* The adaptive mesh a region client draws (spec/FORMAT-2.md 7): every base face at the finest
 * level it has received coefficients of (in a 2.0 stream; in 1.0 every face at the finest ready
 * level), with the positions of the finest ready level, and no cracks or T-junctions: on a
 * base edge between two levels, each coarse triangle along it is split to the finer side's
 * vertices (a fan from its opposite corner, or, when two or three of its sides are split, from
 * a new vertex at its corners' centroid, appended after the level's vertices). Faces never
 * refined stay base triangles. The vertex buffer holds every vertex of the finest ready level
 * (those not referenced included) then the centroids. Same buffer contract as
 * swv_decoder_mesh; SWV_ERROR_LEVEL_NOT_READY before the base mesh. Cost: linear in the
 * output, on every call (the size query too). */
swv_status swv_decoder_adaptive_mesh(const swv_decoder* decoder, float* vertices,
                                     size_t vertex_capacity, uint32_t* indices,
                                     size_t index_capacity, size_t* vertex_count,
                                     size_t* triangle_count);
swv_status swv_decoder_adaptive_mesh_double(const swv_decoder* decoder, double* vertices,
                                            size_t vertex_capacity, uint32_t* indices,
                                            size_t index_capacity, size_t* vertex_count,
                                            size_t* triangle_count);

/* The sticky error (SWV_OK if none) and its message ("" if none): the message names the
 * chunk, e.g. "chunk #3 'LEVL' (level 2) at byte 1180: checksum mismatch". The pointer
 * stays valid until the decoder is destroyed. */
swv_status swv_decoder_error(const swv_decoder* decoder);
const char* swv_decoder_error_message(const swv_decoder* decoder);
/* Static name of a status code, e.g. "checksum mismatch". Never NULL. */
const char* swv_decoder_error_name(swv_status code);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* SEMIWAVE_DECODER_H_ */
