// repair_mesh: drop, weld, deduplicate, glue into sheets, orient, split vertices per fan,
// compact, separate boundary loops; every step counted in RepairReport.
#include "codec/encoder/mesh/mesh_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "codec/common/union_find.h"
#include "codec/encoder/mesh/edge_key_sort.h"
#include "codec/encoder/mesh/mesh_report.h"
#include "codec/encoder/mesh/separate_boundary_loops.h"

namespace semiwave {
namespace {

constexpr uint32_t kNone = 0xffffffffu;

bool repeats_vertex(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

uint64_t edge_key(uint32_t a, uint32_t b) {
  return (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

// 1. Faces with valid indices and a non-zero area, judged against the diagonal of the
// vertices the kept faces use (the output's bounding box), to a fixed point: dropping faces
// can shrink that box.
std::vector<Triangle> drop_degenerate(const TriMesh& in, RepairReport& r) {
  const size_t n = in.vertex_count();
  std::vector<Triangle> faces;
  faces.reserve(in.face_count());
  for (const Triangle& t : in.triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) {
      ++r.invalid_faces_dropped;
    } else {
      faces.push_back(t);
    }
  }
  bool first = true;
  BoundingBox previous;
  for (;;) {
    BoundingBox box;
    bool any = false;
    for (const Triangle& t : faces) {
      for (uint32_t v : t) {
        const Vec3& p = in.positions[v];
        if (!any) box.min = box.max = p;
        any = true;
        for (int i = 0; i < 3; ++i) {
          box.min[i] = std::min(box.min[i], p[i]);
          box.max[i] = std::max(box.max[i], p[i]);
        }
      }
    }
    if (!first && box.min == previous.min && box.max == previous.max) break;
    first = false;
    previous = box;
    const double diagonal = box.diagonal();
    const double area_floor = kDegenerateRelativeArea * diagonal * diagonal;
    const size_t before = faces.size();
    faces.erase(std::remove_if(faces.begin(), faces.end(),
                               [&](const Triangle& t) {
                                 return repeats_vertex(t) ||
                                        2.0 * triangle_area(in, t) <= area_floor;
                               }),
                faces.end());
    r.degenerate_faces_dropped += before - faces.size();
    if (faces.size() == before || faces.empty()) break;
  }
  return faces;
}

// Keeps the first face of every vertex set (either orientation); `dropped` counts the rest.
std::vector<Triangle> drop_duplicate_faces(const std::vector<Triangle>& faces, size_t* dropped) {
  struct Key {
    std::array<uint32_t, 3> sorted;
    uint32_t face;
  };
  std::vector<Key> keys(faces.size());
  for (uint32_t f = 0; f < faces.size(); ++f) {
    keys[f].sorted = faces[f];
    std::sort(keys[f].sorted.begin(), keys[f].sorted.end());
    keys[f].face = f;
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return a.sorted != b.sorted ? a.sorted < b.sorted : a.face < b.face;
  });
  std::vector<char> keep(faces.size(), 1);
  size_t count = 0;
  for (size_t i = 1; i < keys.size(); ++i) {
    if (keys[i].sorted == keys[i - 1].sorted) {
      keep[keys[i].face] = 0;
      ++count;
    }
  }
  if (dropped) *dropped = count;
  if (count == 0) return faces;
  std::vector<Triangle> out;
  out.reserve(faces.size() - count);
  for (uint32_t f = 0; f < faces.size(); ++f) {
    if (keep[f]) out.push_back(faces[f]);
  }
  return out;
}

// 2. Maps every referenced vertex to the first referenced vertex at exactly its position,
// except groups whose welded vertex would have more than one fan (read_mesh's rule).
void weld(const std::vector<Vec3>& positions, std::vector<Triangle>& faces, RepairReport& r) {
  const size_t n = positions.size();
  std::vector<uint32_t> rep(n);
  for (uint32_t v = 0; v < n; ++v) rep[v] = v;
  std::vector<char> referenced(n, 0);
  for (const Triangle& t : faces) {
    for (uint32_t v : t) referenced[v] = 1;
  }
  std::vector<uint32_t> order;
  for (uint32_t v = 0; v < n; ++v) {
    if (referenced[v]) order.push_back(v);
  }
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    const Vec3 &p = positions[a], &q = positions[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    if (p.z != q.z) return p.z < q.z;
    return a < b;
  });
  bool any = false;
  for (size_t i = 1; i < order.size(); ++i) {
    if (positions[order[i]] == positions[order[i - 1]]) {
      rep[order[i]] = rep[order[i - 1]];
      any = true;
    }
  }
  if (!any) return;
  const auto apply = [&](std::vector<Triangle> tris) {
    for (Triangle& t : tris) {
      for (uint32_t& v : t) v = rep[v];
    }
    return tris;
  };
  const std::vector<uint32_t> fans =
      count_vertex_fans(n, drop_duplicate_faces(apply(faces), nullptr));
  std::vector<uint32_t> group_size(n, 0);
  for (uint32_t v = 0; v < n; ++v) group_size[rep[v]] += referenced[v];
  for (uint32_t v = 0; v < n; ++v) {
    const uint32_t g = rep[v];
    if (referenced[v] && group_size[g] > 1 && fans[g] > 1) {
      r.duplicate_vertices_kept += g != v;
      rep[v] = v;
    }
  }
  faces = apply(faces);
  for (uint32_t v = 0; v < n; ++v) r.duplicate_vertices_welded += rep[v] != v;
}

// 4. Glues faces into sheets, orients them, and gives every vertex one copy per fan.
struct Sheets {
  std::vector<Triangle> triangles;
  std::vector<uint32_t> copy_source;  // original vertex of each copy n, n + 1, ...
};

Sheets split_into_sheets(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces,
                         RepairReport& r) {
  const size_t n = positions.size();
  const auto face_count = static_cast<uint32_t>(faces.size());
  const auto vertex_at = [&](uint32_t corner) { return faces[corner / 3][corner % 3]; };
  // Halfedge h = 3f + k runs from corner h to corner next(h).
  const auto next = [](uint32_t h) { return h - h % 3 + (h % 3 + 1) % 3; };
  const auto forward = [&](uint32_t h) { return vertex_at(h) < vertex_at(next(h)); };

  struct Use {
    uint64_t key;
    uint32_t half;
  };
  std::vector<Use> uses;
  uses.reserve(3 * faces.size());
  for (uint32_t h = 0; h < 3 * face_count; ++h) {
    uses.push_back({edge_key(vertex_at(h), vertex_at(next(h))), h});
  }
  // By (key, half): the uses are made in halfedge order, so a stable sort by key.
  mesh_internal::stable_sort_by_edge_key(&uses, n);
  std::vector<uint32_t> mate(3 * faces.size(), kNone);
  std::vector<std::pair<uint32_t, uint32_t>> shared_runs;  // [begin, end) of edges with 2+ faces
  std::vector<uint32_t> runs_forward, runs_backward;
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i >= 2) shared_runs.emplace_back(static_cast<uint32_t>(i), static_cast<uint32_t>(j));
    if (j - i == 2) {
      mate[uses[i].half] = uses[i + 1].half;
      mate[uses[i + 1].half] = uses[i].half;
    } else if (j - i > 2) {
      ++r.non_manifold_edges_split;
      runs_forward.clear();
      runs_backward.clear();
      for (size_t u = i; u < j; ++u) {
        if (forward(uses[u].half)) {
          runs_forward.push_back(uses[u].half);
        } else {
          runs_backward.push_back(uses[u].half);
        }
      }
      const size_t pairs = std::min(runs_forward.size(), runs_backward.size());
      for (size_t p = 0; p < pairs; ++p) {
        mate[runs_forward[p]] = runs_backward[p];
        mate[runs_backward[p]] = runs_forward[p];
      }
    }
    i = j;
  }

