// Structure scans of OFF, OBJ and STL files (PLY is in ply_scan.cpp).
#include "codec/encoder/mesh/format_scan.h"

#include <cmath>
#include <string>

#include "codec/encoder/mesh/scan_util.h"

namespace semiwave::mesh_internal {
namespace {

std::string line_at(size_t line) { return "line " + std::to_string(line); }

// Parses the first three tokens of a vertex record as finite coordinates.
Status parse_vertex(const std::vector<std::string_view>& tokens, size_t first, size_t vertex,
                    size_t line, const std::string& path, Vec3* p) {
  if (tokens.size() < first + 3) {
    return malformed(path, line_at(line) + ": vertex " + std::to_string(vertex) +
                               " has fewer than 3 coordinates");
  }
  for (int k = 0; k < 3; ++k) {
    const std::string_view token = tokens[first + static_cast<size_t>(k)];
    double value = 0.0;
    if (!parse_double(token, &value)) {
      return malformed(path, line_at(line) + ": vertex " + std::to_string(vertex) + ": " +
                                 quoted(token) + " is not a number");
    }
    if (!std::isfinite(value)) {
      return malformed(path, "vertex " + std::to_string(vertex) + " (" + line_at(line) +
                                 ") has a non-finite coordinate " + quoted(token));
    }
    (*p)[k] = value;
  }
  return Status::ok();
}

Status check_index(int64_t index, size_t vertex_count, size_t face, size_t line,
                   const std::string& path) {
  if (index < 0 || static_cast<uint64_t>(index) >= vertex_count) {
    return malformed(path, "face " + std::to_string(face) + " (" + line_at(line) +
                               ") refers to vertex " + std::to_string(index) +
                               ", but the file has " + std::to_string(vertex_count) + " vertices");
  }
  return Status::ok();
}

}  // namespace

Result<FileScan> scan_off(std::string_view bytes, const std::string& path) {
  LineCursor cursor(bytes);
  std::string_view line;
  std::vector<std::string_view> tokens;
  if (!cursor.next_content(&line)) return malformed(path, "empty file (expected an OFF header)");
  split_tokens(strip_comment(line), &tokens);
  // [ST][C][N][4][n]OFF: texture coordinates, colours, normals, homogeneous w (CGAL reads
  // them all and divides by w), or a dimension other than 3.
  const std::string_view keyword = tokens.front();
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF" ||
      keyword.find_first_not_of("STCN4n") < keyword.size() - 3) {
    return malformed(path, "not an OFF file: the first line is " + quoted(line));
  }
  if (keyword.find('n') != std::string_view::npos) {
    return Status(StatusCode::kUnsupportedFormat,
                  "'" + path + "': n-dimensional OFF (nOFF) is not supported");
  }
  if (tokens.size() >= 2 && tokens[1] == "BINARY") {
    // CGAL 5.5's polygon-soup reader does not consume the colour count that ends every
    // binary face in Geomview's format, so it misreads every face after the first.
    return Status(StatusCode::kUnsupportedFormat,
                  "'" + path + "': binary OFF is not supported (convert it to ASCII OFF or PLY)");
  }
  // The counts follow on the next content line, or on the header line itself.
  tokens.erase(tokens.begin());
  if (tokens.empty()) {
    if (!cursor.next_content(&line)) {
      return malformed(path, "truncated OFF: the file ends before the vertex and face counts");
    }
    split_tokens(strip_comment(line), &tokens);
  }
  int64_t nv = 0, nf = 0;
  if (tokens.size() < 2 || !parse_int(tokens[0], &nv) || !parse_int(tokens[1], &nf) || nv < 0 ||
      nf < 0) {
    return malformed(path, line_at(cursor.line_number()) +
                               ": expected the vertex, face and edge "
                               "counts, found " +
                               quoted(line));
  }
  FileScan scan;
  scan.vertex_count_known = scan.polygon_count_known = true;
  scan.vertex_count = static_cast<size_t>(nv);
  scan.polygon_count = static_cast<size_t>(nf);
  // Extra per-vertex values (normals, colours, texture coordinates) follow x y z; for 4OFF
  // the position is x/w, y/w, z/w: CGAL's then.
  scan.exact_positions = keyword.find('4') == std::string_view::npos;
  if (nv > static_cast<int64_t>(bytes.size() / 6) || nf > static_cast<int64_t>(bytes.size() / 8)) {
    // Each vertex needs at least "0 0 0\n", each face "3 0 1 2\n": no need to read on.
    return malformed(path, "truncated OFF: the header declares " + std::to_string(nv) +
                               " vertices and " + std::to_string(nf) + " faces, more than a " +
                               std::to_string(bytes.size()) + "-byte file can hold");
  }
  scan.positions.resize(scan.vertex_count);
  scan.complete_soup = scan.exact_positions;
  if (scan.complete_soup) {
    scan.faces.offsets.reserve(scan.polygon_count + 1);
    scan.faces.indices.reserve(3 * scan.polygon_count);
  }
  for (size_t v = 0; v < scan.vertex_count; ++v) {
    if (!cursor.next_content(&line)) {
      return malformed(path, "truncated OFF: the header declares " + std::to_string(nv) +
                                 " vertices, but the file ends after " + std::to_string(v));
    }
    split_tokens(strip_comment(line), &tokens);
    SEMIWAVE_RETURN_IF_ERROR(
        parse_vertex(tokens, 0, v, cursor.line_number(), path, &scan.positions[v]));
  }
  for (size_t f = 0; f < scan.polygon_count; ++f) {
    if (!cursor.next_content(&line)) {
      return malformed(path, "truncated OFF: the header declares " + std::to_string(nf) +
                                 " faces, but the file ends after " + std::to_string(f));
    }
    split_tokens(strip_comment(line), &tokens);
    int64_t n = 0;
    if (!parse_int(tokens[0], &n) || n < 0) {
      return malformed(path, line_at(cursor.line_number()) + ": face " + std::to_string(f) +
                                 " does not start with a corner count: " + quoted(line));
    }
    if (n < 3) {
      return malformed(path, "face " + std::to_string(f) + " (" + line_at(cursor.line_number()) +
                                 ") has " + std::to_string(n) + " corners (at least 3 needed)");
    }
    if (tokens.size() < static_cast<size_t>(n) + 1) {
      return malformed(path, "face " + std::to_string(f) + " (" + line_at(cursor.line_number()) +
                                 ") lists " + std::to_string(tokens.size() - 1) + " of its " +
                                 std::to_string(n) + " vertex indices");
    }
    for (size_t k = 1; k <= static_cast<size_t>(n); ++k) {
      int64_t index = 0;
      if (!parse_int(tokens[k], &index)) {
        return malformed(path, "face " + std::to_string(f) + " (" + line_at(cursor.line_number()) +
                                   "): " + quoted(tokens[k]) + " is not a vertex index");
      }
      SEMIWAVE_RETURN_IF_ERROR(
          check_index(index, scan.vertex_count, f, cursor.line_number(), path));
      if (scan.complete_soup) scan.faces.indices.push_back(index);
    }
    if (scan.complete_soup) scan.faces.offsets.push_back(scan.faces.indices.size());
  }
  return scan;
}

