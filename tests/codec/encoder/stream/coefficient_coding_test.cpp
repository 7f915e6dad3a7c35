// Coefficient coding 1 (per-part layout, spec/FORMAT.md 5.3) on real quantized levels: both
// layouts round trip, the writer's choice shrinks the stream, and the decoded levels do not
// depend on the coding; `semiwave encode --coefficient-coding` and `info` show it.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "format/chunks.h"
#include "format/coefficient_layout.h"
#include "format/container.h"
#include "tests/codec/decoder/golden/golden_hash.h"
#include "tests/support/test_data.h"

using namespace semiwave;

namespace {

struct Parsed {
  format::StreamHeader header;
  std::vector<uint8_t> draco;
};

Parsed parse_head_and_base(const std::vector<uint8_t>& bytes) {
  Parsed p;
  size_t pos = format::kPreambleSize;
  for (int k = 0; k < 2; ++k) {
    format::ChunkView c;
    REQUIRE(format::parse_chunk(bytes.data() + pos, bytes.size() - pos, 1u << 30, &c) ==
            format::FormatStatus::kOk);
    if (k == 0) {
      std::string why;
      REQUIRE(format::parse_header(c.payload, c.length, &p.header, &why) ==
              format::FormatStatus::kOk);
    } else {
      p.draco.assign(c.payload, c.payload + c.length);
    }
    pos += c.total_size;
  }
  return p;
}

std::vector<std::vector<double>> decode_all(const std::vector<uint8_t>& bytes) {
  Decoder d;
  REQUIRE(d.feed(bytes) == SWV_OK);
  REQUIRE(d.finish() == SWV_OK);
  std::vector<std::vector<double>> levels(static_cast<size_t>(d.levels_ready()));
  for (int k = 0; k < d.levels_ready(); ++k) {
    std::vector<uint32_t> idx;
    REQUIRE(d.mesh(k, &levels[static_cast<size_t>(k)], &idx) == SWV_OK);
  }
  return levels;
}

size_t level_chunk_bytes(const stream::StreamStatistics& st) {
  size_t total = 0;
  for (size_t j = 1; j < st.level_bytes.size(); ++j) total += st.level_bytes[j];
  return total;
}

std::string golden(const std::string& name) {
  const char* s = std::getenv("SEMIWAVE_SOURCE_DIR");
  REQUIRE(s != nullptr);
  return test::golden_dir(s) + name + ".swv";
}

}  // namespace

TEST_CASE("coding 1 on real levels: exact layouts, smaller stream, same reconstruction",
          "[stream][coding][dev]") {
  for (const char* name : {"bunny00.off", "camel.off"}) {
    INFO(name);
    auto mesh = read_mesh(test::real_mesh(name));
    REQUIRE(mesh.is_ok());
    stream::EncodeMeshOptions options;
    options.stream.levels = 4;
    options.stream.quantization = wavelet::recommended_quantization(1.0 / 1000);
    options.stream.writer.coefficient_coding = format::kCodingZigzagVarintPlanarZstd;
    auto encoded = stream::encode_mesh(mesh.value(), options);
    REQUIRE(encoded.is_ok());
    const stream::EncodedStream& planar = encoded.value().stream;
    CHECK(planar.bytes[format::kPreambleSize + 8 + 6] == format::kCodingZigzagVarintPlanarZstd);

    // Both layouts of every real level round trip exactly, within the content bounds.
    for (size_t j = 1; j < planar.levels.size(); ++j) {
      const QuantizedLevel& q = planar.levels[j];
      const int32_t* in[3] = {q.normal.data(), q.tangent.data(), q.bitangent.data()};
      for (uint8_t layout : {format::kLayoutPlanar, format::kLayoutZeroRuns}) {
        std::vector<uint8_t> bytes;
        format::pack_part_content(format::kCodingPerPartLayout, layout, in, q.size(), &bytes);
        const auto bounds =
            format::part_content_size_bounds(format::kCodingPerPartLayout, q.size());
        CHECK(bytes.size() >= bounds.min);
        CHECK(bytes.size() <= bounds.max);
        std::vector<int32_t> c[3];
        for (auto& comp : c) comp.assign(q.size(), 7);
        int32_t* out[3] = {c[0].data(), c[1].data(), c[2].data()};
        uint8_t got = 0xEE;
        std::string why;
        REQUIRE(format::unpack_part_content(format::kCodingPerPartLayout, bytes.data(),
                                            bytes.size(), q.size(), out, &got, &why));
        CHECK(got == layout);
        CHECK(c[0] == q.normal);
        CHECK(c[1] == q.tangent);
        CHECK(c[2] == q.bitangent);
      }
    }

    // The same integers written with coding 1, whole levels and split into parts.
    const Parsed p = parse_head_and_base(planar.bytes);
    stream::WriterOptions writer;
    REQUIRE(writer.coefficient_coding == format::kCodingPerPartLayout);  // the default
    stream::StreamStatistics st;
    auto per_part = stream::write_stream(p.header, p.draco, planar.levels, writer, &st);
    REQUIRE(per_part.is_ok());
    CHECK(per_part.value()[format::kPreambleSize + 8 + 6] == format::kCodingPerPartLayout);
    // The finest level is sparse: zero runs win there; coding 1 is smaller overall.
    CHECK(st.level_zero_run_parts.back() == 1);
    CHECK(level_chunk_bytes(st) < level_chunk_bytes(planar.stats));
    writer.max_vertices_per_chunk = 5000;
    auto split = stream::write_stream(p.header, p.draco, planar.levels, writer);
    REQUIRE(split.is_ok());

    // The reconstruction does not depend on the coding or the layouts.
    const auto expect = decode_all(planar.bytes);
    REQUIRE(expect.size() == planar.reconstruction.size());
    for (size_t k = 0; k < expect.size(); ++k) {
      REQUIRE(expect[k].size() == 3 * planar.reconstruction[k].size());
      for (size_t v = 0; v < planar.reconstruction[k].size(); ++v) {
        REQUIRE(expect[k][3 * v] == planar.reconstruction[k][v].x);
      }
    }
    CHECK(decode_all(per_part.value()) == expect);
    CHECK(decode_all(split.value()) == expect);
  }
}

