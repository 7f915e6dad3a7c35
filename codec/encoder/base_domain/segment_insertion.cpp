#include "codec/encoder/base_domain/segment_insertion.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace semiwave::base_domain {

uint32_t find_halfedge(const CutMesh& mesh, uint32_t from, uint32_t to) {
  for (uint32_t h : outgoing_halfedges(mesh, from)) {
    if (mesh.to(h) == to) return h;
  }
  return kNone;
}

Status mark_path(CutMesh& mesh, const std::vector<uint32_t>& path, uint32_t curve) {
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    uint32_t h = find_halfedge(mesh, path[i], path[i + 1]);
    if (h == kNone) {
      // The edge may exist only in the direction path[i+1] -> path[i] (boundary edge).
      h = find_halfedge(mesh, path[i + 1], path[i]);
      if (h == kNone) {
        return Status(StatusCode::kInternal, "curve path has no edge " + std::to_string(path[i]) +
                                                 "-" + std::to_string(path[i + 1]));
      }
    }
    mesh.curve[h] = curve;
    if (mesh.twin[h] != kNone) mesh.curve[mesh.twin[h]] = curve;
  }
  return Status::ok();
}

Status insert_segment(CutMesh& mesh, std::vector<Vec2>& uv, uint32_t from, uint32_t to,
                      const FaceSet& faces, const SegmentOptions& options,
                      std::vector<uint8_t>& locked, std::vector<uint32_t>* path_out) {
  auto fail = [&](const std::string& what) {
    return Status(StatusCode::kInternal,
                  "segment " + std::to_string(from) + " -> " + std::to_string(to) + ": " + what);
  };
  if (uv.size() < mesh.vertex_count()) uv.resize(mesh.vertex_count());
  const Vec2 origin = uv[from];
  const Vec2 d = uv[to] - origin;
  const double length2 = dot(d, d);
  if (!(length2 > 0)) return fail("zero length in the parameter domain");
  const double inv_length = 1.0 / std::sqrt(length2);
  auto side = [&](uint32_t v) { return cross(d, uv[v] - origin) * inv_length; };
  auto along = [&](Vec2 p) { return dot(p - origin, d) / length2; };

  std::vector<uint32_t> path{from};
  uint32_t cur = from;
  const size_t max_steps = 4 * mesh.face_count() + 64;
  for (size_t step = 0; cur != to; ++step) {
    if (step > max_steps) return fail("no arrival within the step bound");
    const std::vector<uint32_t> around = outgoing_halfedges(mesh, cur);
    const double cur_along = along(uv[cur]);
    uint32_t best_link = kNone;
    double best_t = 0, best_along = -1e300;
    bool reached = false, any_face = false;
    for (uint32_t h : around) {
      if (!faces.contains(mesh, h / 3)) continue;
      any_face = true;
      const uint32_t link = CutMesh::next(h);
      const uint32_t a = mesh.from(link), b = mesh.to(link);
      if (a == to || b == to) {
        reached = true;
        break;
      }
      const double sa = side(a), sb = side(b);
      if ((sa > 0 && sb > 0) || (sa < 0 && sb < 0) || (sa == 0 && sb == 0)) continue;
      const double t = sa / (sa - sb);
      const Vec2 x = uv[a] + t * (uv[b] - uv[a]);
      const double x_along = along(x);
      if (x_along <= cur_along + 1e-14) continue;  // behind: where the walk came from
      if (x_along > best_along) {
        best_along = x_along;
        best_link = link;
        best_t = t;
      }
    }
    if (!any_face) return fail("vertex " + std::to_string(cur) + " has no face in the set");
    uint32_t next_vertex;
    if (reached) {
      next_vertex = to;
    } else {
      if (best_link == kNone) {
        std::string detail;
        if (std::getenv("SEMIWAVE_DEBUG_WALK") != nullptr) {
          for (uint32_t h : around) {
            const uint32_t link = CutMesh::next(h);
            detail += " [f" + std::to_string(h / 3) + (faces.contains(mesh, h / 3) ? "" : "x") +
                      " " + std::to_string(mesh.from(link)) + ":" +
                      std::to_string(side(mesh.from(link))) + "," +
                      std::to_string(along(uv[mesh.from(link)]) - cur_along) + " " +
                      std::to_string(mesh.to(link)) + ":" + std::to_string(side(mesh.to(link))) +
                      "," + std::to_string(along(uv[mesh.to(link)]) - cur_along) + "]";
          }
          detail += " cur side " + std::to_string(side(cur));
        }
        return fail("lost at vertex " + std::to_string(cur) + detail);
      }
      if (locked.size() < mesh.vertex_count()) locked.resize(mesh.vertex_count(), 0);
      const uint32_t a = mesh.from(best_link), b = mesh.to(best_link);
      const double snap = options.snap;
      if (best_t < snap && !locked[a]) {
        next_vertex = a;
      } else if (best_t > 1 - snap && !locked[b]) {
        next_vertex = b;
      } else {
        const uint32_t tw = mesh.twin[best_link];
        if (tw == kNone || !faces.contains(mesh, tw / 3)) {
          return fail("would leave the face set at edge " + std::to_string(a) + "-" +
                      std::to_string(b));
        }
        const uint32_t c = mesh.curve[best_link];
        if (c != kNone && c != options.crossable_curve) {
          return fail("would cross curve " + std::to_string(c));
        }
        // Near a locked end: split where the line really crosses (a thin triangle, but the path
        // stays on the line, which keeps the following steps consistent).
        const double t = std::min(std::max(best_t, 1e-7), 1 - 1e-7);
        next_vertex = split_edge(mesh, best_link, t, &uv);
        locked.resize(mesh.vertex_count(), 0);
      }
    }
    if (std::find(path.begin(), path.end(), next_vertex) != path.end()) {
      return fail("walk revisits vertex " + std::to_string(next_vertex));
    }
    path.push_back(next_vertex);
    cur = next_vertex;
  }
  if (locked.size() < mesh.vertex_count()) locked.resize(mesh.vertex_count(), 0);
  for (uint32_t v : path) locked[v] = 1;
  if (path_out != nullptr) *path_out = std::move(path);
  return Status::ok();
}

}  // namespace semiwave::base_domain
