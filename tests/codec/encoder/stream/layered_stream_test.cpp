// Format 2.0 (spec/FORMAT-2.md) end to end: the complete stream is the 1.0 reconstruction bit
// for bit, every refinement point decodes and brings the mesh closer, pieces of any size give
// the same state, a cut stream is valid, a face group's units refine only that group, base
// units take a coarse base to the encoder's, and continuations carry their predecessor's models.
#include <catch2/catch.hpp>
#include <cstring>

#include "codec/common/semi_regular.h"
#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/stream/procedural.h"
#include "codec/encoder/wavelet/basis_energy.h"
#include "codec/encoder/wavelet/quantize.h"
#include "format/container.h"
#include "format/layered_chunks.h"

using namespace semiwave;
using namespace semiwave::stream;

namespace {

StreamOptions layered_options(int levels, double step) {
  StreamOptions o;
  o.levels = levels;
  o.quantization = wavelet::recommended_quantization(step);
  o.writer.format_major = format::kLayeredMajorVersion;
  return o;
}

std::vector<double> finest(Decoder& d, int level) {
  std::vector<double> xyz;
  std::vector<uint32_t> idx;
  REQUIRE(d.predicted_mesh(level, &xyz, &idx) == SWV_OK);
  return xyz;
}

double squared_error(const std::vector<double>& a, const std::vector<Vec3>& b) {
  REQUIRE(a.size() == 3 * b.size());
  double e = 0;
  for (size_t v = 0; v < b.size(); ++v) {
    const double dx = a[3 * v] - b[v].x, dy = a[3 * v + 1] - b[v].y, dz = a[3 * v + 2] - b[v].z;
    e += dx * dx + dy * dy + dz * dz;
  }
  return e;
}

struct LayerChunk {
  size_t offset = 0, size = 0;
  std::vector<format::LayerUnit> units;
};

std::vector<LayerChunk> layer_chunks(const std::vector<uint8_t>& bytes, int levels,
                                     uint32_t faces) {
  std::vector<LayerChunk> out;
  size_t pos = format::kPreambleSize;
  while (pos < bytes.size()) {
    format::ChunkView c;
    REQUIRE(format::parse_chunk(bytes.data() + pos, bytes.size() - pos, 1u << 30, &c) ==
            format::FormatStatus::kOk);
    if (c.type == format::kChunkLayer) {
      LayerChunk chunk{pos, c.total_size, {}};
      size_t header = 0;
      std::string why;
      REQUIRE(format::parse_layer_chunk_header(c.payload, c.length, levels, faces, &chunk.units,
                                               &header, &why, true) == format::FormatStatus::kOk);
      out.push_back(std::move(chunk));
    }
    pos += c.total_size;
  }
  return out;
}

// The stream with the continuation flag set on `chunk`'s first unit, its CRC written anew.
std::vector<uint8_t> with_first_unit_continuing(const std::vector<uint8_t>& bytes,
                                                const LayerChunk& chunk) {
  std::vector<uint8_t> out = bytes;
  const size_t payload = chunk.offset + 8;
  out[payload + 2] |= format::kUnitContinues;  // unit_count, level, then the plane byte
  format::ByteWriter fixed;
  format::write_chunk(fixed, format::kChunkLayer, out.data() + payload,
                      chunk.size - format::kChunkOverhead);
  std::copy(fixed.bytes().begin(), fixed.bytes().end(), out.begin() + chunk.offset);
  return out;
}

}  // namespace