  // Orientation: breadth-first from each component's first face; a glued edge the flips
  // cannot make consistent is cut (its faces' winding around it is a Moebius twist).
  std::vector<uint8_t> flip(faces.size(), 0);
  std::vector<uint32_t> component(faces.size(), kNone);
  std::vector<uint32_t> members;
  uint32_t components = 0;
  for (uint32_t f0 = 0; f0 < face_count; ++f0) {
    if (component[f0] != kNone) continue;
    const uint32_t c = components++;
    members.clear();
    members.push_back(f0);
    component[f0] = c;
    for (size_t q = 0; q < members.size(); ++q) {
      const uint32_t f = members[q];
      for (uint32_t h = 3 * f; h < 3 * f + 3; ++h) {
        const uint32_t m = mate[h];
        if (m == kNone) continue;
        const uint32_t g = m / 3;
        // Consistent: the two faces run the edge in opposite directions after flipping.
        const uint8_t wanted = static_cast<uint8_t>(flip[f] ^ 1u ^ forward(h) ^ forward(m));
        if (component[g] == kNone) {
          component[g] = c;
          flip[g] = wanted;
          members.push_back(g);
        } else if (flip[g] != wanted) {
          mate[h] = mate[m] = kNone;
          ++r.non_orientable_edges_cut;
        }
      }
    }
    bool closed = true;
    size_t flipped = 0;
    for (uint32_t f : members) {
      closed =
          closed && mate[3 * f] != kNone && mate[3 * f + 1] != kNone && mate[3 * f + 2] != kNone;
      flipped += flip[f];
    }
    bool invert = 2 * flipped > members.size();
    if (closed) {
      const Vec3 origin = positions[faces[f0][0]];
      double volume = 0.0;
      for (uint32_t f : members) {
        const Triangle& t = faces[f];
        const double v = dot(positions[t[0]] - origin,
                             cross(positions[t[1]] - origin, positions[t[2]] - origin));
        volume += flip[f] ? -v : v;
      }
      if (volume != 0.0) invert = volume < 0.0;
    }
    if (invert) {
      flipped = members.size() - flipped;
      for (uint32_t f : members) flip[f] ^= 1u;
    }
    r.faces_flipped += flipped;
    r.components_reoriented += flipped > 0;
  }

