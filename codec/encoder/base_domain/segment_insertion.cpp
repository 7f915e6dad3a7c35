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

  // Unit directions of the fan's other segments (see SegmentOptions::fan), and whether the walk
  // may snap to v: strictly closer in angle to this segment than to each of them.
  const Vec2 own = inv_length * d;
  std::vector<Vec2> others;
  for (const Vec2& f : options.fan) {
    const double n = norm(f);
    if (n > 0) others.push_back((1 / n) * f);
  }
  auto in_own_cone = [&](uint32_t v) {
    const Vec2 p = uv[v] - origin;
    for (const Vec2& o : others) {
      if (!(dot(own - o, p) > 0)) return false;
    }
    return true;
  };

  std::vector<uint32_t> path{from};
  uint32_t cur = from;
  // Where the walk is on the line (as `along`): at cur, unless cur is a vertex it snapped to,
  // which lies beside the line; then where the line crossed the edge it snapped along. The walk
  // goes on from the next crossing beyond this point. (Not cur's own projection: when cur lies
  // beside the line, its star may end, in the line's direction, before that projection.)
  double line_along = 0;
  const size_t max_steps = 4 * mesh.face_count() + 64;
  for (size_t step = 0; cur != to; ++step) {
    if (step > max_steps) return fail("no arrival within the step bound");
    const std::vector<uint32_t> around = outgoing_halfedges(mesh, cur);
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
      if (x_along <= line_along + 1e-14) continue;  // behind: where the walk came from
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
                      std::to_string(along(uv[mesh.from(link)]) - line_along) + " " +
                      std::to_string(mesh.to(link)) + ":" + std::to_string(side(mesh.to(link))) +
                      "," + std::to_string(along(uv[mesh.to(link)]) - line_along) + "]";
          }
          detail += " cur side " + std::to_string(side(cur));
        }
        return fail("lost at vertex " + std::to_string(cur) + detail);
      }
      if (locked.size() < mesh.vertex_count()) locked.resize(mesh.vertex_count(), 0);
      const uint32_t a = mesh.from(best_link), b = mesh.to(best_link);
      const double snap = options.snap;
      if (best_t < snap && !locked[a] && in_own_cone(a)) {
        next_vertex = a;
      } else if (best_t > 1 - snap && !locked[b] && in_own_cone(b)) {
        next_vertex = b;
      } else {
        // The line through a locked end (to the precision of a split): it would touch that
        // vertex's curve or the sub-mesh boundary there. (A split this close would leave the
        // path beside the line, with the line running on through a vertex of the new star.)
        const double end = 1e-7;
        const uint32_t through = best_t < end && locked[a]       ? a
                                 : best_t > 1 - end && locked[b] ? b
                                                                 : kNone;
        if (through != kNone) {
          for (uint32_t h : outgoing_halfedges(mesh, through)) {
            const uint32_t c = mesh.curve[h];
            if (c != kNone && c != options.crossable_curve) {
              return fail("would cross curve " + std::to_string(c) + " at vertex " +
                          std::to_string(through));
            }
          }
          return fail("passes through locked vertex " + std::to_string(through));
        }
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
        const double t = std::min(std::max(best_t, end), 1 - end);
        next_vertex = split_edge(mesh, best_link, t, &uv);
        locked.resize(mesh.vertex_count(), 0);
      }
    }
    if (std::find(path.begin(), path.end(), next_vertex) != path.end()) {
      return fail("walk revisits vertex " + std::to_string(next_vertex));
    }
    path.push_back(next_vertex);
    cur = next_vertex;
    if (!reached) line_along = best_along;
  }
  if (locked.size() < mesh.vertex_count()) locked.resize(mesh.vertex_count(), 0);
  for (uint32_t v : path) locked[v] = 1;
  if (path_out != nullptr) *path_out = std::move(path);
  return Status::ok();
}

}  // namespace semiwave::base_domain