TEST_CASE("write_stream refuses an unknown coefficient coding", "[stream][coding]") {
  format::StreamHeader h;
  h.base_vertex_count = 3;
  h.base_face_count = 1;
  stream::WriterOptions w;
  w.coefficient_coding = 2;
  auto r = stream::write_stream(h, {}, {QuantizedLevel{}}, w);
  REQUIRE_FALSE(r.is_ok());
  CHECK(r.status().message().find("coefficient coding 2") != std::string::npos);
}

TEST_CASE("semiwave encode --coefficient-coding, info shows the coding and layouts",
          "[cli][coding][dev]") {
  auto r = test::run_cli({"info", golden("ico_layouts_j3"), "--json"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["header"]["coefficient_coding"] == 1);
  CHECK(j["header"]["coefficient_coding_name"] == "per-part layout");
  std::vector<std::string> layouts;
  for (const auto& c : j["chunks"]) {
    if (c["type"] == "LEVL") layouts.push_back(c["layout"].get<std::string>());
  }
  CHECK(layouts ==
        std::vector<std::string>{"planar", "planar", "zero-runs", "zero-runs", "zero-runs"});
  r = test::run_cli({"info", golden("ico_layouts_j3")});
  CHECK(r.out.find("coefficient coding 1 (per-part layout)") != std::string::npos);
  CHECK(r.out.find("160 vertices, zero-runs)") != std::string::npos);
  r = test::run_cli({"info", golden("ico_loop_j3"), "--json"});
  j = nlohmann::json::parse(r.out);
  CHECK(j["header"]["coefficient_coding"] == 0);
  CHECK(j["chunks"][2]["layout"] == "planar");

  const std::string dir = test::temp_dir();
  for (const char* coding : {"0", "1"}) {
    const std::string swv = dir + "/mushroom" + coding + ".swv";
    r = test::run_cli({"encode", test::real_mesh("mushroom.off"), swv, "--levels", "2",
                       "--coefficient-coding", coding, "--json"});
    REQUIRE(r.exit_code == 0);
    j = nlohmann::json::parse(r.out);
    CHECK(j["coefficient_coding"] == std::stoi(coding));
    CHECK(j["level_sizes"][2].contains("zero_run_parts"));
    r = test::run_cli({"info", swv, "--json"});
    REQUIRE(r.exit_code == 0);
    CHECK(nlohmann::json::parse(r.out)["header"]["coefficient_coding"] == std::stoi(coding));
  }
  r = test::run_cli(
      {"encode", test::real_mesh("mushroom.off"), dir + "/x.swv", "--coefficient-coding", "2"});
  CHECK(r.exit_code != 0);
}
