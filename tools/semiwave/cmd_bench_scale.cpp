// `semiwave bench-scale [MESH] [--subdivisions 0,1,2,3] [--threads 1,2] [--json]`: how the
// encoder scales with the input. MESH (default bunny00.off in SEMIWAVE_DATA_DIR) and its Loop
// subdivisions (OpenMesh's LoopT, cached under ~/.cache/semiwave/scale/ as binary PLY so
// repeated runs reuse them) are encoded with `semiwave encode`'s defaults, once per thread count,
// each encode in a child process of its own so that peak memory does not mix between inputs: per
// stage wall and CPU seconds and peak resident memory (VmHWM, reset at each stage with
// /proc/self/clear_refs). Draco's encoder (the library, positions only, the draco_encoder
// defaults -qp 11 -cl 7) runs on the same repaired input in a child too.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/rd/draco_coder.h"
#include "codec/encoder/rd/loop_subdivide.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "codec/encoder/wavelet/quantize.h"
#include "tools/semiwave/command.h"

namespace semiwave::cli {
namespace {

struct ScaleArgs {
  std::string mesh;
  std::vector<int> subdivisions{0, 1, 2, 3};
  std::vector<int> threads{1, 2};
  bool json = false;
};

std::string home_cache() {
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.cache/semiwave";
}

std::string default_mesh() {
  const char* dir = std::getenv("SEMIWAVE_DATA_DIR");
  return (dir && *dir ? std::string(dir) : home_cache() + "/meshes") + "/bunny00.off";
}

std::string stem_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

bool file_exists(const std::string& path) { return std::ifstream(path).good(); }

// The mesh subdivided `steps` times, from the cache or made (and cached) now.
Result<std::string> subdivided_input(const std::string& mesh, int steps) {
  if (steps == 0) return mesh;
  const std::string dir = home_cache() + "/scale";
  const std::string path = dir + "/" + stem_of(mesh) + "-loop" + std::to_string(steps) + ".ply";
  if (file_exists(path)) return path;
  if (std::system(("mkdir -p '" + dir + "'").c_str()) != 0) {
    return Status(StatusCode::kIoError, "cannot create '" + dir + "'");
  }
  Result<TriMesh> input = read_mesh_for_codec(mesh);
  if (!input.is_ok()) return input.status();
  Result<TriMesh> fine = rd::loop_subdivide(input.value(), steps);
  if (!fine.is_ok()) return fine.status();
  // Written under another name first: a run stopped halfway leaves no bad cache.
  const std::string partial =
      dir + "/" + stem_of(mesh) + "-loop" + std::to_string(steps) + ".partial.ply";
  SEMIWAVE_RETURN_IF_ERROR(write_mesh(partial, fine.value()));
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    return Status(StatusCode::kIoError, "cannot rename '" + partial + "'");
  }
  return path;
}

double cpu_now() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Peak resident memory since the last reset_peak (VmHWM), in bytes; 0 if unknown.
double peak_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return 1024.0 * std::strtod(line.c_str() + 6, nullptr);
  }
  return 0;
}

void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

// One measured span of the child: wall, CPU, peak resident memory.
struct Span {
  double wall0 = wall_now(), cpu0 = cpu_now();
  nlohmann::json close(const std::string& name) const {
    return {{"stage", name},
            {"wall_seconds", wall_now() - wall0},
            {"cpu_seconds", cpu_now() - cpu0},
            {"peak_bytes", peak_bytes()}};
  }
};

