#include "format/chunks.h"

#include <cmath>

namespace semiwave::format {
namespace {

FormatStatus fail(FormatStatus s, std::string* why, const std::string& text) {
  if (why) *why = text;
  return s;
}

}  // namespace

std::vector<uint8_t> serialize_header(const StreamHeader& h) {
  ByteWriter w;
  w.u32(h.flags);
  w.u8(h.transform);
  w.u8(h.levels);
  w.u8(h.coefficient_coding);
  w.u8(h.update);
  w.u32(h.base_vertex_count);
  w.u32(h.base_face_count);
  for (double v : h.bbox_min) w.f64(v);
  for (double v : h.bbox_max) w.f64(v);
  for (const auto& s : h.steps) {
    for (double v : s) w.f64(v);
  }
  return std::move(w.bytes());
}

FormatStatus parse_header(const uint8_t* payload, size_t length, StreamHeader* out,
                          std::string* why) {
  ByteReader r(payload, length);
  StreamHeader h;
  if (!r.u32(&h.flags) || !r.u8(&h.transform) || !r.u8(&h.levels) || !r.u8(&h.coefficient_coding) ||
      !r.u8(&h.update) || !r.u32(&h.base_vertex_count) || !r.u32(&h.base_face_count)) {
    return fail(FormatStatus::kMalformed, why, "header shorter than its fixed part");
  }
  for (double& v : h.bbox_min) {
    if (!r.f64(&v))
      return fail(FormatStatus::kMalformed, why, "header shorter than its fixed part");
  }
  for (double& v : h.bbox_max) {
    if (!r.f64(&v))
      return fail(FormatStatus::kMalformed, why, "header shorter than its fixed part");
  }
  if (h.flags != 0) return fail(FormatStatus::kMalformed, why, "reserved header flags set");
  if (h.update > kUpdateLoopVertex) {
    return fail(FormatStatus::kUnsupportedFeature, why,
                "unknown lifting update " + std::to_string(h.update));
  }
  if (h.update != kUpdateNone &&
      (h.transform == kTransformButterflyNormal || h.transform == kTransformLoopCrease ||
       h.transform == kTransformButterflyNormalCrease)) {
    return fail(FormatStatus::kMalformed, why,
                "the " +
                    std::string(h.transform == kTransformButterflyNormal ? "butterfly-normal"
                                : h.transform == kTransformLoopCrease    ? "Loop-crease"
                                                                      : "butterfly-normal-crease") +
                    " transform takes no update");
  }
  if (h.transform > kTransformButterflyNormalCrease) {
    return fail(FormatStatus::kUnsupportedFeature, why,
                "unknown wavelet transform " + std::to_string(h.transform));
  }
  if (h.update == kUpdateLoopVertex && h.transform != kTransformLoop) {
    return fail(FormatStatus::kMalformed, why, "the Loop vertex update needs the Loop transform");
  }
  if (h.coefficient_coding > kCodingPerPartLayout) {
    return fail(FormatStatus::kUnsupportedFeature, why,
                "unknown coefficient coding " + std::to_string(h.coefficient_coding));
  }
  if (h.levels > kMaxLevels) {
    return fail(FormatStatus::kMalformed, why,
                "level count " + std::to_string(h.levels) + " above " + std::to_string(kMaxLevels));
  }
  if (h.base_vertex_count < 3 || h.base_face_count < 1) {
    return fail(FormatStatus::kMalformed, why, "base mesh needs >= 3 vertices and >= 1 face");
  }
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(h.bbox_min[k]) || !std::isfinite(h.bbox_max[k]) ||
        h.bbox_min[k] > h.bbox_max[k]) {
      return fail(FormatStatus::kMalformed, why, "bounding box not finite or inverted");
    }
  }
  if (r.remaining() != kHeaderStepBytesPerLevel * h.levels) {
    return fail(FormatStatus::kMalformed, why,
                "header length " + std::to_string(length) + " does not match " +
                    std::to_string(h.levels) + " levels");
  }
  h.steps.resize(h.levels);
  for (auto& s : h.steps) {
    for (double& v : s) {
      if (!r.f64(&v) || !std::isfinite(v) || !(v > 0.0)) {
        return fail(FormatStatus::kMalformed, why, "quantization step not finite and positive");
      }
    }
  }
  *out = std::move(h);
  return FormatStatus::kOk;
}

void write_level_chunk_header(ByteWriter& out, const LevelChunkHeader& h) {
  out.u8(h.level);
  out.u8(h.split_kind);
  out.u16(h.part);
  out.u16(h.part_count);
  out.u16(0);
  out.u32(h.first_vertex);
  out.u32(h.vertex_count);
}

FormatStatus parse_level_chunk_header(const uint8_t* payload, size_t length, LevelChunkHeader* out,
                                      std::string* why) {
  ByteReader r(payload, length);
  LevelChunkHeader h;
  uint16_t reserved = 0;
  if (!r.u8(&h.level) || !r.u8(&h.split_kind) || !r.u16(&h.part) || !r.u16(&h.part_count) ||
      !r.u16(&reserved) || !r.u32(&h.first_vertex) || !r.u32(&h.vertex_count)) {
    return fail(FormatStatus::kMalformed, why, "level chunk shorter than its header");
  }
  if (reserved != 0) return fail(FormatStatus::kMalformed, why, "reserved level chunk field set");
  if (h.split_kind != kSplitVertexRange) {
    return fail(FormatStatus::kUnsupportedFeature, why,
                "unknown level split kind " + std::to_string(h.split_kind));
  }
  if (h.part_count == 0 || h.part >= h.part_count) {
    return fail(FormatStatus::kMalformed, why, "level chunk part index out of range");
  }
  *out = h;
  return FormatStatus::kOk;
}

}  // namespace semiwave::format
