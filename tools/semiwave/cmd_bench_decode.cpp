// `semiwave bench-decode [INPUT] [--levels J] [--repeat R] [--json] [--layout-study]`:
// decode throughput of the finest level (output triangles per thread-CPU second) and the
// decoder's peak memory, next to Draco's decoder on the Draco-encoded input mesh, in one run.
// INPUT: a mesh (encoded first with the full pipeline) or a .swv stream (then --mesh gives the
// Draco reference); no INPUT: a procedural stream (icosphere base, displaced sphere).
// --layout-study also measures the coefficient byte layouts, zstd levels and base coder
// options the format chose between (spec/FORMAT.md rationale).
#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <malloc.h>
#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "codec/encoder/stream/procedural.h"
#include "format/coefficient_layout.h"
#include "tools/semiwave/command.h"

namespace semiwave::cli {
namespace {

using stream::EncodeMeshOptions;

struct BenchArgs {
  std::string input, mesh;
  int levels = 5;
  int base_faces = 0;
  int procedural_splits = 2;  // 320 base faces
  int repeat = 5;
  bool json = false;
  bool layout_study = false;
};

// Thread CPU time: the machine is shared, so wall time measures the neighbours' load too.
double cpu_now() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Resident set in KiB from /proc/self/status ("VmRSS" now, "VmHWM" peak since the reset).
long proc_status_kib(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(line.find(':') + 1));
  }
  return -1;
}
// Heap bytes in use (glibc: arena blocks plus mmap-ed large blocks).
size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}
void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5"; }

std::vector<uint8_t> draco_encode_mesh(const TriMesh& m, int bits) {
  draco::Mesh dm;
  const auto n = static_cast<uint32_t>(m.positions.size());
  dm.set_num_points(n);
  draco::GeometryAttribute pos;
  pos.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, 12, 0);
  draco::PointAttribute* a = dm.attribute(dm.AddAttribute(pos, true, n));
  for (uint32_t v = 0; v < n; ++v) {
    const float xyz[3] = {float(m.positions[v].x), float(m.positions[v].y),
                          float(m.positions[v].z)};
    a->SetAttributeValue(draco::AttributeValueIndex(v), xyz);
  }
  dm.SetNumFaces(m.triangles.size());
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    const Triangle& t = m.triangles[f];
    dm.SetFace(draco::FaceIndex(uint32_t(f)),
               {draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});
  }
  draco::Encoder enc;
  enc.SetAttributeQuantization(draco::GeometryAttribute::POSITION, bits);
  enc.SetSpeedOptions(3, 3);  // Draco's default compression level 7
  draco::EncoderBuffer buf;
  if (!enc.EncodeMeshToBuffer(dm, &buf).ok()) return {};
  return std::vector<uint8_t>(buf.data(), buf.data() + buf.size());
}

// Best-of-R time of decoding `bytes` completely (finest level ready).
double time_semiwave(const std::vector<uint8_t>& bytes, int repeat, int* levels) {
  double best = 1e30;
  for (int r = 0; r < repeat; ++r) {
    const double t0 = cpu_now();
    Decoder d;
    const swv_status s = d.feed(bytes);
    const double t1 = cpu_now();
    if (s != SWV_OK) return -1;
    *levels = d.levels_ready();
    best = std::min(best, t1 - t0);
  }
  return best;
}

double time_draco(const std::vector<uint8_t>& bytes, int repeat) {
  double best = 1e30;
  for (int r = 0; r < repeat; ++r) {
    const double t0 = cpu_now();
    draco::DecoderBuffer buf;
    buf.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    draco::Decoder dec;
    auto m = dec.DecodeMeshFromBuffer(&buf);
    const double t1 = cpu_now();
    if (!m.ok()) return -1;
    best = std::min(best, t1 - t0);
  }
  return best;
}

// ---- layout study: what zstd makes of each candidate byte layout of the same integers ----

