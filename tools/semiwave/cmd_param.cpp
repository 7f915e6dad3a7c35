// `semiwave param DISC_MESH OUT_MESH --method ... --boundary ... [--solver ...] [--json]`:
// the fixed-boundary parameterization of a disc mesh, written as the planar mesh (u, v, 0) with
// the input's vertex and face order.
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "codec/common/halfedge.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/param/boundary_map.h"
#include "codec/encoder/param/disc_topology.h"
#include "codec/encoder/param/distortion.h"
#include "codec/encoder/param/parameterize.h"
#include "tools/semiwave/command.h"

namespace semiwave::cli {
namespace {

struct ParamCommandOptions {
  std::string input, output;
  param::Weights weights = param::Weights::kShapePreserving;
  param::BoundaryShape boundary = param::BoundaryShape::kCircle;
  param::Solver solver = param::Solver::kBiCgStab;
  param::Preconditioner preconditioner = param::Preconditioner::kAutomatic;
  double tolerance = 1e-10;
  bool json = false;
};

int run_param(const ParamCommandOptions& options) {
  Result<TriMesh> read = read_mesh(options.input);
  if (!read.is_ok()) return report_error(read.status());
  const TriMesh& mesh = read.value();
  auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
  if (!adjacency.is_ok()) return report_error(adjacency.status());
  const Status disc = param::check_disc(adjacency.value());
  if (!disc.is_ok()) {
    return report_error(Status(disc.code(), "'" + options.input + "': " + disc.message()));
  }
  const std::vector<uint32_t> loop = adjacency.value().boundary_loops().front();
  const param::FixedBoundary fixed =
      param::map_boundary_to_shape(mesh.positions, loop, options.boundary);
  if (fixed.vertices.empty()) {
    return report_error(Status(StatusCode::kInvalidMesh,
                               "'" + options.input + "': boundary loop of " +
                                   std::to_string(loop.size()) + " vertices is too short"));
  }
  param::ParamOptions param_options;
  param_options.weights = options.weights;
  param_options.solver = options.solver;
  param_options.preconditioner = options.preconditioner;
  param_options.tolerance = options.tolerance;
  Result<param::ParamResult> result =
      param::parameterize(mesh.positions, mesh.triangles, fixed, param_options);
  if (!result.is_ok()) return report_error(result.status());
  const param::ParamResult& r = result.value();

  TriMesh planar;
  planar.triangles = mesh.triangles;
  planar.positions.reserve(mesh.vertex_count());
  for (const Vec2& p : r.uv) planar.positions.push_back({p.x, p.y, 0.0});
  const Status written = write_mesh(options.output, planar);
  if (!written.is_ok()) return report_error(written);

  const param::Distortion d = param::measure_distortion(mesh.positions, mesh.triangles, r.uv);
  if (options.json) {
    nlohmann::json j;
    j["input"] = options.input;
    j["output"] = options.output;
    j["vertices"] = mesh.vertex_count();
    j["faces"] = mesh.face_count();
    j["boundary_vertices"] = loop.size();
    j["method"] = param::weights_name(options.weights);
    j["solver"] = param::solver_name(options.solver);
    const bool jacobi = options.preconditioner == param::Preconditioner::kDiagonal ||
                        (options.preconditioner == param::Preconditioner::kAutomatic &&
                         options.solver == param::Solver::kConjugateGradient);
    j["preconditioner"] = options.solver == param::Solver::kDirect              ? "none"
                          : jacobi                                              ? "jacobi"
                          : options.solver == param::Solver::kConjugateGradient ? "ic"
                                                                                : "ilut";
    j["iterations"] = r.iterations;
    j["residual"] = r.residual;
    j["seconds"] = r.seconds;
    j["solve_seconds"] = r.solve_seconds;
    j["fallback_vertices"] = r.fallback_vertices;
    j["flipped"] = d.flipped;
    j["angle_distortion_mean"] = d.angle_mean;
    j["angle_distortion_max"] = d.angle_max;
    j["stretch_l2"] = d.stretch_l2;
    std::cout << j.dump() << "\n";
  } else {
    std::cout << param::weights_name(options.weights) << " / " << param::solver_name(options.solver)
              << ": " << mesh.vertex_count() << " vertices, " << r.iterations << " iterations, "
              << "residual " << r.residual << ", " << r.seconds << " s; flipped " << d.flipped
              << ", angle distortion mean " << d.angle_mean << " rad (max " << d.angle_max
              << "), L2 stretch " << d.stretch_l2 << "\n";
  }
  return 0;
}

}  // namespace

void setup_param(CLI::App& app) {
  auto options = std::make_shared<ParamCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "param", "Parameterize a disc mesh over a convex domain; write the planar mesh (u, v, 0)");
  cmd->add_option("DISC_MESH", options->input, "a disc-topology triangle mesh")->required();
  cmd->add_option("OUT_MESH", options->output, "the planar mesh to write")->required();
  const std::map<std::string, param::Weights> methods = {
      {"shape-preserving", param::Weights::kShapePreserving},
      {"mean-value", param::Weights::kMeanValue},
      {"harmonic", param::Weights::kHarmonic},
      {"uniform", param::Weights::kUniform}};
  cmd->add_option("--method", options->weights, "weights (default shape-preserving)")
      ->transform(CLI::CheckedTransformer(methods, CLI::ignore_case));
  const std::map<std::string, param::BoundaryShape> shapes = {
      {"circle", param::BoundaryShape::kCircle},
      {"triangle", param::BoundaryShape::kTriangle},
      {"square", param::BoundaryShape::kSquare}};
  cmd->add_option("--boundary", options->boundary, "boundary polygon (default circle)")
      ->transform(CLI::CheckedTransformer(shapes, CLI::ignore_case));
  const std::map<std::string, param::Solver> solvers = {{"bicgstab", param::Solver::kBiCgStab},
                                                        {"cg", param::Solver::kConjugateGradient},
                                                        {"direct", param::Solver::kDirect}};
  cmd->add_option("--solver", options->solver, "linear solver (default bicgstab)")
      ->transform(CLI::CheckedTransformer(solvers, CLI::ignore_case));
  const std::map<std::string, param::Preconditioner> preconditioners = {
      {"auto", param::Preconditioner::kAutomatic},
      {"incomplete", param::Preconditioner::kIncomplete},
      {"jacobi", param::Preconditioner::kDiagonal}};
  cmd->add_option("--preconditioner", options->preconditioner,
                  "iterative solvers: auto (default: ILUT for Bi-CGSTAB, Jacobi for CG), "
                  "incomplete (ILUT / IC) or jacobi")
      ->transform(CLI::CheckedTransformer(preconditioners, CLI::ignore_case));
  cmd->add_option("--tolerance", options->tolerance, "relative residual (default 1e-10)");
  cmd->add_flag("--json", options->json, "print one JSON object with the solve and distortion");
  cmd->callback([options]() { exit_code() = run_param(*options); });
}

SEMIWAVE_REGISTER_COMMAND("param", setup_param);

}  // namespace semiwave::cli
