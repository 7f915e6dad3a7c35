// The Semiwave container (spec/FORMAT.md sections 2-3): an 8-byte preamble, then chunks.
//
//   preamble: magic "SWV\x1A" | major u8 | minor u8 | reserved u16 (must be 0)
//   chunk:    type u32 (FourCC) | length u32 | payload[length] | crc32 u32
//
// The CRC covers type, length and payload. A type whose first character is lowercase is
// ancillary: a decoder that does not know it skips it; an unknown uppercase (critical) type
// is an error. Functions here only frame bytes; they never allocate from a length.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "format/byte_io.h"

namespace semiwave::format {

inline constexpr uint8_t kMagic[4] = {0x53, 0x57, 0x56, 0x1A};  // "SWV" then Ctrl-Z
inline constexpr uint8_t kMajorVersion = 1;
inline constexpr uint8_t kMinorVersion = 0;
// Format 2.0 (spec/FORMAT-2.md): the same preamble and chunk framing, precision layers.
inline constexpr uint8_t kLayeredMajorVersion = 2;
inline constexpr uint8_t kLayeredMinorVersion = 0;
inline constexpr size_t kPreambleSize = 8;
inline constexpr size_t kChunkHeaderSize = 8;   // type + length
inline constexpr size_t kChunkTrailerSize = 4;  // crc32
inline constexpr size_t kChunkOverhead = kChunkHeaderSize + kChunkTrailerSize;

constexpr uint32_t fourcc(const char (&s)[5]) {
  return static_cast<uint32_t>(static_cast<uint8_t>(s[0])) |
         static_cast<uint32_t>(static_cast<uint8_t>(s[1])) << 8 |
         static_cast<uint32_t>(static_cast<uint8_t>(s[2])) << 16 |
         static_cast<uint32_t>(static_cast<uint8_t>(s[3])) << 24;
}

// Chunk types of format 1.0. The values are frozen (they are the on-disk bytes).
enum ChunkType : uint32_t {
  kChunkHeader = fourcc("HEAD"),    // stream header, first chunk, exactly once
  kChunkBaseMesh = fourcc("BASE"),  // Draco bitstream of the base mesh, exactly once
  kChunkLevel = fourcc("LEVL"),     // coefficients of one level (or one part of a level)
  kChunkEnd = fourcc("DONE"),       // empty; the last chunk
  // Format 2.0 only (HEAD, BASE and DONE are shared; HEAD's payload differs).
  kChunkLayer = fourcc("LAYR"),  // one or more refinement units (bit-plane, level, faces)
  // Format 2.0, ancillary: face groups, their boxes and the LAYR chunks serving each.
  kChunkRegionIndex = fourcc("rIDX"),
};

// Ancillary chunks (first byte a lowercase ASCII letter) may be skipped by decoders.
inline bool is_ancillary(uint32_t type) {
  const uint8_t c = static_cast<uint8_t>(type & 0xFFu);
  return c >= 'a' && c <= 'z';
}

// "HEAD", or "0x12345678" when the type is not four printable characters.
std::string chunk_type_name(uint32_t type);

enum class FormatStatus {
  kOk,
  kNeedMoreData,        // not an error yet: the bytes so far are a valid prefix
  kNotAStream,          // wrong magic
  kUnsupportedVersion,  // unknown major version
  kMalformed,           // a field out of range, a reserved bit set, bad framing
  kChecksumMismatch,
  kLimitExceeded,       // a declared size above the caller's limit
  kUnsupportedFeature,  // an unknown critical chunk or an unknown enum value of this major
};

const char* format_status_name(FormatStatus status);

struct Preamble {
  uint8_t major = 0, minor = 0;
};

// Checks the preamble at the start of data[0, size). Wrong magic is reported as soon as
// the first differing byte is present; a major version other than 1 and 2 (or other than 1
// when `accept_layered` is false, as a 1.x-only reader) is kUnsupportedVersion (and nothing
// after it is interpreted).
FormatStatus parse_preamble(const uint8_t* data, size_t size, Preamble* out,
                            bool accept_layered = true);
void write_preamble(ByteWriter& out, uint8_t major = kMajorVersion);

struct ChunkView {
  uint32_t type = 0;
  const uint8_t* payload = nullptr;  // points into the parsed buffer
  uint32_t length = 0;
  size_t total_size = 0;  // length + kChunkOverhead
};

// Frames one chunk at the start of data[0, size). kNeedMoreData until the whole chunk is
// present (out->length and out->total_size are set as soon as the header is); a declared
// length above `max_payload` is kLimitExceeded without waiting; then the CRC is verified.
FormatStatus parse_chunk(const uint8_t* data, size_t size, uint32_t max_payload, ChunkView* out);
void write_chunk(ByteWriter& out, uint32_t type, const uint8_t* payload, size_t length);

}  // namespace semiwave::format