nlohmann::json encode_child(const std::string& input, int threads) {
  stream::EncodeMeshOptions options;  // as `semiwave encode` sets them
  options.stream.quantization = wavelet::recommended_quantization(options.stream.quantization.step);
  options.threads = threads;
  nlohmann::json stages = nlohmann::json::array();
  std::string current;
  Span span;
  auto close_stage = [&] {
    if (!current.empty()) stages.push_back(span.close(current));
  };
  stream::ProgressFunction progress = [&](const char* stage, int, int) {
    close_stage();
    current = stage;
    reset_peak();
    span = Span{};
  };
  const double wall0 = wall_now(), cpu0 = cpu_now();
  Result<stream::MeshEncoding> r = stream::encode_mesh_file(input, "", options, progress);
  if (!r.is_ok()) return {{"error", r.status().message()}};
  const stream::MeshEncoding& e = r.value();
  double peak = 0;
  for (const auto& s : stages) peak = std::max(peak, s["peak_bytes"].get<double>());
  return {{"input_faces", e.input_faces},
          {"base_faces", e.decoded_base.triangles.size()},
          {"levels", e.levels},
          {"finest_faces", e.decoded_base.triangles.size() << (2 * e.levels)},
          {"bytes", e.stream.bytes.size()},
          {"threads", threads},
          {"wall_seconds", wall_now() - wall0},
          {"cpu_seconds", cpu_now() - cpu0},
          {"peak_bytes", peak},
          {"stages", stages}};
}

nlohmann::json draco_child(const std::string& input) {
  Result<TriMesh> mesh = read_mesh_for_codec(input);
  if (!mesh.is_ok()) return {{"error", mesh.status().message()}};
  reset_peak();
  const Span span;
  rd::DracoSettings settings;  // draco_encoder's defaults
  settings.quantization_bits = 11;
  settings.compression_level = 7;
  Result<std::vector<uint8_t>> bytes = rd::draco_encode(mesh.value(), settings);
  if (!bytes.is_ok()) return {{"error", bytes.status().message()}};
  nlohmann::json out = span.close("draco encode");
  out["bytes"] = bytes.value().size();
  return out;
}

// Runs `work` in a child process and returns the JSON it printed (one object).
template <typename Work>
nlohmann::json in_child(const Work& work) {
  int fds[2];
  if (pipe(fds) != 0) return {{"error", "pipe failed"}};
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0) return {{"error", "fork failed"}};
  if (pid == 0) {
    close(fds[0]);
    const std::string text = work().dump();
    size_t written = 0;
    while (written < text.size()) {
      const ssize_t n = write(fds[1], text.data() + written, text.size() - written);
      if (n <= 0) break;
      written += static_cast<size_t>(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) {
    text.append(buffer, static_cast<size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || text.empty()) {
    return {{"error", "the child process failed (status " + std::to_string(status) + ")"}};
  }
  return nlohmann::json::parse(text, nullptr, false);
}

std::string fixed(double v, int digits) {
  char s[64];
  std::snprintf(s, sizeof s, "%.*f", digits, v);
  return s;
}

void print_tables(const nlohmann::json& rows) {
  const char* stage_names[] = {"read", "base domain", "base mesh (Draco)", "remesh",
                               "wavelets + stream"};
  auto stage = [](const nlohmann::json& run, const std::string& name) -> const nlohmann::json* {
    for (const auto& s : run["stages"]) {
      if (s["stage"] == name) return &s;
    }
    return nullptr;
  };
  // The reference for the ratios: the first input's one-thread run.
  double first_cpu = 0;
  for (const auto& row : rows) {
    for (const auto& run : row["encodes"]) {
      if (first_cpu == 0 && run.contains("cpu_seconds")) first_cpu = run["cpu_seconds"];
    }
  }
  std::cout << "CPU seconds per stage (all threads), total wall and CPU seconds, the wall "
               "speedup over the first thread count, CPU over the first input's first run and "
               "over Draco's encoder:\n\n"
               "| input | faces | threads | base / J / finest faces | read | base domain | "
               "base mesh | remesh | wavelets + stream | total wall s | total CPU s | speedup | "
               "CPU / first | peak MB | Draco encode CPU s | CPU / Draco |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    const double draco = row["draco"].value("cpu_seconds", 0.0);
    double first_wall = 0;
    for (const auto& run : row["encodes"]) {
      if (first_wall == 0 && run.contains("wall_seconds")) first_wall = run["wall_seconds"];
    }
    for (const auto& run : row["encodes"]) {
      if (run.contains("error")) {
        std::cout << "| " << row["name"].get<std::string>()
                  << " | error: " << run["error"].get<std::string>() << " |\n";
        continue;
      }
      std::cout << "| " << row["name"].get<std::string>() << " | " << run["input_faces"] << " | "
                << run["threads"] << " | " << run["base_faces"] << " / " << run["levels"] << " / "
                << run["finest_faces"] << " |";
      for (const char* name : stage_names) {
        const nlohmann::json* s = stage(run, name);
        std::cout << " " << (s ? fixed((*s)["cpu_seconds"], 2) : "-") << " |";
      }
      const double cpu = run["cpu_seconds"], wall = run["wall_seconds"];
      std::cout << " " << fixed(wall, 2) << " | " << fixed(cpu, 2) << " | "
                << fixed(wall > 0 ? first_wall / wall : 0, 2) << " | "
                << fixed(first_cpu > 0 ? cpu / first_cpu : 0, 1) << " | "
                << fixed(run["peak_bytes"].get<double>() / 1048576.0, 0) << " | " << fixed(draco, 2)
                << " | " << fixed(draco > 0 ? cpu / draco : 0, 1) << " |\n";
    }
  }
  std::cout << "\nPeak resident MB per stage (one-thread runs first):\n\n| input | threads |";
  for (const char* name : stage_names) std::cout << " " << name << " |";
  std::cout << " Draco encode |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    for (const auto& run : row["encodes"]) {
      if (run.contains("error")) continue;
      std::cout << "| " << row["name"].get<std::string>() << " | " << run["threads"] << " |";
      for (const char* name : stage_names) {
        const nlohmann::json* s = stage(run, name);
        std::cout << " " << (s ? fixed((*s)["peak_bytes"].get<double>() / 1048576.0, 0) : "-")
                  << " |";
      }
      std::cout << " " << fixed(row["draco"].value("peak_bytes", 0.0) / 1048576.0, 0) << " |\n";
    }
  }
}