  // Fans: corners linked across glued edges; one vertex per fan. Where two sheets of one edge
  // still share both end vertices (their fans meet elsewhere), a sheet's other glued edges at
  // the lower end are cut, so that its fan there separates, until no edge has two sheets.
  const auto corner_of = [&](uint32_t f, uint32_t v) {
    return 3 * f + (faces[f][0] == v ? 0u : (faces[f][1] == v ? 1u : 2u));
  };
  std::vector<uint32_t> corner_vertex(3 * faces.size());
  Sheets out;
  struct Side {
    uint64_t ends;   // corner vertices at the lower and the higher original end
    uint32_t sheet;  // lowest halfedge of its glued pair
    uint32_t half;
  };
  std::vector<Side> sides;
  for (;;) {
    UnionFind fans(3 * faces.size());
    for (uint32_t h = 0; h < 3 * face_count; ++h) {
      const uint32_t m = mate[h];
      if (m == kNone || m < h) continue;
      const uint32_t a = vertex_at(h), b = vertex_at(next(h));
      fans.unite(h, corner_of(m / 3, a));
      fans.unite(next(h), corner_of(m / 3, b));
    }
    std::vector<uint32_t> vertex_of_root(3 * faces.size(), kNone);
    std::vector<char> claimed(n, 0);
    out.copy_source.clear();
    for (uint32_t c = 0; c < 3 * face_count; ++c) {
      const uint32_t root = fans.find(c);
      if (vertex_of_root[root] == kNone) {
        const uint32_t v = vertex_at(c);
        if (!claimed[v]) {
          claimed[v] = 1;
          vertex_of_root[root] = v;
        } else {
          vertex_of_root[root] = static_cast<uint32_t>(n + out.copy_source.size());
          out.copy_source.push_back(v);
        }
      }
      corner_vertex[c] = vertex_of_root[root];
    }
    bool cut = false;
    for (const auto& [begin, end] : shared_runs) {
      sides.clear();
      for (uint32_t u = begin; u < end; ++u) {
        const uint32_t h = uses[u].half;
        const bool fwd = forward(h);
        const uint32_t lo = corner_vertex[fwd ? h : next(h)];
        const uint32_t hi = corner_vertex[fwd ? next(h) : h];
        sides.push_back({(static_cast<uint64_t>(lo) << 32) | hi,
                         mate[h] == kNone ? h : std::min(h, mate[h]), h});
      }
      std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) {
        return a.ends != b.ends ? a.ends < b.ends : a.sheet < b.sheet;
      });
      for (size_t i = 1; i < sides.size(); ++i) {
        if (sides[i].ends != sides[i - 1].ends || sides[i].sheet == sides[i - 1].sheet) continue;
        const uint32_t first_sheet = sides[i - 1].sheet;
        size_t k = i;
        while (k < sides.size() && sides[k].ends == sides[i].ends) {
          if (sides[k].sheet != first_sheet) {
            // Cut the face's other edge at the edge's lower end.
            const uint32_t h = sides[k].half;
            const uint32_t lower = std::min(vertex_at(h), vertex_at(next(h)));
            const uint32_t other = vertex_at(h) == lower ? h - h % 3 + (h % 3 + 2) % 3 : next(h);
            if (mate[other] != kNone) {
              mate[mate[other]] = kNone;
              mate[other] = kNone;
              cut = true;
            }
          }
          ++k;
        }
        i = k - 1;
      }
    }
    if (!cut) break;
  }
  std::vector<char> split(n, 0);
  for (uint32_t v : out.copy_source) split[v] = 1;
  for (char s : split) r.non_manifold_vertices_split += s != 0;
  r.vertices_added_by_splitting = out.copy_source.size();

  out.triangles.resize(faces.size());
  for (uint32_t f = 0; f < face_count; ++f) {
    Triangle& t = out.triangles[f];
    t = {corner_vertex[3 * f], corner_vertex[3 * f + 1], corner_vertex[3 * f + 2]};
    if (flip[f]) std::swap(t[1], t[2]);
  }
  return out;
}

}  // namespace

