// `semiwave info FILE [--json]`: what a file holds and whether the codec can take it.
// Meshes get the validation report of the mesh as read, what repair_mesh would change (the
// encoder repairs every input: mesh_repair.h) and whether the repaired mesh is valid;
// Semiwave streams (first bytes "SWV") go to stream_info.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/mesh/mesh_report.h"
#include "tools/semiwave/command.h"
#include "tools/semiwave/repair_json.h"
#include "tools/semiwave/stream_info.h"

namespace semiwave::cli {
namespace {

struct InfoOptions {
  std::string path;
  bool json = false;
};

bool starts_with_stream_magic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[3] = {};
  return in.read(magic, 3) && magic[0] == 'S' && magic[1] == 'W' && magic[2] == 'V';
}

// Streams: tools/semiwave/stream_info.cpp (header fields, every chunk, decodable levels).
int stream_info(const InfoOptions& options) {
  return print_stream_info(options.path, options.json);
}

nlohmann::ordered_json vec_json(const Vec3& v) {
  return nlohmann::ordered_json::array({v.x, v.y, v.z});
}

// The repaired mesh: its report and validity, or why repair_mesh gave up.
struct AfterRepair {
  RepairReport repairs;
  Status status;  // repair_mesh's error, else validate_for_codec of its output
  MeshReport report;
};

nlohmann::ordered_json report_json(const std::string& path, const MeshReadReport& read,
                                   const MeshReport& r, const Status& validity,
                                   const AfterRepair& after) {
  nlohmann::ordered_json j;
  j["file"] = path;
  j["format"] = read.format;
  j["vertices"] = r.vertices;
  j["faces"] = r.faces;
  j["edges"] = r.edges;
  j["components"] = r.components.size();
  j["boundary_edges"] = r.boundary_edges;
  j["boundary_loops"] = r.boundary_loops;
  j["euler_characteristic"] = r.euler_characteristic;
  j["genus"] = r.genus;
  j["non_manifold_edges"] = r.non_manifold_edges;
  j["non_manifold_vertices"] = r.non_manifold_vertices;
  j["degenerate_faces"] = r.degenerate_faces;
  j["isolated_vertices"] = r.isolated_vertices;
  j["min_face_area"] = r.min_face_area;
  j["bbox_min"] = vec_json(r.bbox.min);
  j["bbox_max"] = vec_json(r.bbox.max);
  j["bbox_diagonal"] = r.bbox_diagonal;
  nlohmann::ordered_json components = nlohmann::ordered_json::array();
  for (const MeshReport::Component& c : r.components) {
    components.push_back({{"vertices", c.vertices},
                          {"edges", c.edges},
                          {"faces", c.faces},
                          {"boundary_loops", c.boundary_loops},
                          {"euler_characteristic", c.euler_characteristic},
                          {"genus", c.genus}});
  }
  j["component_list"] = components;
  j["read"] = {{"file_vertices", read.file_vertices},
               {"file_faces", read.file_faces},
               {"polygons_triangulated", read.polygons_triangulated},
               {"nonconvex_polygons", read.nonconvex_polygons},
               {"duplicate_vertices_welded", read.duplicate_vertices_welded},
               {"duplicate_vertices_kept", read.duplicate_vertices_kept},
               {"unreferenced_vertices_dropped", read.unreferenced_vertices_dropped},
               {"degenerate_facets_dropped", read.degenerate_facets_dropped},
               {"double_precision", read.double_precision}};
  j["valid"] = validity.is_ok();
  if (!validity.is_ok()) j["error"] = validity.message();
  j["repairs"] = repairs_json(after.repairs);
  nlohmann::ordered_json a;
  a["valid"] = after.status.is_ok();
  if (!after.status.is_ok()) a["error"] = after.status.message();
  a["vertices"] = after.report.vertices;
  a["faces"] = after.report.faces;
  a["edges"] = after.report.edges;
  a["components"] = after.report.components.size();
  a["boundary_loops"] = after.report.boundary_loops;
  a["euler_characteristic"] = after.report.euler_characteristic;
  a["genus"] = after.report.genus;
  j["after_repair"] = a;
  return j;
}

void print_report_text(const std::string& path, const MeshReadReport& read, const MeshReport& r,
                       const Status& validity, const AfterRepair& after) {
  const auto row = [](const char* label, const std::string& value) {
    std::printf("%-22s %s\n", label, value.c_str());
  };
  const auto num = [](auto n) { return std::to_string(n); };
  const auto vec = [](const Vec3& v) {
    char s[96];
    std::snprintf(s, sizeof(s), "%.9g %.9g %.9g", v.x, v.y, v.z);
    return std::string(s);
  };
  row("file", path + " (" + read.format + ")");
  row("vertices", num(r.vertices));
  row("faces", num(r.faces));
  row("edges", num(r.edges));
  row("components", num(r.components.size()));
  row("boundary loops", num(r.boundary_loops));
  row("euler characteristic", num(r.euler_characteristic));
  row("genus", num(r.genus));
  row("non-manifold edges", num(r.non_manifold_edges));
  row("non-manifold vertices", num(r.non_manifold_vertices));
  row("degenerate faces", num(r.degenerate_faces));
  row("isolated vertices", num(r.isolated_vertices));
  row("bbox min", vec(r.bbox.min));
  row("bbox max", vec(r.bbox.max));
  char diagonal[32];
  std::snprintf(diagonal, sizeof(diagonal), "%.9g", r.bbox_diagonal);
  row("bbox diagonal", diagonal);
  row("read",
      num(read.duplicate_vertices_welded) + " duplicate vertices welded, " +
          num(read.unreferenced_vertices_dropped) + " unreferenced dropped, " +
          num(read.polygons_triangulated) + " polygons triangulated" +
          (read.degenerate_facets_dropped == 0
               ? ""
               : ", " + num(read.degenerate_facets_dropped) + " degenerate STL facets dropped") +
          (read.duplicate_vertices_kept == 0
               ? ""
               : ", " + num(read.duplicate_vertices_kept) +
                     " duplicates kept apart (welding would pinch fans)") +
          (read.double_precision ? "" : ", coordinates parsed as float"));
  if (r.components.size() > 1) {
    constexpr size_t kShown = 10;
    for (size_t i = 0; i < r.components.size() && i < kShown; ++i) {
      const MeshReport::Component& c = r.components[i];
      row(i == 0 ? "per component" : "", "#" + num(i) + ": " + num(c.vertices) + " vertices, " +
                                             num(c.faces) + " faces, " + num(c.boundary_loops) +
                                             " boundary loops, genus " + num(c.genus));
    }
    if (r.components.size() > kShown) {
      row("", "... " + num(r.components.size() - kShown) + " more");
    }
  }
  row("valid for the codec", validity.is_ok() ? "yes" : "no: " + validity.message());
  row("repair", repair_summary(after.repairs));
  const MeshReport& a = after.report;
  row("after repair", after.status.is_ok()
                          ? "valid for the codec: " + num(a.vertices) + " vertices, " +
                                num(a.faces) + " faces, " + num(a.components.size()) +
                                " components, " + num(a.boundary_loops) +
                                " boundary loops, genus " + num(a.genus)
                          : "not valid for the codec: " + after.status.message());
}

int mesh_info(const InfoOptions& options) {
  MeshReadReport read;
  Result<TriMesh> mesh = read_mesh(options.path, &read);
  if (!mesh.is_ok()) {
    if (options.json) {
      const nlohmann::ordered_json j = {{"file", options.path},
                                        {"valid", false},
                                        {"error", mesh.status().message()},
                                        {"error_code", status_code_name(mesh.status().code())}};
      std::cout << j.dump(2) << "\n";
    }
    return report_error(mesh.status());
  }
  const MeshReport report = compute_mesh_report(mesh.value());
  const Status validity = validate_for_codec(report);
  AfterRepair after;
  Result<TriMesh> repaired = repair_mesh(mesh.value(), &after.repairs);
  if (repaired.is_ok()) {
    after.report = compute_mesh_report(repaired.value());
    after.status = validate_for_codec(after.report);
  } else {
    after.status = repaired.status();
  }
  if (options.json) {
    std::cout << report_json(options.path, read, report, validity, after).dump(2) << "\n";
  } else {
    print_report_text(options.path, read, report, validity, after);
  }
  std::cout.flush();
  std::fflush(stdout);
  // The encoder repairs its input: the exit status says whether it can take the file.
  if (after.status.is_ok()) return 0;
  return report_error(Status(
      after.status.code(),
      "'" + options.path + "': " +
          (validity.is_ok() ? after.status.message()
                            : validity.message() + "; after repair: " + after.status.message())));
}

int run_info(const InfoOptions& options) {
  // A .swv file without the magic is a broken stream, not an unknown mesh format: the stream
  // reader says so precisely.
  const bool swv_name =
      options.path.size() >= 4 && options.path.compare(options.path.size() - 4, 4, ".swv") == 0;
  return starts_with_stream_magic(options.path) || swv_name ? stream_info(options)
                                                            : mesh_info(options);
}

}  // namespace

