// read_mesh: pre-scan, OpenMesh's reader into a soup, then triangulate, weld, drop.
#include "codec/encoder/mesh/mesh_io.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "codec/encoder/mesh/format_scan.h"
#include "codec/encoder/mesh/mesh_report.h"
#include "codec/encoder/mesh/openmesh_soup_reader.h"
#include "codec/encoder/mesh/polygon_triangulation.h"

namespace semiwave {
namespace {

using mesh_internal::FileScan;
using mesh_internal::PolygonSoup;

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext.empty() ? ext : ext.substr(1);
}

Result<std::string> read_bytes(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st)) {
    return Status(StatusCode::kIoError, "cannot open '" + path + "': no such file");
  }
  if (std::filesystem::is_directory(st)) {
    return Status(StatusCode::kIoError, "cannot read '" + path + "': it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return Status(StatusCode::kIoError, "cannot open '" + path + "': " + std::strerror(errno));
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) {
    return Status(StatusCode::kIoError, "error while reading '" + path + "'");
  }
  return contents.str();
}

// OpenMesh parses coordinates as float; our scan's double must round to (within an ulp of)
// the same float, or the two parsers read different numbers and we keep OpenMesh's.
bool same_as_float(double exact, double from_float) {
  const auto f = static_cast<float>(exact);
  const auto g = static_cast<float>(from_float);
  return f == g || std::nextafter(f, g) == g;
}

Status check_soup(const PolygonSoup& soup, const FileScan& scan, const std::string& format,
                  const std::string& path) {
  const auto disagree = [&](const std::string& what, size_t ours, size_t theirs) {
    return Status(StatusCode::kMalformedInput,
                  "'" + path + "': the " + format + " file is inconsistent: its structure holds " +
                      std::to_string(ours) + " " + what + " but OpenMesh's reader found " +
                      std::to_string(theirs));
  };
  if (scan.vertex_count_known && scan.vertex_count != soup.positions.size()) {
    return disagree("vertices", scan.vertex_count, soup.positions.size());
  }
  // OpenMesh's STL reader drops facets whose corners coincide (read_mesh counts them).
  const bool may_drop = format == "stl" && soup.polygon_count() <= scan.polygon_count;
  if (scan.polygon_count_known && scan.polygon_count != soup.polygon_count() && !may_drop) {
    return disagree("faces", scan.polygon_count, soup.polygon_count());
  }
  for (size_t v = 0; v < soup.positions.size(); ++v) {
    if (!is_finite(soup.positions[v])) {
      return Status(StatusCode::kMalformedInput,
                    "'" + path + "': vertex " + std::to_string(v) + " has a non-finite coordinate");
    }
  }
  for (size_t f = 0; f < soup.polygon_count(); ++f) {
    if (soup.corner_count(f) < 3) {
      return Status(StatusCode::kMalformedInput,
                    "'" + path + "': face " + std::to_string(f) + " has " +
                        std::to_string(soup.corner_count(f)) + " corners (at least 3 needed)");
    }
    for (size_t i = soup.offsets[f]; i < soup.offsets[f + 1]; ++i) {
      const int64_t index = soup.indices[i];
      if (index < 0 || static_cast<uint64_t>(index) >= soup.positions.size()) {
        return Status(StatusCode::kMalformedInput,
                      "'" + path + "': face " + std::to_string(f) + " refers to vertex " +
                          std::to_string(index) + ", but the file has " +
                          std::to_string(soup.positions.size()) + " vertices");
      }
    }
  }
  return Status::ok();
}

