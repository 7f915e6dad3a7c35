#include "codec/encoder/mesh/cgal_soup_reader.h"

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Simple_cartesian.h>

#include <array>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

namespace semiwave::mesh_internal {
namespace {

using Point = CGAL::Simple_cartesian<double>::Point_3;

void append_points(const std::vector<Point>& points, PolygonSoup* soup) {
  soup->positions.reserve(points.size());
  for (const Point& p : points) soup->positions.push_back({p.x(), p.y(), p.z()});
}

template <typename Polygon>
void append_polygons(const std::vector<Polygon>& polygons, PolygonSoup* soup) {
  for (const Polygon& polygon : polygons) {
    for (const auto index : polygon) soup->indices.push_back(static_cast<int64_t>(index));
    soup->offsets.push_back(soup->indices.size());
  }
}

// CGAL's OBJ reader refuses keywords it does not list (e.g. "l" polylines) and separates
// face corners by ' ' only: hand it just the v and f lines, tabs turned into spaces (our scan
// has checked the rest of the file).
std::string obj_vertices_and_faces(std::string_view bytes) {
  std::string kept;
  kept.reserve(bytes.size());
  size_t pos = 0;
  while (pos < bytes.size()) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) end = bytes.size();
    std::string line(bytes.substr(pos, end - pos));
    pos = end + 1;
    for (char& c : line) {
      if (c == '\t' || c == '\r') c = ' ';
    }
    const size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos || first + 1 >= line.size() || line[first + 1] != ' ' ||
        (line[first] != 'v' && line[first] != 'f')) {
      continue;
    }
    kept += line.substr(first);
    kept += '\n';
  }
  return kept;
}

}  // namespace

Result<PolygonSoup> read_soup_with_cgal(std::string_view bytes, const std::string& format,
                                        const std::string& path) {
  std::istringstream in(format == "obj" ? obj_vertices_and_faces(bytes) : std::string(bytes),
                        std::ios::in | std::ios::binary);
  std::vector<Point> points;
  PolygonSoup soup;
  bool ok = false;
  try {
    const auto quiet = CGAL::parameters::verbose(false);
    if (format == "stl") {
      std::vector<std::array<int, 3>> triangles;
      ok = CGAL::IO::read_STL(in, points, triangles, quiet);
      append_polygons(triangles, &soup);
    } else {
      // OBJ indices are int in CGAL's reader (negative ones resolved against the vertices
      // read so far); a wrong one comes out negative or too large and is caught by the caller.
      std::vector<std::vector<long long>> polygons;
      if (format == "off") ok = CGAL::IO::read_OFF(in, points, polygons, quiet);
      if (format == "obj") ok = CGAL::IO::read_OBJ(in, points, polygons, quiet);
      if (format == "ply") ok = CGAL::IO::read_PLY(in, points, polygons, quiet);
      append_polygons(polygons, &soup);
    }
  } catch (const std::exception& e) {
    return Status(StatusCode::kMalformedInput,
                  "'" + path + "': CGAL's " + format + " reader failed: " + e.what());
  }
  if (!ok) {
    return Status(StatusCode::kMalformedInput,
                  "'" + path + "': CGAL's " + format + " reader could not parse the file");
  }
  append_points(points, &soup);
  return soup;
}

}  // namespace semiwave::mesh_internal
