// The 2.0 region golden (ico_regions_j3: 80 base faces in 4 groups, J = 3): its region index
// against the chunks that follow it, a client fetching some regions by byte range (and
// reading none of the bytes it skips), skip_to's misuse, every index inconsistency, and the
// adaptive mesh of a partial fetch.
#include <catch2/catch.hpp>
#include <map>
#include <utility>

#include "format/container.h"
#include "format/region_index.h"
#include "tests/codec/decoder/decoder_test_util.h"

using namespace semiwave;
using namespace semiwave::test;

namespace {

struct Chunk {
  uint32_t type = 0;
  size_t offset = 0;
  std::vector<uint8_t> payload;
};

std::vector<Chunk> chunks_of(const std::vector<uint8_t>& s) {
  std::vector<Chunk> out;
  size_t pos = format::kPreambleSize;
  while (pos < s.size()) {
    format::ChunkView c;
    REQUIRE(format::parse_chunk(s.data() + pos, s.size() - pos, 1u << 30, &c) ==
            format::FormatStatus::kOk);
    out.push_back({c.type, pos, std::vector<uint8_t>(c.payload, c.payload + c.length)});
    pos += c.total_size;
  }
  return out;
}

std::vector<uint8_t> stream_of(const std::vector<Chunk>& chunks, uint8_t major = 2) {
  format::ByteWriter w;
  format::write_preamble(w, major);
  for (const Chunk& c : chunks) format::write_chunk(w, c.type, c.payload.data(), c.payload.size());
  return std::move(w.bytes());
}

// Feeds the stream up to the end of its index; returns that offset.
size_t fetch_index(Decoder& d, const std::vector<uint8_t>& s) {
  size_t index_end = format::kPreambleSize;
  for (uint32_t type = 0; type != format::kChunkRegionIndex;) {
    format::ChunkView c;
    REQUIRE(format::parse_chunk(s.data() + index_end, s.size() - index_end, 1u << 30, &c) ==
            format::FormatStatus::kOk);
    type = c.type;
    index_end += c.total_size;
  }
  REQUIRE(d.feed(s.data(), index_end) == SWV_OK);
  return index_end;
}

// Feeds the stream up to its index, then the indexed chunks of the regions in `wanted`
// (skipping the others), then DONE: what a client fetching byte ranges does. Returns the
// byte ranges it fed.
std::vector<std::pair<size_t, size_t>> fetch(Decoder& d, const std::vector<uint8_t>& s,
                                             const std::vector<bool>& wanted) {
  // The framing up to the end of the index (the only chunks read before the index is in).
  const size_t index_end = fetch_index(d, s);
  std::vector<std::pair<size_t, size_t>> ranges = {{0, index_end}};
  swv_region_index_info info;
  REQUIRE(d.region_index(&info) == SWV_OK);
  for (uint32_t i = 0; i < info.chunk_count; ++i) {
    swv_indexed_chunk c;
    REQUIRE(d.indexed_chunk(i, &c) == SWV_OK);
    if (!wanted[c.region]) continue;
    REQUIRE(d.skip_to(c.offset) == SWV_OK);
    REQUIRE(d.feed(s.data() + c.offset, c.size) == SWV_OK);
    ranges.emplace_back(c.offset, c.offset + c.size);
  }
  REQUIRE(d.skip_to(info.end_offset) == SWV_OK);
  REQUIRE(d.feed(s.data() + info.end_offset, format::kChunkOverhead) == SWV_OK);
  ranges.emplace_back(info.end_offset, info.end_offset + format::kChunkOverhead);
  REQUIRE(d.finish() == SWV_OK);
  return ranges;
}

std::vector<double> finest(const Decoder& d) {
  std::vector<double> xyz;
  std::vector<uint32_t> idx;
  REQUIRE(d.predicted_mesh(d.level_count() - 1, &xyz, &idx) == SWV_OK);
  return xyz;
}

// Squared distance between two meshes' positions over the vertices of base faces [f0, f1).
double squared_error(const Decoder& ref, const std::vector<double>& a, const std::vector<double>& b,
                     uint32_t f0, uint32_t f1) {
  std::vector<double> xyz;
  std::vector<uint32_t> idx;
  REQUIRE(ref.mesh(ref.levels_ready() - 1, &xyz, &idx) == SWV_OK);
  const size_t per_face = (idx.size() / 3) / 80;
  double e = 0;
  for (size_t t = f0 * per_face; t < f1 * per_face; ++t) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = idx[3 * t + k];
      for (int c = 0; c < 3; ++c)
        e += (a[3 * v + c] - b[3 * v + c]) * (a[3 * v + c] - b[3 * v + c]);
    }
  }
  return e;
}