TEST_CASE("2.0: the complete stream decodes to the 1.0 reconstruction bit for bit",
          "[stream][layered]") {
  for (int splits : {0, 1}) {
    StreamOptions two = layered_options(3, 1.0 / 2048);
    StreamOptions one = two;
    one.writer.format_major = format::kMajorVersion;
    auto in = procedural_stream_input(two, splits);
    REQUIRE(in.is_ok());
    auto a = encode_stream(in.value());
    REQUIRE(a.is_ok());
    StreamInput in1 = in.value();
    in1.options = one;
    auto b = encode_stream(in1);
    REQUIRE(b.is_ok());
    CHECK(a.value().bytes[4] == 2);
    CHECK(b.value().bytes[4] == 1);
    Decoder d2, d1;
    REQUIRE(d2.feed(a.value().bytes) == SWV_OK);
    REQUIRE(d2.finish() == SWV_OK);
    REQUIRE(d1.feed(b.value().bytes) == SWV_OK);
    REQUIRE(d2.levels_ready() == 4);
    for (int k = 0; k <= 3; ++k) {
      std::vector<double> x1, x2;
      std::vector<uint32_t> i1, i2;
      REQUIRE(d1.mesh(k, &x1, &i1) == SWV_OK);
      REQUIRE(d2.mesh(k, &x2, &i2) == SWV_OK);
      CHECK(x1 == x2);
      CHECK(i1 == i2);
    }
    swv_header_info info;
    REQUIRE(swv_decoder_header_info(d2.get(), &info) == SWV_OK);
    CHECK(info.format_major == 2);
    CHECK(info.levels == 3);
  }
}

TEST_CASE("2.0: refinement points decode, in pieces of any size, and converge",
          "[stream][layered]") {
  auto in = procedural_stream_input(layered_options(3, 1.0 / 4096), 1);
  REQUIRE(in.is_ok());
  auto e = encode_stream(in.value());
  REQUIRE(e.is_ok());
  const std::vector<uint8_t>& bytes = e.value().bytes;
  const std::vector<Vec3>& target = e.value().reconstruction[3];
  std::vector<size_t> points = {e.value().stats.preamble_and_header_bytes +
                                e.value().stats.level_bytes[0]};
  for (size_t p : e.value().stats.refinement_points) points.push_back(p);
  REQUIRE(points.size() >= 10);
  Decoder whole;
  size_t fed = 0;
  std::vector<double> errors;
  int previous_ready = 0;
  for (size_t p : points) {
    REQUIRE(whole.feed(bytes.data() + fed, p - fed) == SWV_OK);
    fed = p;
    CHECK(whole.levels_ready() >= previous_ready);
    previous_ready = whole.levels_ready();
    errors.push_back(squared_error(finest(whole, 3), target));
  }
  CHECK(errors.back() == 0.0);
  size_t decreases = 0;
  for (size_t i = 1; i < errors.size(); ++i) {
    CHECK(errors[i] <= errors[0]);
    decreases += errors[i] < errors[i - 1];
  }
  CHECK(decreases * 4 >= 3 * (errors.size() - 1));  // the order is by estimated gain
  REQUIRE(whole.feed(bytes.data() + fed, bytes.size() - fed) == SWV_OK);
  REQUIRE(whole.finish() == SWV_OK);
  // Byte by byte: every prefix is accepted, and the end state is the same.
  Decoder bytewise;
  for (uint8_t b : bytes) REQUIRE(bytewise.feed(&b, 1) == SWV_OK);
  REQUIRE(bytewise.finish() == SWV_OK);
  CHECK(finest(bytewise, 3) == finest(whole, 3));
  // A prefix between two points shows the earlier point; finish() reports the truncation.
  Decoder cut;
  REQUIRE(cut.feed(bytes.data(), points[5] + 3) == SWV_OK);
  CHECK(squared_error(finest(cut, 3), target) == errors[5]);
  CHECK(cut.finish() == SWV_ERROR_TRUNCATED);
}