void put_varint(uint32_t u, std::vector<uint8_t>* out) {
  while (u >= 0x80u) {
    out->push_back(uint8_t(u | 0x80u));
    u >>= 7;
  }
  out->push_back(uint8_t(u));
}

size_t zstd_size(const std::vector<uint8_t>& raw, int level) {
  std::vector<uint8_t> out(ZSTD_compressBound(raw.size()));
  return ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), level);
}

double entropy_bytes(const std::vector<int32_t>& v) {
  std::map<int32_t, size_t> counts;
  for (int32_t x : v) ++counts[x];
  double bits = 0;
  for (const auto& [x, c] : counts) bits -= double(c) * std::log2(double(c) / double(v.size()));
  return bits / 8;
}

nlohmann::json layout_study(const std::vector<QuantizedLevel>& levels) {
  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, size_t> total;
  double total_entropy = 0;
  for (size_t j = 1; j < levels.size(); ++j) {
    const QuantizedLevel& q = levels[j];
    const std::vector<int32_t>* comps[3] = {&q.normal, &q.tangent, &q.bitangent};
    const size_t n = q.size();
    std::vector<uint8_t> planar, interleaved, fixed32, byteplanes, magnitudes, signs;
    const int32_t* c3[3] = {q.normal.data(), q.tangent.data(), q.bitangent.data()};
    format::pack_coefficients(c3, n, &planar);
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) put_varint(format::zigzag_encode((*comps[k])[i]), &interleaved);
    for (int k = 0; k < 3; ++k)
      for (size_t i = 0; i < n; ++i) {
        const uint32_t u = uint32_t((*comps[k])[i]);
        for (int b = 0; b < 4; ++b) fixed32.push_back(uint8_t(u >> (8 * b)));
      }
    for (int b = 0; b < 4; ++b)
      for (int k = 0; k < 3; ++k)
        for (size_t i = 0; i < n; ++i)
          byteplanes.push_back(uint8_t(format::zigzag_encode((*comps[k])[i]) >> (8 * b)));
    uint8_t acc = 0;
    int nbits = 0;
    for (int k = 0; k < 3; ++k)
      for (size_t i = 0; i < n; ++i) {
        const int32_t x = (*comps[k])[i];
        put_varint(uint32_t(std::abs(int64_t(x))), &magnitudes);
        if (x != 0) {
          acc = uint8_t(acc | ((x < 0) << nbits));
          if (++nbits == 8) {
            signs.push_back(acc);
            acc = 0;
            nbits = 0;
          }
        }
      }
    if (nbits) signs.push_back(acc);
    std::vector<uint8_t> sign_magnitude = magnitudes;
    sign_magnitude.insert(sign_magnitude.end(), signs.begin(), signs.end());
    double h = 0;
    for (int k = 0; k < 3; ++k) h += entropy_bytes(*comps[k]);
    total_entropy += h;
    nlohmann::json row = {{"level", j}, {"coefficients", 3 * n}, {"entropy0_bytes", h}};
    auto add = [&](const std::string& name, size_t bytes) {
      row[name] = bytes;
      total[name] += bytes;
    };
    add("planar_varint_raw", planar.size());
    for (int lvl : {1, 3, 9, 19, 22})
      add("planar_varint_zstd" + std::to_string(lvl), zstd_size(planar, lvl));
    add("interleaved_varint_zstd19", zstd_size(interleaved, 19));
    add("planar_int32_zstd19", zstd_size(fixed32, 19));
    add("planar_zigzag_byteplanes_zstd19", zstd_size(byteplanes, 19));
    add("sign_magnitude_zstd19", zstd_size(sign_magnitude, 19));
    rows.push_back(row);
  }
  nlohmann::json t(total);
  t["entropy0_bytes"] = total_entropy;
  return {{"levels", rows}, {"total", t}};
}