Result<FileScan> scan_obj(std::string_view bytes, const std::string& path) {
  LineCursor cursor(bytes);
  std::string_view line;
  std::vector<std::string_view> tokens;
  FileScan scan;
  scan.vertex_count_known = scan.polygon_count_known = true;
  scan.exact_positions = true;
  struct Reference {
    int64_t index;
    size_t face, line;
  };
  std::vector<Reference> references;
  while (cursor.next_content(&line)) {
    split_tokens(strip_comment(line), &tokens);
    if (tokens[0] == "v") {
      Vec3 p;
      SEMIWAVE_RETURN_IF_ERROR(
          parse_vertex(tokens, 1, scan.positions.size(), cursor.line_number(), path, &p));
      scan.positions.push_back(p);
    } else if (tokens[0] == "f") {
      const size_t face = scan.polygon_count++;
      if (tokens.size() < 4) {
        return malformed(
            path, "face " + std::to_string(face) + " (" + line_at(cursor.line_number()) + ") has " +
                      std::to_string(tokens.size() - 1) + " corners (at least 3 needed)");
      }
      for (size_t k = 1; k < tokens.size(); ++k) {
        const std::string_view corner = tokens[k].substr(0, tokens[k].find('/'));
        int64_t index = 0;
        if (!parse_int(corner, &index) || index == 0) {
          return malformed(path, "face " + std::to_string(face) + " (" +
                                     line_at(cursor.line_number()) + "): " + quoted(tokens[k]) +
                                     " is not a vertex reference");
        }
        // Negative references count back from the last vertex defined so far.
        const int64_t zero_based =
            index > 0 ? index - 1 : static_cast<int64_t>(scan.positions.size()) + index;
        references.push_back({zero_based, face, cursor.line_number()});
      }
    }
  }
  scan.vertex_count = scan.positions.size();
  for (const Reference& r : references) {
    SEMIWAVE_RETURN_IF_ERROR(check_index(r.index, scan.vertex_count, r.face, r.line, path));
  }
  return scan;
}