bool RepairReport::changed() const {
  return invalid_faces_dropped + degenerate_faces_dropped + duplicate_vertices_welded +
             duplicate_faces_dropped + unreferenced_vertices_dropped + non_manifold_edges_split +
             non_manifold_vertices_split + vertices_added_by_splitting + non_orientable_edges_cut +
             faces_flipped + boundary_joining_edges_split >
         0;
}

std::string repair_summary(const RepairReport& r) {
  if (!r.changed()) return "nothing to repair";
  std::string s;
  const auto add = [&](size_t count, const std::string& what) {
    if (count == 0) return;
    if (!s.empty()) s += ", ";
    s += std::to_string(count) + " " + what;
  };
  add(r.invalid_faces_dropped, "faces with invalid indices dropped");
  add(r.degenerate_faces_dropped, "degenerate faces dropped");
  add(r.duplicate_vertices_welded, "duplicate vertices welded");
  add(r.duplicate_faces_dropped, "duplicate faces dropped");
  add(r.unreferenced_vertices_dropped, "unreferenced vertices dropped");
  add(r.non_manifold_edges_split, "non-manifold edges split");
  add(r.non_manifold_vertices_split,
      "vertices split (+" + std::to_string(r.vertices_added_by_splitting) + " copies)");
  add(r.non_orientable_edges_cut, "edges cut to orient a non-orientable surface");
  if (r.faces_flipped > 0) {
    add(r.faces_flipped, "faces flipped in " + std::to_string(r.components_reoriented) +
                             (r.components_reoriented == 1 ? " component" : " components"));
  }
  add(r.boundary_joining_edges_split, "edges joining two boundary loops split");
  return s;
}