// Base coder options: BASE chunk size and whole stream size (the base error feeds level 1).
nlohmann::json base_coder_study(const TriMesh& base, const stream::StreamOptions& options,
                                int splits) {
  nlohmann::json rows = nlohmann::json::array();
  for (auto method : {stream::DracoMethod::kEdgebreaker, stream::DracoMethod::kSequential}) {
    for (int bits : {10, 12, 14, 16, 20}) {
      stream::BaseMeshCoderOptions b;
      b.method = method;
      b.quantization_bits = bits;
      auto input = stream::procedural_stream_input(options, splits, b);
      if (!input.is_ok()) continue;
      auto e = stream::encode_stream(input.value());
      if (!e.is_ok()) continue;
      rows.push_back(
          {{"method", method == stream::DracoMethod::kEdgebreaker ? "edgebreaker" : "sequential"},
           {"bits", bits},
           {"base_faces", base.triangles.size()},
           {"base_chunk_bytes", e.value().stats.level_bytes[0]},
           {"stream_bytes", e.value().bytes.size()}});
    }
  }
  return rows;
}

int run_bench(const BenchArgs& a) {
  std::vector<uint8_t> stream_bytes;
  TriMesh reference;  // the mesh Draco codes for comparison
  std::vector<QuantizedLevel> quantized;
  std::string source;
  stream::StreamOptions procedural_options;
  procedural_options.levels = a.levels;
  TriMesh procedural_base;
  const bool is_stream = a.input.size() > 4 && a.input.substr(a.input.size() - 4) == ".swv";
  if (a.input.empty()) {
    source = "procedural icosphere (" + std::to_string(20 << (2 * a.procedural_splits)) +
             " base faces), J = " + std::to_string(a.levels);
    auto input = stream::procedural_stream_input(procedural_options, a.procedural_splits);
    if (!input.is_ok()) return report_error(input.status());
    auto e = stream::encode_stream(input.value());
    if (!e.is_ok()) return report_error(e.status());
    stream_bytes = e.value().bytes;
    quantized = e.value().levels;
    procedural_base = input.value().base.decoded;
    auto h = SemiRegularHierarchy::build(uint32_t(procedural_base.positions.size()),
                                         procedural_base.triangles, a.levels);
    if (!h.is_ok()) return report_error(h.status());
    reference.positions = input.value().target;
    reference.triangles = h.value().triangles(a.levels);
  } else if (is_stream) {
    source = a.input;
    std::ifstream in(a.input, std::ios::binary);
    if (!in) return report_error(Status(StatusCode::kIoError, "cannot open '" + a.input + "'"));
    stream_bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!a.mesh.empty()) {
      auto m = read_mesh_for_codec(a.mesh);
      if (!m.is_ok()) return report_error(m.status());
      reference = std::move(m).value();
    }
  } else {
    source = a.input + ", J = " + std::to_string(a.levels);
    EncodeMeshOptions o;
    o.stream.levels = a.levels;
    o.base_faces = a.base_faces;
    auto e = stream::encode_mesh_file(a.input, "", o);
    if (!e.is_ok()) return report_error(e.status());
    stream_bytes = e.value().stream.bytes;
    quantized = e.value().stream.levels;
    auto m = read_mesh_for_codec(a.input);
    if (!m.is_ok()) return report_error(m.status());
    reference = std::move(m).value();
  }

  // Peak memory of one decode, as the growth of the peak resident set over the current one.
  reset_peak_rss();
  const long rss_before = proc_status_kib("VmRSS:");
  size_t finest_triangles = 0, finest_vertices = 0;
  int levels = 0;
  size_t heap_after = 0;
  const size_t heap_before = heap_in_use();
  {
    Decoder d;
    if (d.feed(stream_bytes) != SWV_OK) {
      return report_error(Status(StatusCode::kMalformedInput, d.error_message()));
    }
    heap_after = heap_in_use();  // every level kept, as a viewer's decoder does
    levels = d.levels_ready();
    size_t v = 0, t = 0;
    swv_decoder_mesh(d.get(), levels - 1, nullptr, 0, nullptr, 0, &v, &t);
    finest_triangles = t;
    finest_vertices = v;
  }
  const long peak = proc_status_kib("VmHWM:");
  const double sw = time_semiwave(stream_bytes, a.repeat, &levels);

  nlohmann::json j = {{"source", source},
                      {"stream_bytes", stream_bytes.size()},
                      {"levels", levels},
                      {"finest_vertices", finest_vertices},
                      {"finest_triangles", finest_triangles},
                      {"repeat", a.repeat},
                      {"semiwave_decode_seconds", sw},
                      {"semiwave_triangles_per_second", finest_triangles / sw},
                      {"semiwave_peak_rss_growth_mib", (peak - rss_before) / 1024.0},
                      {"semiwave_decoder_heap_mib", (heap_after - heap_before) / 1048576.0}};
  if (!reference.triangles.empty()) {
    const std::vector<uint8_t> draco = draco_encode_mesh(reference, 14);
    const double dt = time_draco(draco, a.repeat);
    j["draco_input_triangles"] = reference.triangles.size();
    j["draco_bytes"] = draco.size();
    j["draco_settings"] = "edgebreaker, 14-bit positions, speed 3 (compression level 7)";
    j["draco_decode_seconds"] = dt;
    j["draco_triangles_per_second"] = reference.triangles.size() / dt;
    j["semiwave_over_draco_throughput"] =
        (finest_triangles / sw) / (reference.triangles.size() / dt);
  }
  if (a.layout_study && !quantized.empty()) {
    j["layout_study"] = layout_study(quantized);
    if (a.input.empty()) {
      j["base_coder_study"] =
          base_coder_study(procedural_base, procedural_options, a.procedural_splits);
    }
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s: %zu bytes, %d levels, finest %zu triangles\n", source.c_str(),
                stream_bytes.size(), levels, finest_triangles);
    std::printf(
        "semiwave decode: %.3f ms CPU (best of %d) = %.1f M triangles/s; decoder heap "
        "with all levels %.1f MiB, peak RSS growth %.1f MiB\n",
        1e3 * sw, a.repeat, finest_triangles / sw / 1e6, (heap_after - heap_before) / 1048576.0,
        (peak - rss_before) / 1024.0);
    if (j.contains("draco_decode_seconds")) {
      std::printf(
          "draco decode (%zu triangles, %zu bytes): %.3f ms CPU = %.1f M triangles/s; ratio %.2f\n",
          reference.triangles.size(), size_t(j["draco_bytes"]),
          1e3 * j["draco_decode_seconds"].get<double>(),
          j["draco_triangles_per_second"].get<double>() / 1e6,
          j["semiwave_over_draco_throughput"].get<double>());
    }
    if (j.contains("layout_study")) std::cout << j["layout_study"]["total"].dump(2) << "\n";
    if (j.contains("base_coder_study")) std::cout << j["base_coder_study"].dump() << "\n";
  }
  return 0;
}

void setup_bench_decode(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench-decode",
      "Decoder throughput (finest-level triangles/s, one core) and peak memory, next to Draco's "
      "decoder on the Draco-encoded input mesh in the same run");
  cmd->add_option("INPUT", a->input, "a mesh (encoded first) or a .swv stream; none: procedural");
  cmd->add_option("--mesh", a->mesh, "with a .swv INPUT: the input mesh for the Draco reference");
  cmd->add_option("--levels", a->levels, "levels J when encoding")->check(CLI::Range(0, 12));
  cmd->add_option("--base-faces", a->base_faces, "base faces when encoding a mesh");
  cmd->add_option("--procedural-splits", a->procedural_splits,
                  "procedural base: icosahedron split this many times")
      ->check(CLI::Range(0, 4));
  cmd->add_option("--repeat", a->repeat, "timed repetitions (best kept)")
      ->check(CLI::Range(1, 1000));
  cmd->add_flag(
      "--layout-study", a->layout_study,
      "also measure coefficient layouts, zstd levels and (procedural) base coder options");
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([a] { exit_code() = run_bench(*a); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("bench-decode", setup_bench_decode);

}  // namespace semiwave::cli
