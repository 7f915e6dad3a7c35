// `semiwave bench-decode [INPUT...] [--levels J] [--repeat R] [--threads T] [--node-wasm DIR]
// [--json] [--layout-study]`: one row per input: decode throughput of the finest level
// (its triangles per CPU second, the whole stream fed and the finest mesh read out as float
// positions and indices, as a viewer does), Draco's decoder on the Draco-coded input mesh in
// the same run, and the decoder's peak heap over the finest mesh's size.
// INPUT: a mesh (encoded first with the full pipeline) or a .swv stream (then --mesh gives the
// Draco reference); no INPUT: a procedural stream (icosphere base, displaced sphere).
// --node-wasm: also the WebAssembly decoder and draco3d in Node (tests/wasm/bench_node.mjs).
// --layout-study also measures the coefficient byte layouts, zstd levels and base coder
// options the format chose between (spec/FORMAT.md rationale).
#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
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
#include "tools/semiwave/heap_counter.h"
#include "tools/semiwave/node_wasm_bench.h"

namespace semiwave::cli {
namespace {

using stream::EncodeMeshOptions;

struct BenchArgs {
  std::vector<std::string> inputs;
  std::string mesh, node_wasm;
  int levels = 5;
  int base_faces = 0;
  int procedural_splits = 2;  // 320 base faces
  int repeat = 5;
  int threads = 1;
  bool json = false;
  bool layout_study = false;
};

// Process CPU time (every thread's): the machine is shared, so wall time measures the
// neighbours' load too, and decoder threads must not hide their cost.
double cpu_now() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
double wall_now() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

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

struct SemiwaveRun {
  double cpu = 1e30, wall = 1e30, first_cpu = 0;  // best CPU and wall seconds, the first one
  int levels = 0;
  size_t vertices = 0, triangles = 0;
  size_t peak_bytes = 0;  // heap the decoder held at its peak (output buffers not included)
  size_t held_bytes = 0;  // heap it holds with every level decoded
  std::string error;
};

// One decode as a viewer runs it: every byte fed, then the finest level copied out as float
// positions and indices into buffers the caller owns (allocated once, outside the timing).
bool decode_once(const std::vector<uint8_t>& bytes, int threads, std::vector<float>* xyz,
                 std::vector<uint32_t>* indices, SemiwaveRun* run) {
  Decoder d;
  if (threads > 1) d.set_threads(threads);
  if (d.feed(bytes) != SWV_OK || d.finish() != SWV_OK) {
    run->error = d.error_message();
    return false;
  }
  run->levels = d.levels_ready();
  size_t v = 0, t = 0;
  swv_decoder_mesh(d.get(), run->levels - 1, nullptr, 0, nullptr, 0, &v, &t);
  run->vertices = v;
  run->triangles = t;
  if (xyz->size() < 3 * v) xyz->resize(3 * v);
  if (indices->size() < 3 * t) indices->resize(3 * t);
  if (swv_decoder_mesh(d.get(), run->levels - 1, xyz->data(), v, indices->data(), 3 * t, nullptr,
                       nullptr) != SWV_OK) {
    run->error = "reading the finest level failed";
    return false;
  }
  run->held_bytes = std::max(run->held_bytes, heap_live_bytes());
  return true;
}

SemiwaveRun time_semiwave(const std::vector<uint8_t>& bytes, int repeat, int threads) {
  SemiwaveRun run;
  std::vector<float> xyz;
  std::vector<uint32_t> indices;
  // Sizes and memory first (the output buffers exist before the measured decode).
  if (!decode_once(bytes, threads, &xyz, &indices, &run)) return run;
  const size_t live = heap_live_bytes();
  heap_reset_peak();
  run.held_bytes = 0;
  if (!decode_once(bytes, threads, &xyz, &indices, &run)) return run;
  run.peak_bytes = heap_peak_bytes() - live;
  const size_t held = run.held_bytes - live;
  for (int r = 0; r < repeat; ++r) {
    const double c0 = cpu_now(), w0 = wall_now();
    if (!decode_once(bytes, threads, &xyz, &indices, &run)) return run;
    const double c1 = cpu_now(), w1 = wall_now();
    if (r == 0) run.first_cpu = c1 - c0;
    run.cpu = std::min(run.cpu, c1 - c0);
    run.wall = std::min(run.wall, w1 - w0);
  }
  run.held_bytes = held;  // the measured decode's, not the timed ones'
  return run;
}

// Best-of-R CPU seconds of Draco decoding `bytes` into its mesh.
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

// One input: its stream, the mesh Draco codes for comparison, and (when encoded here) the
// quantized levels for the layout study.
struct Prepared {
  std::string name, source;
  std::vector<uint8_t> stream;
  TriMesh reference;
  std::vector<QuantizedLevel> quantized;
  TriMesh procedural_base;
  stream::StreamOptions procedural_options;
};

std::string base_name(const std::string& path) {
  std::string n = path.substr(path.find_last_of('/') + 1);
  return n.substr(0, n.find('.'));
}

Status prepare(const BenchArgs& a, const std::string& input, Prepared* p) {
  p->procedural_options.levels = a.levels;
  const bool is_stream = input.size() > 4 && input.substr(input.size() - 4) == ".swv";
  if (input.empty()) {
    p->name = "procedural";
    p->source = "procedural icosphere (" + std::to_string(20 << (2 * a.procedural_splits)) +
                " base faces), J = " + std::to_string(a.levels);
    auto in = stream::procedural_stream_input(p->procedural_options, a.procedural_splits);
    if (!in.is_ok()) return in.status();
    auto e = stream::encode_stream(in.value());
    if (!e.is_ok()) return e.status();
    p->stream = e.value().bytes;
    p->quantized = e.value().levels;
    p->procedural_base = in.value().base.decoded;
    auto h = SemiRegularHierarchy::build(uint32_t(p->procedural_base.positions.size()),
                                         p->procedural_base.triangles, a.levels);
    if (!h.is_ok()) return h.status();
    p->reference.positions = in.value().target;
    p->reference.triangles = h.value().triangles(a.levels);
    return Status::ok();
  }
  p->name = base_name(input);
  if (is_stream) {
    p->source = input;
    std::ifstream in(input, std::ios::binary);
    if (!in) return Status(StatusCode::kIoError, "cannot open '" + input + "'");
    p->stream.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!a.mesh.empty()) {
      auto m = read_mesh_for_codec(a.mesh);
      if (!m.is_ok()) return m.status();
      p->reference = std::move(m).value();
    }
    return Status::ok();
  }
  p->source = input + ", J = " + std::to_string(a.levels);
  EncodeMeshOptions o;
  o.stream.levels = a.levels;
  o.base_faces = a.base_faces;
  auto e = stream::encode_mesh_file(input, "", o);
  if (!e.is_ok()) return e.status();
  p->stream = e.value().stream.bytes;
  p->quantized = e.value().stream.levels;
  auto m = read_mesh_for_codec(input);
  if (!m.is_ok()) return m.status();
  p->reference = std::move(m).value();
  return Status::ok();
}

// The row of one input; the finest mesh's size is as a viewer takes it: float xyz and
// 3 uint32 indices per triangle.
Result<nlohmann::json> bench_one(const BenchArgs& a, const std::string& input) {
  Prepared p;
  SEMIWAVE_RETURN_IF_ERROR(prepare(a, input, &p));
  const SemiwaveRun sw = time_semiwave(p.stream, a.repeat, a.threads);
  if (!sw.error.empty()) return Status(StatusCode::kMalformedInput, p.name + ": " + sw.error);
  const size_t output_bytes = 12 * sw.vertices + 12 * sw.triangles;
  nlohmann::json j = {{"mesh", p.name},
                      {"source", p.source},
                      {"stream_bytes", p.stream.size()},
                      {"levels", sw.levels},
                      {"threads", a.threads},
                      {"finest_vertices", sw.vertices},
                      {"finest_triangles", sw.triangles},
                      {"repeat", a.repeat},
                      {"semiwave_decode_seconds", sw.cpu},
                      {"semiwave_decode_wall_seconds", sw.wall},
                      {"semiwave_first_decode_seconds", sw.first_cpu},
                      {"semiwave_triangles_per_second", sw.triangles / sw.cpu},
                      {"semiwave_peak_heap_bytes", sw.peak_bytes},
                      {"semiwave_held_heap_bytes", sw.held_bytes},
                      {"finest_output_bytes", output_bytes},
                      {"peak_over_output", double(sw.peak_bytes) / double(output_bytes)}};
  std::vector<uint8_t> draco;
  if (!p.reference.triangles.empty()) {
    draco = draco_encode_mesh(p.reference, 14);
    const double dt = time_draco(draco, a.repeat);
    j["draco_input_triangles"] = p.reference.triangles.size();
    j["draco_bytes"] = draco.size();
    j["draco_settings"] = "edgebreaker, 14-bit positions, speed 3 (compression level 7)";
    j["draco_decode_seconds"] = dt;
    j["draco_triangles_per_second"] = p.reference.triangles.size() / dt;
    j["semiwave_over_draco_throughput"] =
        (sw.triangles / sw.cpu) / (p.reference.triangles.size() / dt);
  }
  if (!a.node_wasm.empty() && !draco.empty()) {
    auto node = node_wasm_bench(a.node_wasm, p.stream, draco, a.repeat, sw.triangles);
    if (!node.is_ok()) return node.status();
    j["node_wasm"] = node.value();
  }
  if (a.layout_study && !p.quantized.empty()) {
    j["layout_study"] = layout_study(p.quantized);
    if (input.empty()) {
      j["base_coder_study"] =
          base_coder_study(p.procedural_base, p.procedural_options, a.procedural_splits);
    }
  }
  return j;
}

void print_row(const nlohmann::json& j) {
  const double sw = j["semiwave_triangles_per_second"].get<double>() / 1e6;
  std::printf("%-20s %11zu %10.1f", j["mesh"].get<std::string>().c_str(),
              j["finest_triangles"].get<size_t>(), sw);
  if (j.contains("draco_triangles_per_second")) {
    std::printf(" %10.1f %7.2f", j["draco_triangles_per_second"].get<double>() / 1e6,
                j["semiwave_over_draco_throughput"].get<double>());
  } else {
    std::printf(" %10s %7s", "-", "-");
  }
  std::printf(" %6.2f (%.1f / %.1f MiB)", j["peak_over_output"].get<double>(),
              j["semiwave_peak_heap_bytes"].get<double>() / 1048576.0,
              j["finest_output_bytes"].get<double>() / 1048576.0);
  if (j.contains("node_wasm")) {
    const auto& n = j["node_wasm"];
    std::printf("   node: semiwave %.1f, draco3d %.1f M/s, ratio %.2f",
                n["semiwave_triangles_per_second"].get<double>() / 1e6,
                n["draco3d_triangles_per_second"].get<double>() / 1e6,
                n["semiwave_over_draco3d"].get<double>());
  }
  std::printf("\n");
  std::fflush(stdout);
}

int run_bench(const BenchArgs& a) {
  heap_count_start();  // peak heap is this command's measure (off elsewhere: it costs threads)
  std::vector<std::string> inputs = a.inputs;
  if (inputs.empty()) inputs.push_back("");
  if (!a.mesh.empty() && inputs.size() != 1) {
    return report_error(Status(StatusCode::kInvalidArgument, "--mesh goes with one .swv INPUT"));
  }
  if (!a.json) {
    std::printf(
        "finest level decoded and read out (float xyz + indices), best of %d, %d thread%s;"
        " Draco: the input mesh\n",
        a.repeat, a.threads, a.threads == 1 ? "" : "s");
    std::printf("%-20s %11s %10s %10s %7s %s\n", "mesh", "triangles", "Semiwave", "Draco", "ratio",
                "peak heap / output");
    std::printf("%-20s %11s %10s %10s %7s\n", "", "(finest)", "M tri/s", "M tri/s", "");
  }
  nlohmann::json rows = nlohmann::json::array();
  for (const std::string& input : inputs) {
    auto row = bench_one(a, input);
    if (!row.is_ok()) return report_error(row.status());
    if (!a.json) {
      print_row(row.value());
      if (row.value().contains("layout_study"))
        std::cout << row.value()["layout_study"]["total"].dump(2) << "\n";
      if (row.value().contains("base_coder_study"))
        std::cout << row.value()["base_coder_study"].dump() << "\n";
    }
    rows.push_back(std::move(row).value());
  }
  if (a.json) std::cout << (rows.size() == 1 ? rows[0] : rows).dump(2) << "\n";
  return 0;
}

void setup_bench_decode(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench-decode",
      "Decoder throughput (finest-level triangles per CPU second) and peak heap, one row per "
      "input, next to Draco's decoder on the Draco-encoded input mesh in the same run");
  cmd->add_option("INPUT", a->inputs,
                  "meshes (encoded first) or .swv streams; none: a procedural stream");
  cmd->add_option("--mesh", a->mesh, "with one .swv INPUT: the input mesh for the Draco reference");
  cmd->add_option("--levels", a->levels, "levels J when encoding")->check(CLI::Range(0, 12));
  cmd->add_option("--base-faces", a->base_faces, "base faces when encoding a mesh");
  cmd->add_option("--procedural-splits", a->procedural_splits,
                  "procedural base: icosahedron split this many times")
      ->check(CLI::Range(0, 4));
  cmd->add_option("--repeat", a->repeat, "timed repetitions (best kept)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--threads", a->threads, "decoder threads (swv_decoder_set_threads)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--node-wasm", a->node_wasm,
                  "the WebAssembly package directory (build-wasm/npm/semiwave-decoder): also "
                  "time it and draco3d in Node");
  cmd->add_flag(
      "--layout-study", a->layout_study,
      "also measure coefficient layouts, zstd levels and (procedural) base coder options");
  cmd->add_flag("--json", a->json, "print one JSON object per input (an array for several)");
  cmd->callback([a] { exit_code() = run_bench(*a); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("bench-decode", setup_bench_decode);

}  // namespace semiwave::cli