TEST_CASE("2.0: plane gains measured by synthesis order the units, not the content",
          "[stream][layered]") {
  const StreamOptions measured = layered_options(3, 1.0 / 4096);
  auto in = procedural_stream_input(measured, 1);
  REQUIRE(in.is_ok());
  auto e = encode_stream(in.value());
  REQUIRE(e.is_ok());
  const TriMesh& base = in.value().base.decoded;
  auto hierarchy =
      SemiRegularHierarchy::build(static_cast<uint32_t>(base.positions.size()), base.triangles, 3);
  REQUIRE(hierarchy.is_ok());
  for (int threads : {1, 2}) {
    auto d = wavelet::level_plane_distortion(hierarchy.value(), measured.transform, measured.update,
                                             e.value().levels, e.value().reconstruction, threads);
    REQUIRE(d.is_ok());
    REQUIRE(d.value().size() == 4);
    for (int j = 1; j <= 3; ++j) {
      const std::vector<double>& dj = d.value()[j];
      REQUIRE(dj.size() >= 3);
      CHECK(dj[0] == 0.0);  // every plane: the complete reconstruction, exactly
      for (double x : dj) CHECK(x <= dj.back());
      CHECK(dj.back() > dj[1]);  // the level zeroed moves the finest level more than its last bit
    }
  }
  // The linear estimate orders the same units differently; the complete stream is the same.
  StreamInput linear = in.value();
  linear.options.writer.layered.measured_plane_gains = false;
  auto l = encode_stream(linear);
  REQUIRE(l.is_ok());
  CHECK(l.value().bytes != e.value().bytes);
  Decoder a, b;
  REQUIRE(a.feed(e.value().bytes) == SWV_OK);
  REQUIRE(b.feed(l.value().bytes) == SWV_OK);
  REQUIRE(a.finish() == SWV_OK);
  REQUIRE(b.finish() == SWV_OK);
  CHECK(finest(a, 3) == finest(b, 3));
}

