// Streams that are well framed (valid CRCs) but wrong inside: every field the decoder reads
// is checked, with an error naming the chunk; limits refuse before allocating.
#include <zstd.h>

#include <catch2/catch.hpp>

#include "format/chunks.h"
#include "format/coefficient_layout.h"
#include "format/container.h"
#include "tests/codec/decoder/decoder_test_util.h"

using namespace semiwave;
using namespace semiwave::test;

namespace {

struct Chunk {
  uint32_t type;
  std::vector<uint8_t> payload;
};

std::vector<Chunk> split_chunks(const std::vector<uint8_t>& s) {
  std::vector<Chunk> out;
  size_t pos = format::kPreambleSize;
  while (pos < s.size()) {
    format::ChunkView c;
    REQUIRE(format::parse_chunk(s.data() + pos, s.size() - pos, 1u << 30, &c) ==
            format::FormatStatus::kOk);
    out.push_back({c.type, std::vector<uint8_t>(c.payload, c.payload + c.length)});
    pos += c.total_size;
  }
  return out;
}

std::vector<uint8_t> join(const std::vector<Chunk>& chunks) {
  format::ByteWriter w;
  format::write_preamble(w);
  for (const Chunk& c : chunks) format::write_chunk(w, c.type, c.payload.data(), c.payload.size());
  return w.bytes();
}

struct Outcome {
  swv_status status;
  std::string message;
  int levels;
};

Outcome decode(const std::vector<uint8_t>& bytes, const swv_limits* limits = nullptr) {
  Decoder d(limits);
  swv_status s = d.feed(bytes);
  if (s == SWV_OK) s = d.finish();
  return {s, d.error_message(), d.levels_ready()};
}

std::vector<uint8_t> zstd_content(const std::vector<uint8_t>& level_payload) {
  const uint8_t* frame = level_payload.data() + format::kLevelChunkHeaderSize;
  const size_t size = level_payload.size() - format::kLevelChunkHeaderSize;
  const unsigned long long n = ZSTD_getFrameContentSize(frame, size);
  REQUIRE(n < (1u << 24));
  std::vector<uint8_t> content(n);
  REQUIRE(ZSTD_decompress(content.data(), content.size(), frame, size) == n);
  return content;
}

// The LEVL payload with its zstd frame replaced by one holding `content`.
std::vector<uint8_t> with_content(const std::vector<uint8_t>& level_payload,
                                  const std::vector<uint8_t>& content) {
  std::vector<uint8_t> p(level_payload.begin(),
                         level_payload.begin() + format::kLevelChunkHeaderSize);
  std::vector<uint8_t> frame(ZSTD_compressBound(content.size()));
  const size_t z = ZSTD_compress(frame.data(), frame.size(), content.data(), content.size(), 3);
  REQUIRE(!ZSTD_isError(z));
  p.insert(p.end(), frame.begin(), frame.begin() + z);
  return p;
}

}  // namespace

TEST_CASE("re-framed golden stream decodes; ancillary chunks are skipped", "[errors]") {
  const auto bytes = golden_stream("ico_loop_j3");
  auto chunks = split_chunks(bytes);
  REQUIRE(chunks.size() == 6);  // HEAD BASE LEVL LEVL LEVL DONE
  CHECK(join(chunks) == bytes);
  auto with_meta = chunks;
  with_meta.insert(with_meta.begin() + 2, {format::fourcc("meta"), {1, 2, 3}});
  with_meta.insert(with_meta.begin() + 5, {format::fourcc("tEXt"), {}});
  const Outcome o = decode(join(with_meta));
  CHECK(o.status == SWV_OK);
  CHECK(o.levels == 4);
}

