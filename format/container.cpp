#include "format/container.h"

#include <cstdio>

#include "format/crc32.h"

namespace semiwave::format {

std::string chunk_type_name(uint32_t type) {
  std::string name;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((type >> (8 * i)) & 0xFFu);
    if (c < 0x20 || c > 0x7E) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08X", type);
      return hex;
    }
    name.push_back(c);
  }
  return name;
}

const char* format_status_name(FormatStatus status) {
  switch (status) {
    case FormatStatus::kOk:
      return "ok";
    case FormatStatus::kNeedMoreData:
      return "need more data";
    case FormatStatus::kNotAStream:
      return "not a Semiwave stream";
    case FormatStatus::kUnsupportedVersion:
      return "unsupported major version";
    case FormatStatus::kMalformed:
      return "malformed";
    case FormatStatus::kChecksumMismatch:
      return "checksum mismatch";
    case FormatStatus::kLimitExceeded:
      return "limit exceeded";
    case FormatStatus::kUnsupportedFeature:
      return "unsupported feature";
  }
  return "unknown";
}

FormatStatus parse_preamble(const uint8_t* data, size_t size, Preamble* out, bool accept_layered) {
  for (size_t i = 0; i < 4 && i < size; ++i) {
    if (data[i] != kMagic[i]) return FormatStatus::kNotAStream;
  }
  if (size < 5) return FormatStatus::kNeedMoreData;
  out->major = data[4];
  if (out->major != kMajorVersion && !(accept_layered && out->major == kLayeredMajorVersion)) {
    return FormatStatus::kUnsupportedVersion;
  }
  if (size < kPreambleSize) return FormatStatus::kNeedMoreData;
  out->minor = data[5];
  if (data[6] != 0 || data[7] != 0) return FormatStatus::kMalformed;
  return FormatStatus::kOk;
}

void write_preamble(ByteWriter& out, uint8_t major) {
  out.raw(kMagic, 4);
  out.u8(major);
  out.u8(major == kLayeredMajorVersion ? kLayeredMinorVersion : kMinorVersion);
  out.u16(0);
}

FormatStatus parse_chunk(const uint8_t* data, size_t size, uint32_t max_payload, ChunkView* out) {
  if (size < kChunkHeaderSize) return FormatStatus::kNeedMoreData;
  out->type = load_u32(data);
  out->length = load_u32(data + 4);
  if (out->length > max_payload) return FormatStatus::kLimitExceeded;
  out->total_size = static_cast<size_t>(out->length) + kChunkOverhead;
  if (size < out->total_size) return FormatStatus::kNeedMoreData;
  out->payload = data + kChunkHeaderSize;
  const uint32_t stored = load_u32(data + kChunkHeaderSize + out->length);
  if (crc32(data, kChunkHeaderSize + out->length) != stored) return FormatStatus::kChecksumMismatch;
  return FormatStatus::kOk;
}

void write_chunk(ByteWriter& out, uint32_t type, const uint8_t* payload, size_t length) {
  const size_t start = out.size();
  out.u32(type);
  out.u32(static_cast<uint32_t>(length));
  out.raw(payload, length);
  out.u32(crc32(out.bytes().data() + start, kChunkHeaderSize + length));
}

}  // namespace semiwave::format