TEST_CASE("2.0: --bytes cuts at a refinement point into a complete stream", "[stream][layered]") {
  StreamOptions o = layered_options(3, 1.0 / 4096);
  auto in = procedural_stream_input(o, 1);
  REQUIRE(in.is_ok());
  auto full = encode_stream(in.value());
  REQUIRE(full.is_ok());
  const auto& points = full.value().stats.refinement_points;
  const size_t budget = points[points.size() / 2] + format::kChunkOverhead + 5;
  StreamInput cut_input = in.value();
  cut_input.options.writer.layered.max_bytes = budget;
  auto cut = encode_stream(cut_input);
  REQUIRE(cut.is_ok());
  const auto& bytes = cut.value().bytes;
  CHECK(bytes.size() <= budget);
  CHECK(bytes.size() == points[points.size() / 2] + format::kChunkOverhead);
  CHECK(cut.value().stats.complete_bytes == full.value().bytes.size());
  Decoder a, b;
  REQUIRE(a.feed(bytes) == SWV_OK);
  REQUIRE(a.finish() == SWV_OK);  // DONE right after the last unit kept
  REQUIRE(b.feed(full.value().bytes.data(), points[points.size() / 2]) == SWV_OK);
  CHECK(finest(a, 3) == finest(b, 3));
  cut_input.options.writer.layered.max_bytes = 100;  // not even the base mesh
  CHECK(encode_stream(cut_input).status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("2.0: face groups split every unit; corrupt units are refused whole",
          "[stream][layered]") {
  StreamOptions o = layered_options(2, 1.0 / 1024);
  o.writer.layered.regions = 4;
  auto in = procedural_stream_input(o, 1);
  REQUIRE(in.is_ok());
  auto e = encode_stream(in.value());
  REQUIRE(e.is_ok());
  const std::vector<uint8_t>& bytes = e.value().bytes;
  // Every unit covers one of the 4 groups of the 80 base faces.
  size_t pos = format::kPreambleSize, units = 0;
  while (pos < bytes.size()) {
    format::ChunkView c;
    REQUIRE(format::parse_chunk(bytes.data() + pos, bytes.size() - pos, 1u << 30, &c) ==
            format::FormatStatus::kOk);
    if (c.type == format::kChunkLayer) {
      std::vector<format::LayerUnit> list;
      size_t header = 0;
      std::string why;
      REQUIRE(format::parse_layer_chunk_header(c.payload, c.length, 2, 80, &list, &header, &why) ==
              format::FormatStatus::kOk);
      for (const auto& u : list) CHECK(u.face_count == 20);
      units += list.size();
      // A coded byte changed (CRC fixed up): refused or decoded, never a crash; the units
      // of a refused chunk are not applied.
      std::vector<uint8_t> c2(bytes.begin(), bytes.begin() + pos + c.total_size);
      c2[pos + 8 + header] ^= 0x5A;
      format::ByteWriter fixed;
      format::write_chunk(fixed, c.type, c2.data() + pos + 8, c.length);
      std::copy(fixed.bytes().begin(), fixed.bytes().end(), c2.begin() + pos);
      Decoder before, d;
      REQUIRE(before.feed(bytes.data(), pos) == SWV_OK);
      const swv_status s = d.feed(c2);
      CHECK((s == SWV_OK || s == SWV_ERROR_COEFFICIENTS));
      if (s == SWV_ERROR_COEFFICIENTS) {
        CHECK(d.error_message().find("LAYR") != std::string::npos);
        CHECK(finest(d, 2) == finest(before, 2));
      }
    }
    pos += c.total_size;
  }
  CHECK(units % 4 == 0);
  Decoder d;
  REQUIRE(d.feed(bytes) == SWV_OK);
  REQUIRE(d.finish() == SWV_OK);
  CHECK(squared_error(finest(d, 2), e.value().reconstruction[2]) == 0.0);
}

TEST_CASE("2.0 region streams: one group per chunk, the unsplit reconstruction, cut with its index",
          "[stream][layered][regions]") {
  StreamOptions o = layered_options(3, 1.0 / 2048);
  auto in = procedural_stream_input(o, 1);  // 320 base faces
  REQUIRE(in.is_ok());
  auto plain = encode_stream(in.value());
  REQUIRE(plain.is_ok());
  StreamInput regional = in.value();
  regional.options.writer.layered.regions = 8;
  regional.options.writer.layered.region_index = true;
  auto e = encode_stream(regional);
  REQUIRE(e.is_ok());
  const auto& bytes = e.value().bytes;
  CHECK(e.value().stats.region_index_bytes > format::kChunkOverhead);
  Decoder full, unsplit;
  REQUIRE(full.feed(bytes) == SWV_OK);
  REQUIRE(full.finish() == SWV_OK);
  REQUIRE(unsplit.feed(plain.value().bytes) == SWV_OK);
  // The same integers in other units: the complete streams decode to the same mesh.
  CHECK(finest(full, 3) == finest(unsplit, 3));
  swv_region_index_info info;
  REQUIRE(full.region_index(&info) == SWV_OK);
  CHECK(info.region_count == 8);
  CHECK(info.chunk_count == e.value().stats.refinement_points.size());
  CHECK(info.end_offset + format::kChunkOverhead == bytes.size());
  std::vector<int> chunks_per_region(8, 0);
  for (uint32_t i = 0; i < info.chunk_count; ++i) {
    swv_indexed_chunk c;
    REQUIRE(full.indexed_chunk(i, &c) == SWV_OK);
    CHECK(c.offset + c.size == e.value().stats.refinement_points[i]);
    ++chunks_per_region[c.region];
  }
  for (int n : chunks_per_region) CHECK(n > 1);
  const uint32_t all_chunks = info.chunk_count;
  // Cut at half the size: the index lists only the chunks kept, and the cut stream decodes.
  regional.options.writer.layered.max_bytes = bytes.size() / 2;
  auto cut = encode_stream(regional);
  REQUIRE(cut.is_ok());
  CHECK(cut.value().bytes.size() <= bytes.size() / 2);
  CHECK(cut.value().stats.complete_bytes == bytes.size());
  Decoder d;
  REQUIRE(d.feed(cut.value().bytes) == SWV_OK);
  REQUIRE(d.finish() == SWV_OK);
  REQUIRE(d.region_index(&info) == SWV_OK);
  CHECK(info.chunk_count == cut.value().stats.refinement_points.size());
  CHECK(info.chunk_count > 0);
  CHECK(info.chunk_count < all_chunks);
  // A region stream has no continuations (its chunks come in any order): the writer sets none,
  // and one set by hand in the second chunk, after its group's first, is refused.
  const std::vector<LayerChunk> chunks = layer_chunks(bytes, 3, 320);
  for (const LayerChunk& c : chunks) {
    for (const format::LayerUnit& u : c.units) CHECK_FALSE(u.continues);
  }
  REQUIRE(chunks.size() > 1);
  Decoder r;
  CHECK(r.feed(with_first_unit_continuing(bytes, chunks[1])) == SWV_ERROR_MALFORMED);
  CHECK(r.error_message().find("in a region stream") != std::string::npos);
}

TEST_CASE("2.0 base units: a coarse base refined to the reconstruction bit for bit",
          "[stream][layered]") {
  const StreamOptions o = layered_options(3, 1.0 / 4096);
  auto in = procedural_stream_input(o, 1, {}, 6);  // 14-bit base from 6 bits
  auto full = procedural_stream_input(o, 1);
  REQUIRE(in.is_ok());
  REQUIRE(full.is_ok());
  const StreamInput& input = in.value();
  const BaseRefinement& r = input.base_refinement;
  REQUIRE(r.step > 0);
  const std::vector<Vec3>& refined = input.base.decoded.positions;
  const std::vector<Vec3>& fine = full.value().base.decoded.positions;
  REQUIRE(refined.size() == fine.size());
  REQUIRE(input.base.decoded.triangles == full.value().base.decoded.triangles);
  double refined_error = 0, coarse_error = 0;
  for (size_t v = 0; v < fine.size(); ++v) {
    for (int c = 0; c < 3; ++c) {
      refined_error = std::max(refined_error, std::abs(refined[v][c] - fine[v][c]));
      coarse_error = std::max(coarse_error, std::abs(r.coarse[v][c] - fine[v][c]));
    }
  }
  CHECK(refined_error <= 0.5 * r.step * (1 + 1e-9));
  CHECK(coarse_error > 16 * r.step);

  auto e = encode_stream(input);
  REQUIRE(e.is_ok());
  const std::vector<uint8_t>& bytes = e.value().bytes;
  const size_t base_end =
      e.value().stats.preamble_and_header_bytes + e.value().stats.level_bytes[0];
  // Level 0's planes arrive in order, each one unit over every base face.
  std::vector<int> base_planes;
  std::vector<size_t> chunk_ends;
  size_t pos = format::kPreambleSize, head_at = 0;
  while (pos < bytes.size()) {
    format::ChunkView c;
    REQUIRE(format::parse_chunk(bytes.data() + pos, bytes.size() - pos, 1u << 30, &c) ==
            format::FormatStatus::kOk);
    if (c.type == format::kChunkHeader) head_at = pos;
    if (c.type == format::kChunkLayer) {
      std::vector<format::LayerUnit> list;
      size_t header = 0;
      std::string why;
      REQUIRE(format::parse_layer_chunk_header(c.payload, c.length, 3, 80, &list, &header, &why,
                                               true) == format::FormatStatus::kOk);
      for (const auto& u : list) {
        if (u.level != 0) continue;
        CHECK(u.first_face == 0);
        CHECK(u.face_count == 80);
        base_planes.push_back(u.plane);
      }
      chunk_ends.push_back(pos + c.total_size);
    }
    pos += c.total_size;
  }
  REQUIRE(base_planes.size() >= 6);
  for (size_t i = 1; i < base_planes.size(); ++i) CHECK(base_planes[i] == base_planes[i - 1] - 1);
  CHECK(base_planes.back() == 0);

  auto level0 = [](Decoder& d) {
    std::vector<double> xyz;
    std::vector<uint32_t> idx;
    REQUIRE(d.mesh(0, &xyz, &idx) == SWV_OK);
    return xyz;
  };
  auto base_error = [&](const std::vector<double>& xyz) { return squared_error(xyz, refined); };
  // BASE alone: the coarse base; then every refinement point brings level 0 closer, and the
  // complete stream is the encoder's reconstruction, level 0 and level 3.
  Decoder d;
  REQUIRE(d.feed(bytes.data(), base_end) == SWV_OK);
  CHECK(squared_error(level0(d), r.coarse) == 0.0);
  size_t fed = base_end;
  double previous = base_error(level0(d));
  for (size_t end : chunk_ends) {
    REQUIRE(d.feed(bytes.data() + fed, end - fed) == SWV_OK);
    fed = end;
    const double now = base_error(level0(d));
    CHECK(now <= previous);
    previous = now;
  }
  REQUIRE(d.feed(bytes.data() + fed, bytes.size() - fed) == SWV_OK);
  REQUIRE(d.finish() == SWV_OK);
  CHECK(base_error(level0(d)) == 0.0);
  CHECK(squared_error(finest(d, 3), e.value().reconstruction[3]) == 0.0);

  // The stream with HEAD's step_base (payload offset 52) replaced, its CRC written anew.
  auto with_step_base = [&](double step_base) {
    std::vector<uint8_t> changed = bytes;
    std::memcpy(changed.data() + head_at + 8 + 52, &step_base, 8);
    format::ByteWriter fixed;
    format::write_chunk(fixed, format::kChunkHeader, changed.data() + head_at + 8,
                        format::kLayeredHeaderSize);
    std::copy(fixed.bytes().begin(), fixed.bytes().end(), changed.begin() + head_at);
    return changed;
  };
  // step_base 0: the stream's base units are malformed.
  Decoder z;
  CHECK(z.feed(with_step_base(0.0)) == SWV_ERROR_MALFORMED);
  CHECK(z.error_message().find("level 0") != std::string::npos);
  // A step_base so large that a refined coordinate overflows: refused, not returned.
  Decoder h;
  CHECK(h.feed(with_step_base(1e308)) == SWV_ERROR_MALFORMED);
  CHECK(h.error_message().find("non-finite") != std::string::npos);
  // A region stream has no base units: the writer refuses them.
  StreamInput regions = input;
  regions.options.writer.layered.regions = 4;
  regions.options.writer.layered.region_index = true;
  CHECK(encode_stream(regions).status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("2.0 continuations: a large unit goes in face ranges that continue its models",
          "[stream][layered]") {
  StreamOptions o = layered_options(3, 1.0 / 4096);
  o.writer.layered.split_share = 1;
  auto in = procedural_stream_input(o, 1);
  REQUIRE(in.is_ok());
  auto split = encode_stream(in.value());
  StreamInput whole_units = in.value();
  whole_units.options.writer.layered.split_share = 0;
  auto whole = encode_stream(whole_units);
  REQUIRE(split.is_ok());
  REQUIRE(whole.is_ok());
  const std::vector<uint8_t>& bytes = split.value().bytes;
  const std::vector<LayerChunk> chunks = layer_chunks(bytes, 3, 80);
  // Every continuation follows its predecessor in stream order: same level and plane, the
  // faces right before its own.
  size_t continuations = 0, starts = 0;
  const format::LayerUnit* previous = nullptr;
  for (const LayerChunk& c : chunks) {
    starts += c.units.front().continues;
    for (const format::LayerUnit& u : c.units) {
      if (u.continues) {
        ++continuations;
        REQUIRE(previous != nullptr);
        CHECK(format::continues_unit(*previous, u));
      }
      previous = &u;
    }
  }
  CHECK(starts >= 1);  // some continue across a chunk boundary, a refinement point inside a unit
  // Without split_share only the units above chunk_cap go in parts (continuations too).
  size_t capped = 0;
  for (const LayerChunk& c : layer_chunks(whole.value().bytes, 3, 80)) {
    for (const format::LayerUnit& u : c.units) capped += u.continues;
  }
  CHECK(continuations > capped);
  CHECK(split.value().stats.refinement_points.size() >
        whole.value().stats.refinement_points.size());
  // Both complete streams are the encoder's reconstruction bit for bit.
  for (const auto* e : {&split.value(), &whole.value()}) {
    Decoder d;
    REQUIRE(d.feed(e->bytes) == SWV_OK);
    REQUIRE(d.finish() == SWV_OK);
    CHECK(squared_error(finest(d, 3), e->reconstruction[3]) == 0.0);
  }

  // A chunk that starts with a continuation, fed after a stream without its predecessor's
  // chunk: refused as malformed, not decoded with the wrong models.
  size_t k = 1;
  while (k < chunks.size() && !chunks[k].units.front().continues) ++k;
  REQUIRE(k < chunks.size());
  std::vector<uint8_t> dropped(bytes.begin(), bytes.begin() + chunks[k - 1].offset);
  dropped.insert(dropped.end(), bytes.begin() + chunks[k].offset, bytes.end());
  Decoder d;
  CHECK(d.feed(dropped) == SWV_ERROR_MALFORMED);
  CHECK(d.error_message().find(" continues ") != std::string::npos);
  // The flag set on the stream's first unit (CRC written anew): nothing to continue.
  Decoder f;
  CHECK(f.feed(with_first_unit_continuing(bytes, chunks[0])) == SWV_ERROR_MALFORMED);
  CHECK(f.error_message().find("continues no unit") != std::string::npos);
}