Result<FileScan> scan_stl(std::string_view bytes, const std::string& path) {
  // Binary STL: 80-byte header, uint32 triangle count, 50 bytes per triangle. A file whose
  // size matches that is binary even if its header happens to start with "solid".
  const bool maybe_binary = bytes.size() >= 84;
  const uint64_t declared = maybe_binary ? load_le<uint32_t>(bytes.data() + 80) : 0;
  if (maybe_binary && bytes.size() == 84 + 50 * declared) {
    for (uint64_t t = 0; t < declared; ++t) {
      const char* record = bytes.data() + 84 + 50 * t + 12;  // skip the normal
      for (int k = 0; k < 9; ++k) {
        if (!std::isfinite(load_le<float>(record + 4 * k))) {
          return malformed(path, "triangle " + std::to_string(t) + " has a non-finite coordinate");
        }
      }
    }
    FileScan scan;
    scan.polygon_count_known = true;
    scan.polygon_count = declared;
    return scan;  // counts not comparable: OpenMesh welds STL's repeated corners itself
  }
  if (bytes.substr(0, 5) != "solid") {
    if (!maybe_binary) {
      return malformed(path, "not an STL file: too short for binary STL and no 'solid' keyword");
    }
    return malformed(path, "not a valid STL file: as binary STL its header declares " +
                               std::to_string(declared) + " triangles (" +
                               std::to_string(84 + 50 * declared) + " bytes) but the file has " +
                               std::to_string(bytes.size()) +
                               " bytes (truncated?), and it does not start with 'solid'");
  }
  LineCursor cursor(bytes);
  std::string_view line;
  std::vector<std::string_view> tokens;
  size_t corners = 0, facets = 0;
  bool ended = false;
  while (cursor.next_content(&line)) {
    split_tokens(line, &tokens);
    if (tokens[0] == "vertex") {
      Vec3 p;
      SEMIWAVE_RETURN_IF_ERROR(parse_vertex(tokens, 1, corners, cursor.line_number(), path, &p));
      ++corners;
    } else if (tokens[0] == "endfacet") {
      if (corners != 3 * (facets + 1)) {
        return malformed(path, line_at(cursor.line_number()) + ": facet " + std::to_string(facets) +
                                   " does not have 3 vertices");
      }
      ++facets;
    } else if (tokens[0] == "endsolid") {
      ended = true;
    }
  }
  if (!ended || corners != 3 * facets) {
    return malformed(path, "truncated ASCII STL: the file ends inside facet " +
                               std::to_string(facets) + " (no 'endsolid')");
  }
  FileScan scan;
  scan.polygon_count_known = true;
  scan.polygon_count = facets;
  return scan;
}

}  // namespace semiwave::mesh_internal