// Maps every vertex to the first vertex with exactly the same position.
std::vector<uint32_t> weld_identical(const std::vector<Vec3>& positions) {
  std::vector<uint32_t> order(positions.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto less = [&](uint32_t a, uint32_t b) {
    const Vec3 &p = positions[a], &q = positions[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    if (p.z != q.z) return p.z < q.z;
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<uint32_t> representative(positions.size());
  for (size_t i = 0; i < order.size(); ++i) {
    if (i > 0 && positions[order[i]] == positions[order[i - 1]]) {
      representative[order[i]] = representative[order[i - 1]];
    } else {
      representative[order[i]] = order[i];
    }
  }
  return representative;
}

}  // namespace

Result<TriMesh> read_mesh(const std::string& path, MeshReadReport* report) {
  MeshReadReport local;
  MeshReadReport& r = report != nullptr ? *report : local;
  r = MeshReadReport{};
  r.format = lowercase_extension(path);
  Result<std::string> bytes = read_bytes(path);
  if (!bytes.is_ok()) return bytes.status();
  Result<FileScan> (*scan_format)(std::string_view, const std::string&) = nullptr;
  if (r.format == "off") scan_format = mesh_internal::scan_off;
  if (r.format == "obj") scan_format = mesh_internal::scan_obj;
  if (r.format == "ply") scan_format = mesh_internal::scan_ply;
  if (r.format == "stl") scan_format = mesh_internal::scan_stl;
  if (scan_format == nullptr) {
    return Status(StatusCode::kUnsupportedFormat, "'" + path + "': unknown mesh format '" +
                                                      r.format +
                                                      "' (expected .obj, .off, .ply or .stl)");
  }
  Result<FileScan> scanned = scan_format(bytes.value(), path);
  if (!scanned.is_ok()) return scanned.status();
  const FileScan& scan = scanned.value();

  Result<PolygonSoup> read = mesh_internal::read_soup_with_openmesh(path);
  if (!read.is_ok()) return read.status();
  PolygonSoup& soup = read.value();
  SEMIWAVE_RETURN_IF_ERROR(check_soup(soup, scan, r.format, path));

  r.file_vertices = soup.positions.size();
  r.file_faces = soup.polygon_count();
  if (r.format == "stl" && scan.polygon_count_known) {
    r.file_faces = scan.polygon_count;
    r.degenerate_facets_dropped = scan.polygon_count - soup.polygon_count();
  }
  if (scan.exact_positions && scan.positions.size() == soup.positions.size()) {
    bool consistent = true;
    for (size_t v = 0; v < soup.positions.size() && consistent; ++v) {
      for (int k = 0; k < 3; ++k) {
        consistent = consistent && same_as_float(scan.positions[v][k], soup.positions[v][k]);
      }
    }
    if (consistent) {
      soup.positions = scan.positions;
      r.double_precision = true;
    }
  }

  std::vector<Triangle> triangles;
  triangles.reserve(soup.indices.size() - 2 * soup.polygon_count());
  std::vector<uint32_t> corners;
  for (size_t f = 0; f < soup.polygon_count(); ++f) {
    corners.assign(soup.indices.begin() + static_cast<std::ptrdiff_t>(soup.offsets[f]),
                   soup.indices.begin() + static_cast<std::ptrdiff_t>(soup.offsets[f + 1]));
    const PolygonSplit split = triangulate_polygon(soup.positions, corners, &triangles);
    r.polygons_triangulated += split != PolygonSplit::kTriangle;
    r.nonconvex_polygons +=
        split == PolygonSplit::kEarClipping || split == PolygonSplit::kFanFallback;
  }

  std::vector<uint32_t> representative = weld_identical(soup.positions);
  // Welding must repair (STL's repeated corners, split seams), never damage: where merging
  // a group would pinch separate fans into one non-manifold vertex (two surfaces touching at
  // a point, as in cow.off), the group keeps its vertices apart.
  const std::vector<Triangle> unwelded = triangles;
  for (Triangle& t : triangles) {
    for (uint32_t& v : t) v = representative[v];
  }
  std::vector<uint32_t> group_size(soup.positions.size(), 0);
  for (uint32_t rep : representative) ++group_size[rep];
  bool any_weld = false;  // most files have no duplicates: skip the fan count then
  for (uint32_t v = 0; v < representative.size(); ++v)
    any_weld = any_weld || representative[v] != v;
  const std::vector<uint32_t> fans =
      any_weld ? count_vertex_fans(soup.positions.size(), triangles) : std::vector<uint32_t>();
  bool reverted = false;
  for (uint32_t v = 0; v < representative.size() && any_weld; ++v) {
    const uint32_t rep = representative[v];
    if (group_size[rep] > 1 && fans[rep] > 1) {
      r.duplicate_vertices_kept += rep != v;
      representative[v] = v;
      reverted = true;
    }
  }
  if (reverted) {
    triangles = unwelded;
    for (Triangle& t : triangles) {
      for (uint32_t& v : t) v = representative[v];
    }
  }
  size_t welded = 0;
  std::vector<uint32_t> new_index(soup.positions.size(), std::numeric_limits<uint32_t>::max());
  for (uint32_t v = 0; v < representative.size(); ++v) welded += representative[v] != v;
  for (const Triangle& t : triangles) {
    for (uint32_t v : t) new_index[v] = 0;  // referenced
  }
  TriMesh mesh;
  for (size_t v = 0; v < soup.positions.size(); ++v) {
    if (new_index[v] == 0 && representative[v] == v) {
      new_index[v] = static_cast<uint32_t>(mesh.positions.size());
      mesh.positions.push_back(soup.positions[v]);
    }
  }
  // Every vertex is kept, welded into an earlier one, or dropped.
  r.duplicate_vertices_welded = welded;
  r.unreferenced_vertices_dropped = soup.positions.size() - welded - mesh.positions.size();
  if (r.format == "stl") {
    // OpenMesh's STL reader already merged the facets' repeated corners: count those too
    // (derived from its vertex count, so approximate when it also dropped facets).
    r.file_vertices = 3 * r.file_faces;
    const size_t kept_corners = 3 * soup.polygon_count();
    if (kept_corners > soup.positions.size()) {
      r.duplicate_vertices_welded += kept_corners - soup.positions.size();
    }
  }
  for (Triangle& t : triangles) {
    for (uint32_t& v : t) v = new_index[v];
  }
  mesh.triangles = std::move(triangles);
  if (mesh.triangles.empty()) {
    return Status(StatusCode::kInvalidMesh, "'" + path + "' holds no faces (an empty mesh)");
  }
  return mesh;
}

}  // namespace semiwave