// The first chunk's message of a stream that must fail with `expected`.
std::string refusal(const std::vector<uint8_t>& s, swv_status expected) {
  Decoder d;
  swv_status st = d.feed(s);
  if (st == SWV_OK) st = d.finish();
  CHECK(st == expected);
  return d.error_message();
}

}  // namespace

TEST_CASE("region golden: the index describes the chunks that follow it", "[golden][regions]") {
  const auto bytes = golden_stream("ico_regions_j3");
  const auto chunks = chunks_of(bytes);
  // HEAD, BASE, rIDX, LAYR..., DONE.
  REQUIRE(chunks[2].type == format::kChunkRegionIndex);
  REQUIRE(chunks.back().type == format::kChunkEnd);
  Decoder d;
  REQUIRE(d.feed(bytes) == SWV_OK);
  REQUIRE(d.finish() == SWV_OK);
  const auto pinned = golden_digests("ico_regions_j3");
  for (int k = 0; k < d.levels_ready(); ++k) CHECK(digest(d, k) == pinned[k]);
  swv_region_index_info info;
  REQUIRE(d.region_index(&info) == SWV_OK);
  CHECK(info.region_count == 4);
  REQUIRE(info.chunk_count == chunks.size() - 4);
  CHECK(info.layers_offset == chunks[3].offset);
  CHECK(info.end_offset == chunks.back().offset);
  std::vector<int> per_region(4, 0);
  for (uint32_t i = 0; i < info.chunk_count; ++i) {
    swv_indexed_chunk c;
    REQUIRE(d.indexed_chunk(i, &c) == SWV_OK);
    CHECK(c.offset == chunks[3 + i].offset);
    CHECK(c.size == chunks[3 + i].payload.size() + format::kChunkOverhead);
    ++per_region[c.region];
  }
  for (int n : per_region) CHECK(n >= 2);  // every region refined in more than one chunk
  swv_indexed_chunk past;
  CHECK(d.indexed_chunk(info.chunk_count, &past) == SWV_ERROR_INVALID_ARGUMENT);
  // Each box holds its faces' finest-level positions, and the groups tile the base in order.
  std::vector<double> xyz;
  std::vector<uint32_t> idx;
  REQUIRE(d.mesh(3, &xyz, &idx) == SWV_OK);
  uint32_t next_face = 0;
  for (uint32_t r = 0; r < 4; ++r) {
    swv_region_info g;
    REQUIRE(d.region(r, &g) == SWV_OK);
    CHECK(g.first_face == next_face);
    CHECK(g.face_count == 20);
    next_face += g.face_count;
    for (size_t t = g.first_face * 64; t < (g.first_face + g.face_count) * 64; ++t) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = idx[3 * t + k];
        for (int c = 0; c < 3; ++c) {
          CHECK(xyz[3 * v + c] >= g.bbox_min[c]);
          CHECK(xyz[3 * v + c] <= g.bbox_max[c]);
        }
      }
    }
  }
  swv_region_info none;
  CHECK(d.region(4, &none) == SWV_ERROR_INVALID_ARGUMENT);
  Decoder plain;  // a 2.0 stream without regions has no index
  REQUIRE(plain.feed(golden_stream("ico_layers_j3")) == SWV_OK);
  CHECK(plain.region_index(&info) == SWV_ERROR_LEVEL_NOT_READY);
}