TEST_CASE("chunk order and unknown critical chunks", "[errors]") {
  const auto chunks = split_chunks(golden_stream("ico_loop_j3"));
  auto c = chunks;
  c.insert(c.begin() + 2, {format::fourcc("XTRA"), {}});
  Outcome o = decode(join(c));
  CHECK(o.status == SWV_ERROR_UNSUPPORTED_FEATURE);
  CHECK(o.message.find("chunk #2 'XTRA'") != std::string::npos);
  CHECK(o.levels == 1);
  c = chunks;
  std::swap(c[0], c[1]);
  CHECK(decode(join(c)).status == SWV_ERROR_MALFORMED);
  c = chunks;
  std::swap(c[2], c[3]);  // level 2 before level 1
  o = decode(join(c));
  CHECK(o.status == SWV_ERROR_MALFORMED);
  CHECK(o.message.find("expected level 1") != std::string::npos);
  c = chunks;
  c.erase(c.begin() + 4);  // DONE after level 2 of 3
  CHECK(decode(join(c)).status == SWV_ERROR_MALFORMED);
  c = chunks;
  c.insert(c.begin() + 2, chunks[1]);  // two base meshes
  CHECK(decode(join(c)).status == SWV_ERROR_MALFORMED);
  c = chunks;
  c.insert(c.begin() + 5, chunks[4]);  // a level 4 the header does not have
  CHECK(decode(join(c)).status == SWV_ERROR_MALFORMED);
  c = chunks;
  c.back().payload.push_back(0);  // non-empty end chunk
  CHECK(decode(join(c)).status == SWV_ERROR_MALFORMED);
}

TEST_CASE("header fields are checked", "[errors]") {
  const auto chunks = split_chunks(golden_stream("ico_loop_j3"));
  auto c = chunks;
  c[0].payload[4] = 9;  // transform
  Outcome o = decode(join(c));
  CHECK(o.status == SWV_ERROR_UNSUPPORTED_FEATURE);
  CHECK(o.message.find("chunk #0 'HEAD'") != std::string::npos);
  c = chunks;
  c[0].payload[1] = 1;  // reserved flags
  CHECK(decode(join(c)).status == SWV_ERROR_MALFORMED);
  c = chunks;
  c[0].payload[8] = 13;  // base vertex count 13, Draco has 12
  o = decode(join(c));
  CHECK(o.status == SWV_ERROR_BASE_MESH);
  CHECK(o.message.find("the header says 13") != std::string::npos);
}

TEST_CASE("Draco and zstd failures are clean errors", "[errors]") {
  const auto chunks = split_chunks(golden_stream("ico_loop_j3"));
  auto c = chunks;
  c[1].payload.resize(c[1].payload.size() / 2);
  Outcome o = decode(join(c));
  CHECK(o.status == SWV_ERROR_BASE_MESH);
  CHECK(o.message.find("chunk #1 'BASE'") != std::string::npos);
  c = chunks;
  for (size_t i = 8; i < c[1].payload.size(); ++i) c[1].payload[i] ^= 0x5A;
  CHECK(decode(join(c)).status == SWV_ERROR_BASE_MESH);
  c = chunks;
  c[1].payload.clear();
  CHECK(decode(join(c)).status == SWV_ERROR_BASE_MESH);
  for (size_t cut : {size_t{0}, size_t{1}, size_t{5}}) {
    c = chunks;
    c[3].payload.resize(format::kLevelChunkHeaderSize + cut);
    o = decode(join(c));
    CHECK(o.status == SWV_ERROR_COEFFICIENTS);
    CHECK(o.message.find("chunk #3 'LEVL' (level 2)") != std::string::npos);
    CHECK(o.levels == 2);
  }
  c = chunks;
  c[3].payload.pop_back();  // zstd frame cut short
  CHECK(decode(join(c)).status == SWV_ERROR_COEFFICIENTS);
  c = chunks;
  c[3].payload.push_back(0);  // bytes after the zstd frame
  CHECK(decode(join(c)).status == SWV_ERROR_COEFFICIENTS);
  c = chunks;
  c[2].payload = chunks[3].payload;  // level 2's data labelled level 1
  c[2].payload[0] = 1;
  o = decode(join(c));
  CHECK(o.status == SWV_ERROR_MALFORMED);  // vertex range does not match level 1
}

