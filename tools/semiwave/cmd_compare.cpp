// `semiwave compare REFERENCE TEST [--samples N] [--json]`: the project's Metro-style distance
// (codec/encoder/metric/surface_distance.h) between two mesh files, e.g. an input and a decoded
// level. Both files are read as they are (no repair: the metric takes any triangle soup).
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/metric/surface_distance.h"
#include "tools/semiwave/command.h"

namespace semiwave::cli {
namespace {

struct CompareArgs {
  std::string reference, test;
  size_t samples = 100000;
  bool json = false;
};

int run_compare(const CompareArgs& a) {
  Result<TriMesh> reference = read_mesh(a.reference);
  if (!reference.is_ok()) return report_error(reference.status());
  Result<TriMesh> test = read_mesh(a.test);
  if (!test.is_ok()) return report_error(test.status());
  DistanceOptions options;
  options.samples = a.samples;
  const SurfaceDistance d = surface_distance(reference.value(), test.value(), options);
  if (a.json) {
    // JSON has no infinity: identical surfaces report psnr null and "identical": true.
    nlohmann::json j = {{"reference", a.reference},
                        {"test", a.test},
                        {"samples", a.samples},
                        {"rms", d.rms},
                        {"hausdorff", d.hausdorff},
                        {"rms_reference_to_test", d.rms_ab},
                        {"rms_test_to_reference", d.rms_ba},
                        {"max_reference_to_test", d.max_ab},
                        {"max_test_to_reference", d.max_ba},
                        {"identical", d.rms == 0 && d.hausdorff == 0}};
    j["psnr"] = std::isfinite(d.psnr) ? nlohmann::json(d.psnr) : nlohmann::json();
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "rms " << d.rms << ", hausdorff " << d.hausdorff
              << " (of the reference's diagonal), psnr " << d.psnr << " dB\n";
  }
  return 0;
}

void setup_compare(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Metro-style distance between two meshes (RMS, Hausdorff, PSNR relative to the "
      "reference's bounding-box diagonal)");
  cmd->add_option("REFERENCE", a->reference, "reference mesh (e.g. the input)")->required();
  cmd->add_option("TEST", a->test, "mesh to measure (e.g. a decoded level)")->required();
  cmd->add_option("--samples", a->samples, "random area-uniform samples on each surface")
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "print the distances as JSON");
  cmd->callback([a] { exit_code() = run_compare(*a); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("compare", setup_compare);

}  // namespace semiwave::cli