TEST_CASE("region golden: a client fetching two regions reads none of the skipped bytes",
          "[golden][regions]") {
  const auto bytes = golden_stream("ico_regions_j3");
  const std::vector<bool> wanted = {true, false, true, false};
  Decoder original;
  const auto ranges = fetch(original, bytes, wanted);
  // The same fetch from a copy whose skipped bytes are all zero: the same mesh, bit for bit.
  std::vector<uint8_t> zeroed(bytes.size(), 0);
  size_t fetched = 0;
  for (const auto& [b, e] : ranges) {
    std::copy(bytes.begin() + b, bytes.begin() + e, zeroed.begin() + b);
    fetched += e - b;
  }
  // Two of the four groups: about half of the indexed chunks' bytes, after the header, the
  // base and the index every client reads.
  const size_t prefix = ranges.front().second;
  CHECK(fetched - prefix < (bytes.size() - prefix) * 3 / 5);
  refusal(zeroed, SWV_ERROR_CHECKSUM);  // fed whole, the zeros are read
  Decoder from_zeroed;
  fetch(from_zeroed, zeroed, wanted);
  CHECK(finest(from_zeroed) == finest(original));
  // The fetched regions are refined, the others keep most of their prediction's error.
  Decoder full, base;
  REQUIRE(full.feed(bytes) == SWV_OK);
  fetch(base, bytes, {false, false, false, false});
  const auto f = finest(full), r = finest(original), p = finest(base);
  for (uint32_t g = 0; g < 4; ++g) {
    const double refined = squared_error(full, r, f, 20 * g, 20 * g + 20);
    const double predicted = squared_error(full, p, f, 20 * g, 20 * g + 20);
    INFO("region " << g << ": " << refined << " against " << predicted);
    // Measured 0.002 and 0.09 (fetched: the boundary vertices their neighbours own keep
    // their prediction), 0.89 and 0.73 (not fetched: refined neighbours move shared ones).
    if (wanted[g]) CHECK(refined < 0.2 * predicted);
    if (!wanted[g]) CHECK(refined > 0.5 * predicted);
  }
  // All four fetched by ranges: the whole stream's levels, as pinned.
  Decoder every;
  fetch(every, bytes, {true, true, true, true});
  const auto pinned = golden_digests("ico_regions_j3");
  for (int k = 0; k < every.levels_ready(); ++k) CHECK(digest(every, k) == pinned[k]);
}

TEST_CASE("region golden: regions fed in any order, each chunk once, give the whole stream",
          "[golden][regions]") {
  const auto bytes = golden_stream("ico_regions_j3");
  Decoder d;
  fetch_index(d, bytes);
  swv_region_index_info info;
  REQUIRE(d.region_index(&info) == SWV_OK);
  std::vector<swv_indexed_chunk> indexed(info.chunk_count);
  for (uint32_t i = 0; i < info.chunk_count; ++i)
    REQUIRE(d.indexed_chunk(i, &indexed[i]) == SWV_OK);
  // Region 2 first (a viewer's region on screen), its chunks in stream order; then the last
  // region, then 0 and 1: every skip but the first few goes backwards.
  const std::vector<uint32_t> order = {2, 3, 0, 1};
  Decoder only_two;
  fetch(only_two, bytes, {false, false, true, false});
  for (uint32_t r : order) {
    for (const swv_indexed_chunk& c : indexed) {
      if (c.region != r) continue;
      REQUIRE(d.skip_to(c.offset) == SWV_OK);
      REQUIRE(d.feed(bytes.data() + c.offset, c.size) == SWV_OK);
    }
    // After region 2 alone: the finest level of a client that fetched region 2 only.
    if (r == 2) CHECK(finest(d) == finest(only_two));
    // A chunk fed already cannot be skipped to again (not sticky).
    for (const swv_indexed_chunk& c : indexed) {
      if (c.region == r) CHECK(d.skip_to(c.offset) == SWV_ERROR_INVALID_ARGUMENT);
    }
    CHECK(d.error() == SWV_OK);
  }
  REQUIRE(d.skip_to(info.end_offset) == SWV_OK);
  REQUIRE(d.feed(bytes.data() + info.end_offset, format::kChunkOverhead) == SWV_OK);
  REQUIRE(d.finish() == SWV_OK);
  const auto pinned = golden_digests("ico_regions_j3");
  REQUIRE(d.levels_ready() == static_cast<int>(pinned.size()));
  for (int k = 0; k < d.levels_ready(); ++k) CHECK(digest(d, k) == pinned[k]);
  CHECK(d.skip_to(indexed[0].offset) == SWV_ERROR_INVALID_ARGUMENT);  // after DONE

  // Bytes that run on into a chunk fed already are that chunk twice: malformed.
  Decoder twice;
  fetch_index(twice, bytes);
  REQUIRE(twice.skip_to(indexed[1].offset) == SWV_OK);
  REQUIRE(twice.feed(bytes.data() + indexed[1].offset, indexed[1].size) == SWV_OK);
  REQUIRE(twice.skip_to(indexed[0].offset) == SWV_OK);
  CHECK(twice.feed(bytes.data() + indexed[0].offset, indexed[0].size + indexed[1].size) ==
        SWV_ERROR_MALFORMED);
  CHECK(twice.error_message().find("fed already") != std::string::npos);
}