TEST_CASE("coefficient coding 1: layout bytes and contents are checked", "[errors][coding]") {
  const auto chunks = split_chunks(golden_stream("ico_layouts_j3"));
  REQUIRE(chunks[0].payload[6] == format::kCodingPerPartLayout);
  CHECK(decode(join(chunks)).status == SWV_OK);
  // The first part of each layout, as the writer chose them.
  size_t planar = 0, runs = 0;
  for (size_t i = 2; i + 1 < chunks.size(); ++i) {
    const uint8_t layout = zstd_content(chunks[i].payload)[0];
    if (layout == format::kLayoutPlanar && planar == 0) planar = i;
    if (layout == format::kLayoutZeroRuns && runs == 0) runs = i;
  }
  REQUIRE(planar != 0);
  REQUIRE(runs != 0);
  for (size_t i : {planar, runs}) {
    INFO("chunk " << i);
    const std::vector<uint8_t> good = zstd_content(chunks[i].payload);
    auto c = chunks;
    c[i].payload = with_content(chunks[i].payload, good);  // re-compressed: same coefficients
    CHECK(decode(join(c)).status == SWV_OK);
    for (uint8_t layout : {uint8_t{2}, uint8_t{0x80}, uint8_t{0xFF}}) {
      auto bad = good;
      bad[0] = layout;
      c[i].payload = with_content(chunks[i].payload, bad);
      const Outcome o = decode(join(c));
      CHECK(o.status == SWV_ERROR_COEFFICIENTS);
      CHECK(o.message.find("unknown part layout " + std::to_string(layout)) != std::string::npos);
      CHECK(o.message.find("chunk #" + std::to_string(i) + " 'LEVL'") != std::string::npos);
    }
    auto shorter = good;
    shorter.pop_back();
    c[i].payload = with_content(chunks[i].payload, shorter);
    CHECK(decode(join(c)).status == SWV_ERROR_COEFFICIENTS);
    auto longer = good;
    longer.push_back(0);
    c[i].payload = with_content(chunks[i].payload, longer);
    CHECK(decode(join(c)).status == SWV_ERROR_COEFFICIENTS);
    // The other layout's reading of the same bytes is refused too.
    auto other = good;
    other[0] ^= 1;
    c[i].payload = with_content(chunks[i].payload, other);
    CHECK(decode(join(c)).status == SWV_ERROR_COEFFICIENTS);
  }
  // Declared content sizes outside [4, 18 n + 4] are refused before decompressing.
  const uint32_t n = format::load_u32(chunks[runs].payload.data() + 12);
  for (size_t size : {size_t{3}, size_t{18} * n + 5}) {
    auto c = chunks;
    c[runs].payload = with_content(chunks[runs].payload, std::vector<uint8_t>(size, 0));
    const Outcome o = decode(join(c));
    CHECK(o.status == SWV_ERROR_COEFFICIENTS);
    CHECK(o.message.find("impossible for " + std::to_string(n) + " vertices") != std::string::npos);
  }
  // A coding the decoder does not know is an unsupported feature, named in the header.
  auto c = chunks;
  c[0].payload[6] = 2;
  const Outcome o = decode(join(c));
  CHECK(o.status == SWV_ERROR_UNSUPPORTED_FEATURE);
  CHECK(o.message.find("unknown coefficient coding 2") != std::string::npos);
}

TEST_CASE("level parts must tile the level's new vertices in order", "[errors]") {
  const auto chunks = split_chunks(golden_stream("ico_butterfly_update_split_j2"));
  REQUIRE(chunks.size() > 5);  // level 2 has several parts
  CHECK(decode(join(chunks)).status == SWV_OK);
  auto c = chunks;
  std::swap(c[3], c[4]);
  Outcome o = decode(join(c));
  CHECK(o.status == SWV_ERROR_MALFORMED);
  CHECK(o.message.find("expected part 0") != std::string::npos);
  c = chunks;
  c.erase(c.begin() + 4);
  CHECK(decode(join(c)).status == SWV_ERROR_MALFORMED);
  c = chunks;
  c[3].payload[8] = 1;  // first vertex 1 instead of 0
  CHECK(decode(join(c)).status == SWV_ERROR_MALFORMED);
}

TEST_CASE("limits are enforced before allocation", "[errors][limits]") {
  const auto bytes = golden_stream("ico_loop_j3");
  swv_limits l{};
  l.max_faces = 1279;  // the finest level has 1280
  Outcome o = decode(bytes, &l);
  CHECK(o.status == SWV_ERROR_LIMIT_EXCEEDED);
  CHECK(o.message.find("chunk #0 'HEAD'") != std::string::npos);
  CHECK(o.levels == 0);
  l = swv_limits{};
  l.max_vertices = 641;
  o = decode(bytes, &l);
  CHECK(o.status == SWV_ERROR_LIMIT_EXCEEDED);
  CHECK(o.message.find("'BASE'") != std::string::npos);
  l = swv_limits{};
  l.max_levels = 2;
  CHECK(decode(bytes, &l).status == SWV_ERROR_LIMIT_EXCEEDED);
  l = swv_limits{};
  l.max_chunk_bytes = 100;
  o = decode(bytes, &l);
  CHECK(o.status == SWV_ERROR_LIMIT_EXCEEDED);
  CHECK(o.message.find("max_chunk_bytes") != std::string::npos);
  l = swv_limits{};
  l.max_stream_bytes = bytes.size() - 1;
  CHECK(decode(bytes, &l).status == SWV_ERROR_LIMIT_EXCEEDED);
  l.max_stream_bytes = bytes.size();
  CHECK(decode(bytes, &l).status == SWV_OK);
  // A length field claiming 4 GiB is refused at once, not awaited.
  auto c = bytes;
  const size_t second_chunk_length = 8 + 8 + 4 + format::load_u32(&bytes[12]) + 4;
  c[second_chunk_length] = 0xFF;
  c[second_chunk_length + 1] = 0xFF;
  c[second_chunk_length + 2] = 0xFF;
  c[second_chunk_length + 3] = 0xFF;
  Decoder d;
  CHECK(d.feed(c.data(), second_chunk_length + 4) == SWV_ERROR_LIMIT_EXCEEDED);
}

