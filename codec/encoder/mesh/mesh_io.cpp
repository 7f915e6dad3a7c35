// read_mesh: pre-scan, then the scan's own soup or CGAL's (or tinygltf's) reader, then triangulate,
// weld, drop.
#include "codec/encoder/mesh/mesh_io.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "codec/encoder/mesh/cgal_soup_reader.h"
#include "codec/encoder/mesh/format_scan.h"
#include "codec/encoder/mesh/gltf_io.h"
#include "codec/encoder/mesh/mesh_report.h"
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
  // Blocks appended to a string reserved at the file's size (a hint only: read to the end),
  // not a stringstream: its growth and final copy took a third of bunny00's read.
  std::string contents;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size <= (std::uintmax_t{1} << 32)) contents.reserve(static_cast<size_t>(size));
  std::vector<char> block(size_t{1} << 16);
  while (in.read(block.data(), static_cast<std::streamsize>(block.size())) || in.gcount() > 0) {
    contents.append(block.data(), static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) {
    return Status(StatusCode::kIoError, "error while reading '" + path + "'");
  }
  return contents;
}

// `strip_faces`: triangles of PLY strips appended to CGAL's faces (not in scan's count).
Status check_soup(const PolygonSoup& soup, const FileScan& scan, const std::string& format,
                  const std::string& path, size_t strip_faces) {
  const auto disagree = [&](const std::string& what, size_t ours, size_t theirs) {
    return Status(StatusCode::kMalformedInput,
                  "'" + path + "': the " + format + " file is inconsistent: its structure holds " +
                      std::to_string(ours) + " " + what + " but CGAL's reader found " +
                      std::to_string(theirs));
  };
  if (scan.vertex_count_known && scan.vertex_count != soup.positions.size()) {
    return disagree("vertices", scan.vertex_count, soup.positions.size());
  }
  if (scan.polygon_count_known && scan.polygon_count + strip_faces != soup.polygon_count()) {
    return disagree("faces", scan.polygon_count + strip_faces, soup.polygon_count());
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
  const bool gltf = r.format == "gltf" || r.format == "glb";
  if (scan_format == nullptr && !gltf) {
    return Status(StatusCode::kUnsupportedFormat,
                  "'" + path + "': unknown mesh format '" + r.format +
                      "' (expected .obj, .off, .ply, .stl, .gltf or .glb)");
  }
  const auto no_faces = [&]() {
    return Status(StatusCode::kInvalidMesh, "'" + path + "' holds no faces (an empty mesh)");
  };
  PolygonSoup soup;
  if (gltf) {
    mesh_internal::GltfReadInfo info;
    Result<PolygonSoup> read =
        mesh_internal::read_soup_from_gltf(bytes.value(), r.format == "glb", path, &info);
    if (!read.is_ok()) return read.status();
    soup = std::move(read).value();
    r.reader = "tinygltf";
    r.gltf_nodes = info.nodes;
    r.gltf_primitives = info.primitives;
    r.gltf_primitives_skipped = info.primitives_skipped;
    SEMIWAVE_RETURN_IF_ERROR(check_soup(soup, FileScan{}, r.format, path, 0));
    if (soup.polygon_count() == 0) return no_faces();
  } else {
    Result<FileScan> scanned = scan_format(bytes.value(), path);
    if (!scanned.is_ok()) return scanned.status();
    FileScan& scan = scanned.value();
    // CGAL refuses a file without faces outright: say what is wrong instead.
    if (scan.polygon_count_known && scan.polygon_count == 0 && scan.strip_triangles.empty()) {
      return no_faces();
    }
    if (scan.narrow_face_indices || scan.complete_soup) {
      // 8- or 16-bit PLY face lists, which CGAL refuses, or a file the scan has read whole:
      // every vertex at double precision and every face.
      soup.indices = std::move(scan.faces.indices);
      soup.offsets = std::move(scan.faces.offsets);
      soup.positions = std::move(scan.positions);
      r.reader = r.format == "ply" ? "semiwave PLY scan" : "semiwave OFF scan";
    } else {
      Result<PolygonSoup> read = mesh_internal::read_soup_with_cgal(bytes.value(), r.format, path);
      if (!read.is_ok()) return read.status();
      soup = std::move(read).value();
      r.reader = "CGAL";
    }
    r.double_precision = true;
    for (size_t i = 0; i < scan.strip_triangles.size(); i += 3) {
      soup.indices.insert(soup.indices.end(),
                          scan.strip_triangles.begin() + static_cast<std::ptrdiff_t>(i),
                          scan.strip_triangles.begin() + static_cast<std::ptrdiff_t>(i + 3));
      soup.offsets.push_back(soup.indices.size());
    }
    r.strip_triangles = scan.strip_triangles.size() / 3;
    SEMIWAVE_RETURN_IF_ERROR(check_soup(soup, scan, r.format, path, r.strip_triangles));
  }

  r.file_vertices = soup.positions.size();
  r.file_faces = soup.polygon_count();
  if (r.format == "stl") {
    // CGAL merged the facets' corners by position; facets left with a repeated corner
    // (zero area) are dropped, and counted.
    PolygonSoup kept;
    kept.positions = std::move(soup.positions);
    for (size_t f = 0; f < soup.polygon_count(); ++f) {
      const int64_t* c = soup.indices.data() + soup.offsets[f];
      if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0]) {
        ++r.degenerate_facets_dropped;
        continue;
      }
      kept.indices.insert(kept.indices.end(), c, c + 3);
      kept.offsets.push_back(kept.indices.size());
    }
    soup = std::move(kept);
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
    // CGAL's STL reader already merged the facets' repeated corners: count those too.
    r.file_vertices = 3 * r.file_faces;
    r.duplicate_vertices_welded += r.file_vertices - soup.positions.size();
  }
  for (Triangle& t : triangles) {
    for (uint32_t& v : t) v = new_index[v];
  }
  mesh.triangles = std::move(triangles);
  if (mesh.triangles.empty()) return no_faces();
  return mesh;
}

}  // namespace semiwave
