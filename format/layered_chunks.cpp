#include "format/layered_chunks.h"

#include <cmath>
#include <cstring>

#include "format/bitplane_coding.h"
#include "format/chunks.h"

namespace semiwave::format {
namespace {

FormatStatus fail(FormatStatus s, std::string* why, const std::string& text) {
  if (why) *why = text;
  return s;
}

}  // namespace

void put_f32(ByteWriter& w, float v) {
  uint32_t bits;
  std::memcpy(&bits, &v, 4);
  w.u32(bits);
}

bool get_f32(ByteReader& r, float* v) {
  uint32_t bits;
  if (!r.u32(&bits)) return false;
  std::memcpy(v, &bits, 4);
  return true;
}

void put_varint(ByteWriter& w, uint32_t v) {
  while (v >= 0x80) {
    w.u8(static_cast<uint8_t>(v | 0x80));
    v >>= 7;
  }
  w.u8(static_cast<uint8_t>(v));
}

bool get_varint(ByteReader& r, uint32_t* v) {
  uint64_t x = 0;
  for (int i = 0; i < 5; ++i) {
    uint8_t b = 0;
    if (!r.u8(&b)) return false;
    x |= static_cast<uint64_t>(b & 0x7F) << (7 * i);
    if ((b & 0x80) == 0) {
      if ((b == 0 && i > 0) || x > 0xFFFFFFFFu) return false;  // not canonical, too large
      *v = static_cast<uint32_t>(x);
      return true;
    }
  }
  return false;
}

std::vector<uint8_t> serialize_layered_header(const LayeredHeader& h) {
  ByteWriter w;
  w.u8(h.transform);
  w.u8(h.levels);
  w.u8(h.update);
  w.u8(0);
  w.u32(h.base_vertex_count);
  w.u32(h.base_face_count);
  w.f64(h.step_normal);
  w.f64(h.step_tangent);
  for (float v : h.bbox_min) put_f32(w, v);
  for (float v : h.bbox_max) put_f32(w, v);
  w.f64(h.step_base);
  return std::move(w.bytes());
}

FormatStatus parse_layered_header(const uint8_t* payload, size_t length, LayeredHeader* out,
                                  std::string* why) {
  if (length != kLayeredHeaderSize) {
    return fail(FormatStatus::kMalformed, why,
                "header of " + std::to_string(length) + " bytes, format 2.0 has " +
                    std::to_string(kLayeredHeaderSize));
  }
  ByteReader r(payload, length);
  LayeredHeader h;
  uint8_t reserved = 0;
  r.u8(&h.transform);
  r.u8(&h.levels);
  r.u8(&h.update);
  r.u8(&reserved);
  r.u32(&h.base_vertex_count);
  r.u32(&h.base_face_count);
  r.f64(&h.step_normal);
  r.f64(&h.step_tangent);
  for (float& v : h.bbox_min) get_f32(r, &v);
  for (float& v : h.bbox_max) get_f32(r, &v);
  r.f64(&h.step_base);
  if (reserved != 0) return fail(FormatStatus::kMalformed, why, "reserved header byte set");
  if (h.transform > kTransformButterflyNormalCrease) {
    return fail(FormatStatus::kUnsupportedFeature, why,
                "unknown wavelet transform " + std::to_string(h.transform));
  }
  if (h.update > kUpdateLoopVertex) {
    return fail(FormatStatus::kUnsupportedFeature, why,
                "unknown lifting update " + std::to_string(h.update));
  }
  if (h.update != kUpdateNone &&
      (h.transform >= kTransformButterflyNormal ||
       (h.update == kUpdateLoopVertex && h.transform != kTransformLoop))) {
    return fail(FormatStatus::kMalformed, why, "this transform takes no such update");
  }
  if (h.levels > kMaxLevels) {
    return fail(FormatStatus::kMalformed, why,
                "level count " + std::to_string(h.levels) + " above " + std::to_string(kMaxLevels));
  }
  if (h.base_vertex_count < 3 || h.base_face_count < 1) {
    return fail(FormatStatus::kMalformed, why, "base mesh needs >= 3 vertices and >= 1 face");
  }
  if (!std::isfinite(h.step_normal) || !(h.step_normal > 0) || !std::isfinite(h.step_tangent) ||
      !(h.step_tangent > 0)) {
    return fail(FormatStatus::kMalformed, why, "quantization step not finite and positive");
  }
  if (!std::isfinite(h.step_base) || h.step_base < 0) {
    return fail(FormatStatus::kMalformed, why, "base step not finite and non-negative");
  }
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(h.bbox_min[k]) || !std::isfinite(h.bbox_max[k]) ||
        h.bbox_min[k] > h.bbox_max[k]) {
      return fail(FormatStatus::kMalformed, why, "bounding box not finite or inverted");
    }
  }
  *out = h;
  return FormatStatus::kOk;
}

void write_layer_chunk_header(ByteWriter& out, const std::vector<LayerUnit>& units) {
  out.u8(static_cast<uint8_t>(units.size()));
  for (const LayerUnit& u : units) {
    out.u8(u.level);
    out.u8(static_cast<uint8_t>(u.plane | (u.continues ? kUnitContinues : 0)));
    put_varint(out, u.first_face);
    put_varint(out, u.face_count);
  }
}

FormatStatus parse_layer_chunk_header(const uint8_t* payload, size_t length, int levels,
                                      uint32_t base_faces, std::vector<LayerUnit>* units,
                                      size_t* header_size, std::string* why, bool base_units) {
  ByteReader r(payload, length);
  uint8_t count = 0;
  if (!r.u8(&count) || count == 0) {
    return fail(FormatStatus::kMalformed, why, "layer chunk without units");
  }
  units->resize(count);
  for (LayerUnit& u : *units) {
    uint8_t plane_byte = 0;
    if (!r.u8(&u.level) || !r.u8(&plane_byte) || !get_varint(r, &u.first_face) ||
        !get_varint(r, &u.face_count)) {
      return fail(FormatStatus::kMalformed, why, "layer chunk shorter than its unit list");
    }
    if ((plane_byte & ~(kUnitContinues | kUnitPlaneMask)) != 0) {
      return fail(FormatStatus::kMalformed, why,
                  "unit's plane byte " + std::to_string(plane_byte) + " sets reserved bits 5-6");
    }
    u.plane = plane_byte & kUnitPlaneMask;
    u.continues = (plane_byte & kUnitContinues) != 0;
    if (u.level == 0 && (!base_units || u.first_face != 0 || u.face_count != base_faces)) {
      return fail(FormatStatus::kMalformed, why,
                  base_units
                      ? "base unit (level 0) on faces " + std::to_string(u.first_face) + " +" +
                            std::to_string(u.face_count) + ", not all " + std::to_string(base_faces)
                      : std::string("base unit (level 0) in a stream whose base step is 0"));
    }
    if (u.level > levels || u.plane > kMaxPlane || u.face_count == 0 ||
        u.first_face >= base_faces || u.face_count > base_faces - u.first_face) {
      return fail(FormatStatus::kMalformed, why,
                  "unit (level " + std::to_string(u.level) + ", plane " + std::to_string(u.plane) +
                      ", faces " + std::to_string(u.first_face) + " +" +
                      std::to_string(u.face_count) + ") outside the stream's " +
                      std::to_string(levels) + " levels, " + std::to_string(base_faces) +
                      " base faces and planes 0.." + std::to_string(kMaxPlane));
    }
  }
  *header_size = r.position();
  return FormatStatus::kOk;
}

}  // namespace semiwave::format