TEST_CASE("skip_to: misuse changes nothing and is not sticky", "[regions]") {
  const auto bytes = golden_stream("ico_regions_j3");
  const auto chunks = chunks_of(bytes);
  Decoder d;
  REQUIRE(d.feed(bytes.data(), chunks[2].offset) == SWV_OK);         // HEAD and BASE
  CHECK(d.skip_to(chunks[4].offset) == SWV_ERROR_INVALID_ARGUMENT);  // no index yet
  REQUIRE(d.feed(bytes.data() + chunks[2].offset, chunks[3].offset - chunks[2].offset) == SWV_OK);
  CHECK(d.skip_to(chunks[4].offset + 1) == SWV_ERROR_INVALID_ARGUMENT);       // not a chunk start
  CHECK(d.skip_to(chunks.back().offset + 12) == SWV_ERROR_INVALID_ARGUMENT);  // past the end
  REQUIRE(d.feed(bytes.data() + chunks[3].offset, 5) == SWV_OK);              // half a chunk
  CHECK(d.skip_to(chunks[5].offset) == SWV_ERROR_INVALID_ARGUMENT);
  REQUIRE(d.feed(bytes.data() + chunks[3].offset + 5, chunks[4].offset - chunks[3].offset - 5) ==
          SWV_OK);
  CHECK(d.skip_to(chunks[3].offset) == SWV_ERROR_INVALID_ARGUMENT);  // fed already
  CHECK(d.error() == SWV_OK);
  REQUIRE(d.feed(bytes.data() + chunks[4].offset, bytes.size() - chunks[4].offset) == SWV_OK);
  REQUIRE(d.finish() == SWV_OK);
  const auto pinned = golden_digests("ico_regions_j3");
  for (int k = 0; k < d.levels_ready(); ++k) CHECK(digest(d, k) == pinned[k]);
  swv_limits tight;
  swv_limits_default(&tight);
  tight.max_stream_bytes = chunks[5].offset - 1;
  Decoder limited(&tight);
  REQUIRE(limited.feed(bytes.data(), chunks[3].offset) == SWV_OK);
  CHECK(limited.skip_to(chunks[5].offset) == SWV_ERROR_LIMIT_EXCEEDED);
  CHECK(limited.error() == SWV_ERROR_LIMIT_EXCEEDED);
}

TEST_CASE("region index: misplaced, repeated or inconsistent indexes are malformed", "[regions]") {
  const auto golden = chunks_of(golden_stream("ico_regions_j3"));
  format::RegionIndex index;
  std::string why;
  REQUIRE(format::parse_region_index(golden[2].payload.data(), golden[2].payload.size(), 80, 3,
                                     &index, &why) == format::FormatStatus::kOk);
  auto with_index = [&](const format::RegionIndex& changed) {
    auto c = golden;
    c[2].payload = format::serialize_region_index(changed);
    return stream_of(c);
  };
  // A chunk's group changed: its units lie outside the group the index gives it.
  format::RegionIndex bad = index;
  bad.chunks[0].group = (bad.chunks[0].group + 1) % 4;
  CHECK(refusal(with_index(bad), SWV_ERROR_MALFORMED).find("outside group") != std::string::npos);
  // A chunk's level set changed: its units refine other levels than the index says.
  bad = index;
  bad.chunks[0].levels ^= bad.chunks[0].levels == 0b10 ? 0b110 : 0b10;
  CHECK(refusal(with_index(bad), SWV_ERROR_MALFORMED).find("the region index says") !=
        std::string::npos);
  // A size changed: the chunk at that position is not the one indexed.
  bad = index;
  bad.chunks[1].size += 1;
  const std::string moved = refusal(with_index(bad), SWV_ERROR_MALFORMED);
  CHECK(moved.find("chunk #4 'LAYR'") != std::string::npos);
  CHECK(moved.find("where the region index has") != std::string::npos);
  // One chunk fewer indexed: the last LAYR stands where only DONE may.
  bad = index;
  bad.chunks.pop_back();
  CHECK(refusal(with_index(bad), SWV_ERROR_MALFORMED).find("only 'DONE'") != std::string::npos);
  // Its face groups must cover the base exactly.
  bad = index;
  bad.groups[3].face_count = 19;
  CHECK(refusal(with_index(bad), SWV_ERROR_MALFORMED).find("cover 79 of 80") != std::string::npos);
  // Not right after BASE, twice, or an ancillary chunk among the indexed ones.
  auto c = golden;
  c.insert(c.begin() + 2, Chunk{format::fourcc("meta"), 0, {1, 2, 3}});
  CHECK(refusal(stream_of(c), SWV_ERROR_MALFORMED).find("right after 'BASE'") != std::string::npos);
  c = golden;
  c.insert(c.begin() + 3, c[2]);
  CHECK(refusal(stream_of(c), SWV_ERROR_MALFORMED).find("second region index") !=
        std::string::npos);
  c = golden;
  c.insert(c.begin() + 4, Chunk{format::fourcc("meta"), 0, {}});
  CHECK(refusal(stream_of(c), SWV_ERROR_MALFORMED).find("'meta'") != std::string::npos);
  // A 1.0 decoder's view: rIDX is ancillary, so a 1.0 stream carrying one decodes as pinned.
  auto loop = chunks_of(golden_stream("ico_loop_j3"));
  loop.insert(loop.begin() + 2, golden[2]);
  Decoder d;
  REQUIRE(d.feed(stream_of(loop, 1)) == SWV_OK);
  REQUIRE(d.finish() == SWV_OK);
  const auto pinned = golden_digests("ico_loop_j3");
  for (int k = 0; k < d.levels_ready(); ++k) CHECK(digest(d, k) == pinned[k]);
  CHECK(d.region_index(nullptr) == SWV_ERROR_INVALID_ARGUMENT);
}