Result<TriMesh> repair_mesh(const TriMesh& in, RepairReport* report) {
  RepairReport local;
  RepairReport& r = report != nullptr ? *report : local;
  r = RepairReport{};
  r.input_vertices = in.vertex_count();
  r.input_faces = in.face_count();
  for (size_t v = 0; v < in.vertex_count(); ++v) {
    const Vec3& p = in.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      return Status(StatusCode::kInvalidArgument,
                    "repair_mesh needs finite positions: vertex " + std::to_string(v) + " is not");
    }
  }
  if (in.vertex_count() > std::numeric_limits<uint32_t>::max() / 2 ||
      in.face_count() > std::numeric_limits<uint32_t>::max() / 3) {
    return Status(StatusCode::kLimitExceeded, "repair_mesh: mesh too large for 32-bit indices");
  }
  if (in.triangles.empty()) {
    return Status(StatusCode::kInvalidMesh, "the codec needs a non-empty mesh: it has no faces");
  }

  // 1. Out-of-range and degenerate faces.
  std::vector<Triangle> faces = drop_degenerate(in, r);
  if (faces.empty()) {
    return Status(StatusCode::kInvalidMesh,
                  "nothing left to encode: all " + std::to_string(in.face_count()) + " faces are " +
                      (r.invalid_faces_dropped == in.face_count() ? "out of range"
                       : r.invalid_faces_dropped == 0             ? "degenerate (zero area)"
                                                                  : "degenerate or out of range"));
  }
  // 2. Welding, 3. duplicate faces.
  weld(in.positions, faces, r);
  faces = drop_duplicate_faces(faces, &r.duplicate_faces_dropped);
  // 4. Sheets, orientation, one vertex per fan.
  Sheets sheets = split_into_sheets(in.positions, faces, r);

  // 5. Compaction: referenced input vertices in their order, then the copies.
  const size_t n = in.vertex_count();
  std::vector<uint32_t> new_index(n + sheets.copy_source.size(), kNone);
  for (const Triangle& t : sheets.triangles) {
    for (uint32_t v : t) new_index[v] = 0;
  }
  TriMesh out;
  out.positions.reserve(n + sheets.copy_source.size());
  for (size_t v = 0; v < new_index.size(); ++v) {
    if (new_index[v] == kNone) continue;
    new_index[v] = static_cast<uint32_t>(out.positions.size());
    out.positions.push_back(in.positions[v < n ? v : sheets.copy_source[v - n]]);
  }
  size_t kept_originals = 0;
  for (size_t v = 0; v < n; ++v) kept_originals += new_index[v] != kNone;
  r.unreferenced_vertices_dropped = n - r.duplicate_vertices_welded - kept_originals;
  out.triangles = std::move(sheets.triangles);
  for (Triangle& t : out.triangles) {
    for (uint32_t& v : t) v = new_index[v];
  }

  // 6. Boundary loops joined by an interior edge.
  Result<TriMesh> separated = separate_boundary_loops(out, &r.boundary_joining_edges_split);
  if (!separated.is_ok()) {
    return Status(
        StatusCode::kInternal,
        "repair_mesh left a mesh separate_boundary_loops refuses: " + separated.status().message());
  }
  out = std::move(separated).value();
  r.output_vertices = out.vertex_count();
  r.output_faces = out.face_count();
  const Status valid = validate_for_codec(compute_mesh_report(out));
  if (!valid.is_ok()) {
    return Status(StatusCode::kInternal,
                  "repair_mesh left a mesh the codec refuses: " + valid.message());
  }
  return out;
}

Result<TriMesh> read_mesh_for_codec(const std::string& path, MeshReadReport* read_report,
                                    RepairReport* repair_report) {
  Result<TriMesh> read = read_mesh(path, read_report);
  if (!read.is_ok()) return read.status();
  Result<TriMesh> repaired = repair_mesh(read.value(), repair_report);
  if (!repaired.is_ok()) {
    return Status(repaired.status().code(), "'" + path + "': " + repaired.status().message());
  }
  return repaired;
}

}  // namespace semiwave