void setup_info(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "info",
      "Describe a mesh (.obj .off .ply .stl): size, topology, defects, and whether the codec "
      "can take it");
  cmd->add_option("FILE", options->path, "the mesh to describe")->required();
  cmd->add_flag("--json", options->json,
                "print one JSON object (vertices, faces, edges, components, boundary_loops, "
                "genus, euler_characteristic, non_manifold_edges, non_manifold_vertices, "
                "degenerate_faces, bbox_min, bbox_max, bbox_diagonal, valid, error, repairs, "
                "after_repair, ...)");
  cmd->footer(
      "Reports vertex, face and edge counts; connected components with their boundary loops, "
      "Euler characteristic and genus; non-manifold edges and vertices; degenerate faces; the "
      "bounding box; and what reading did (welded duplicates, dropped unused vertices, "
      "triangulated polygons). \"valid\" is the mesh as read; \"repairs\" counts what the "
      "encoder's repair would change (welds, dropped degenerate and duplicate faces, split "
      "non-manifold edges and vertices, flipped faces, split edges joining boundary loops) and "
      "\"after_repair\" describes the mesh the encoder would take.\n"
      "Exit status: 0 the codec can take the mesh (after repair); 1 the file is missing or "
      "unreadable; 2 the file is malformed, of an unknown format, or a mesh the codec cannot "
      "take even after repair (the reason goes to stderr).");
  cmd->callback([options]() { exit_code() = run_info(*options); });
}

SEMIWAVE_REGISTER_COMMAND("info", setup_info);

}  // namespace semiwave::cli