namespace {

// Every directed edge once and its reverse once: closed, consistently oriented, no T-junction.
void check_conforming(const std::vector<double>& xyz, const std::vector<uint32_t>& idx) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t t = 0; t < idx.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      REQUIRE(idx[t + e] < xyz.size() / 3);
      ++directed[{idx[t + e], idx[t + (e + 1) % 3]}];
    }
  }
  size_t bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    if (count != 1 || back == directed.end() || back->second != 1) ++bad;
  }
  CHECK(bad == 0);
}

}  // namespace

TEST_CASE("adaptive mesh: fetched regions at the finest level, the rest base triangles, conforming",
          "[golden][regions][adaptive]") {
  const auto bytes = golden_stream("ico_regions_j3");
  Decoder some;
  fetch(some, bytes, {true, false, true, false});
  std::vector<double> xyz, fine;
  std::vector<uint32_t> idx, fine_idx;
  REQUIRE(some.adaptive_mesh(&xyz, &idx) == SWV_OK);
  REQUIRE(some.mesh(3, &fine, &fine_idx) == SWV_OK);
  check_conforming(xyz, idx);
  // 40 faces at level 3 (64 triangles each), 40 base triangles, some split along the edges
  // they share with the refined faces; the level's own vertices keep their positions.
  CHECK(idx.size() / 3 > 40 * 64 + 40);
  CHECK(idx.size() / 3 < 80 * 64);
  REQUIRE(xyz.size() >= fine.size());
  CHECK(std::vector<double>(xyz.begin(), xyz.begin() + fine.size()) == fine);
  // Everything fetched: the finest level itself; nothing fetched: the base mesh.
  Decoder every, none;
  fetch(every, bytes, {true, true, true, true});
  REQUIRE(every.adaptive_mesh(&xyz, &idx) == SWV_OK);
  REQUIRE(every.mesh(3, &fine, &fine_idx) == SWV_OK);
  CHECK(xyz == fine);
  CHECK(idx == fine_idx);
  fetch(none, bytes, {false, false, false, false});
  REQUIRE(none.adaptive_mesh(&xyz, &idx) == SWV_OK);
  REQUIRE(none.mesh(0, &fine, &fine_idx) == SWV_OK);
  CHECK(idx == fine_idx);
  CHECK(std::vector<double>(xyz.begin(), xyz.begin() + fine.size()) == fine);
  // A 1.0 stream: every face at the finest ready level.
  Decoder loop;
  const auto loop_bytes = golden_stream("ico_loop_j3");
  REQUIRE(loop.feed(loop_bytes.data(), loop_bytes.size() / 2) == SWV_OK);
  REQUIRE(loop.levels_ready() > 0);
  REQUIRE(loop.adaptive_mesh(&xyz, &idx) == SWV_OK);
  REQUIRE(loop.mesh(loop.levels_ready() - 1, &fine, &fine_idx) == SWV_OK);
  CHECK(idx == fine_idx);
  Decoder empty;
  CHECK(empty.adaptive_mesh(&xyz, &idx) == SWV_ERROR_LEVEL_NOT_READY);
}