TEST_CASE("C API: arguments, size queries, buffers, names", "[api]") {
  const auto bytes = golden_stream("ico_loop_j3");
  swv_decoder* d = swv_decoder_create(nullptr);
  REQUIRE(d != nullptr);
  swv_header_info info;
  CHECK(swv_decoder_header_info(d, &info) == SWV_ERROR_LEVEL_NOT_READY);
  CHECK(swv_decoder_feed(d, nullptr, 0) == SWV_OK);
  CHECK(swv_decoder_feed(d, nullptr, 5) == SWV_ERROR_INVALID_ARGUMENT);
  CHECK(swv_decoder_error(d) == SWV_OK);  // a caller bug is not sticky
  REQUIRE(swv_decoder_feed(d, bytes.data(), bytes.size()) == SWV_OK);
  REQUIRE(swv_decoder_header_info(d, &info) == SWV_OK);
  CHECK(info.levels == 3);
  CHECK(info.transform == 1);
  CHECK(info.base_face_count == 20);
  CHECK(info.format_major == 1);
  size_t v = 0, t = 0;
  CHECK(swv_decoder_mesh(d, 4, nullptr, 0, nullptr, 0, &v, &t) == SWV_ERROR_LEVEL_NOT_READY);
  CHECK(swv_decoder_mesh(d, -1, nullptr, 0, nullptr, 0, &v, &t) == SWV_ERROR_LEVEL_NOT_READY);
  REQUIRE(swv_decoder_mesh(d, 3, nullptr, 0, nullptr, 0, &v, &t) == SWV_OK);
  CHECK(v == 642);
  CHECK(t == 1280);
  std::vector<float> xyz(3 * v, -7.0f);
  std::vector<uint32_t> idx(3 * t);
  CHECK(swv_decoder_mesh(d, 3, xyz.data(), v - 1, idx.data(), idx.size(), &v, &t) ==
        SWV_ERROR_BUFFER_TOO_SMALL);
  CHECK(xyz[0] == -7.0f);  // nothing written on failure
  CHECK(swv_decoder_mesh(d, 3, xyz.data(), v, idx.data(), idx.size() - 1, &v, &t) ==
        SWV_ERROR_BUFFER_TOO_SMALL);
  REQUIRE(swv_decoder_mesh(d, 3, xyz.data(), v, idx.data(), idx.size(), nullptr, nullptr) ==
          SWV_OK);
  std::vector<double> dxyz(3 * v);
  REQUIRE(swv_decoder_mesh_double(d, 3, dxyz.data(), v, nullptr, 0, nullptr, nullptr) == SWV_OK);
  for (size_t i = 0; i < xyz.size(); ++i) CHECK(xyz[i] == static_cast<float>(dxyz[i]));
  for (uint32_t i : idx) CHECK(i < v);
  CHECK(swv_decoder_complete(d) == 1);
  CHECK(swv_decoder_finish(d) == SWV_OK);
  swv_decoder_destroy(d);
  swv_decoder_destroy(nullptr);
  CHECK(swv_decoder_feed(nullptr, bytes.data(), 1) == SWV_ERROR_INVALID_ARGUMENT);
  CHECK(swv_decoder_levels_ready(nullptr) == 0);
  for (int code = SWV_OK; code <= SWV_ERROR_INTERNAL; ++code) {
    CHECK(std::string(swv_decoder_error_name(static_cast<swv_status>(code))) != "unknown status");
  }
  CHECK(std::string(swv_decoder_error_name(static_cast<swv_status>(99))) == "unknown status");
}