int run_bench_scale(const ScaleArgs& a) {
  const std::string mesh = a.mesh.empty() ? default_mesh() : a.mesh;
  nlohmann::json rows = nlohmann::json::array();
  for (int steps : a.subdivisions) {
    Result<std::string> input = subdivided_input(mesh, steps);
    if (!input.is_ok()) return report_error(input.status());
    nlohmann::json row = {{"name", stem_of(mesh) + (steps ? " loop " + std::to_string(steps) : "")},
                          {"input", input.value()},
                          {"subdivisions", steps}};
    row["encodes"] = nlohmann::json::array();
    for (int threads : a.threads) {
      if (!a.json)
        std::cerr << "bench-scale: " << input.value() << ", " << threads << " thread(s)\n";
      row["encodes"].push_back(in_child([&] { return encode_child(input.value(), threads); }));
      if (!a.json) std::cerr << "bench-scale: " << row["encodes"].back().dump() << "\n";
    }
    row["draco"] = in_child([&] { return draco_child(input.value()); });
    if (!a.json) std::cerr << "bench-scale: draco " << row["draco"].dump() << "\n";
    rows.push_back(row);
  }
  if (a.json) {
    std::cout << rows.dump(2) << "\n";
  } else {
    print_tables(rows);
  }
  return 0;
}

void setup(CLI::App& app) {
  auto a = std::make_shared<ScaleArgs>();
  auto* cmd = app.add_subcommand(
      "bench-scale",
      "Encoder time and peak memory per stage on a mesh and its Loop subdivisions, with Draco's "
      "encoder on the same inputs");
  cmd->add_option("MESH", a->mesh, "the mesh (default: bunny00.off in SEMIWAVE_DATA_DIR)");
  cmd->add_option("--subdivisions", a->subdivisions, "Loop subdivision steps, one input each")
      ->delimiter(',')
      ->check(CLI::Range(0, 4));
  cmd->add_option("--threads", a->threads, "encoder thread counts, one encode each")
      ->delimiter(',')
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--json", a->json, "print the measurements as JSON");
  cmd->callback([a] { exit_code() = run_bench_scale(*a); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("bench-scale", setup);

}  // namespace semiwave::cli
