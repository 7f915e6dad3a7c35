#include "codec/encoder/base_domain/component_domains.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

#include "codec/common/halfedge.h"
#include "codec/common/union_find.h"

namespace semiwave {
namespace {

constexpr uint32_t kUnset = 0xffffffffu;
// The tiling's automatic size (voronoi_tiling.h): min(250, input faces / 40).
constexpr size_t kAutomaticMaxBaseFaces = 250;
constexpr size_t kAutomaticFacesPerBaseFace = 40;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One connected component of the input, with its own vertex numbering.
struct Component {
  TriMesh mesh;
  std::vector<uint32_t> input_vertex;  // per local vertex (ascending input order)
  double area = 0;
};

// Components linked through shared vertices (the input is manifold, so these are also the
// edge-connected ones), ordered by their first face.
std::vector<Component> split_components(const TriMesh& input) {
  UnionFind sets(input.vertex_count());
  for (const Triangle& t : input.triangles) {
    sets.unite(t[0], t[1]);
    sets.unite(t[0], t[2]);
  }
  auto find = [&](uint32_t v) { return sets.find(v); };
  std::vector<uint32_t> component_of_root(input.vertex_count(), kUnset);
  std::vector<Component> components;
  std::vector<uint32_t> face_component(input.face_count());
  for (size_t f = 0; f < input.face_count(); ++f) {
    uint32_t& c = component_of_root[find(input.triangles[f][0])];
    if (c == kUnset) {
      c = static_cast<uint32_t>(components.size());
      components.emplace_back();
    }
    face_component[f] = c;
  }
  std::vector<uint32_t> local(input.vertex_count(), kUnset);
  for (uint32_t v = 0; v < input.vertex_count(); ++v) {
    if (component_of_root[find(v)] == kUnset) continue;  // unreferenced
    Component& c = components[component_of_root[find(v)]];
    local[v] = static_cast<uint32_t>(c.input_vertex.size());
    c.input_vertex.push_back(v);
    c.mesh.positions.push_back(input.positions[v]);
  }
  for (size_t f = 0; f < input.face_count(); ++f) {
    const Triangle& t = input.triangles[f];
    Component& c = components[face_component[f]];
    c.mesh.triangles.push_back({local[t[0]], local[t[1]], local[t[2]]});
    c.area += triangle_area(input, t);
  }
  return components;
}

bool is_tiling_failure(const Status& s) {
  // What the tiling reports for a component it cannot tile: too small, no interior vertex,
  // boundary loops joined by an edge (kInvalidMesh), no valid tiling within its bounded repair
  // (kLimitExceeded). kInternal is a broken invariant and is never answered by a fallback.
  return s.code() == StatusCode::kInvalidMesh || s.code() == StatusCode::kLimitExceeded;
}

// Appends `part`, the domain of a component whose local vertex l is input vertex
// input_vertex[l] (l < input_vertex.size(); higher local vertices are refinement midpoints).
void append_domain(const BaseDomain& part, const std::vector<uint32_t>& input_vertex,
                   BaseDomain* whole) {
  const auto vertex_offset = static_cast<uint32_t>(whole->base.positions.size());
  const auto face_offset = static_cast<uint32_t>(whole->base.triangles.size());
  whole->base.positions.insert(whole->base.positions.end(), part.base.positions.begin(),
                               part.base.positions.end());
  for (const Triangle& t : part.base.triangles) {
    whole->base.triangles.push_back(
        {t[0] + vertex_offset, t[1] + vertex_offset, t[2] + vertex_offset});
  }
  for (uint32_t s : part.site_vertex) {
    whole->site_vertex.push_back(s < input_vertex.size() ? input_vertex[s] : kNoInputVertex);
  }
  whole->charts.insert(whole->charts.end(), part.charts.begin(), part.charts.end());
  for (size_t l = 0; l < input_vertex.size(); ++l) {
    DomainPoint p = part.vertex_map[l];
    p.face += face_offset;
    whole->vertex_map[input_vertex[l]] = p;
    const uint32_t tile = l < part.vertex_tile.size() ? part.vertex_tile[l] : kUnset;
    whole->vertex_tile[input_vertex[l]] = tile == kUnset ? kUnset : tile + vertex_offset;
  }
  whole->seconds.tiling += part.seconds.tiling;
  whole->seconds.curves += part.seconds.curves;
  whole->seconds.straightening += part.seconds.straightening;
  whole->seconds.parameterization += part.seconds.parameterization;
  whole->stats.cut_vertices += part.stats.cut_vertices;
  whole->stats.moved_sites += part.stats.moved_sites;
  whole->stats.straightened_edges += part.stats.straightened_edges;
  whole->stats.straightening_skipped += part.stats.straightening_skipped;
  whole->stats.param_fallbacks += part.stats.param_fallbacks;
  whole->stats.fidelity_rounds = std::max(whole->stats.fidelity_rounds, part.stats.fidelity_rounds);
  whole->stats.fidelity_sites += part.stats.fidelity_sites;
}

// The first path of component_domains.h that succeeds for one component. `as_is_failure`: the
// tiling of this very mesh already failed with that message (a one-component input), so it is
// not tried again.
Result<BaseDomain> build_component(const Component& c, const BaseDomainOptions& options,
                                   const DomainFallbackOptions& fallback,
                                   const std::string& as_is_failure, ComponentDomain* report) {
  report->input_faces = c.mesh.face_count();
  report->input_vertices = c.mesh.vertex_count();
  report->path = DomainPath::kIdentity;
  if (c.mesh.face_count() < fallback.small_component_faces) {
    report->fallback_reason =
        "fewer than " + std::to_string(fallback.small_component_faces) + " faces";
    return identity_base_domain(c.mesh);
  }
  TriMesh mesh = c.mesh;
  for (int refinements = 0;; ++refinements) {
    Status failure = Status(StatusCode::kInvalidMesh, as_is_failure);
    if (refinements > 0 || as_is_failure.empty()) {
      Result<BaseDomain> tiled = build_base_domain(mesh, options);
      if (tiled.is_ok()) {
        report->path = refinements == 0 ? DomainPath::kVoronoi : DomainPath::kVoronoiRefined;
        report->refinements = refinements;
        return tiled;
      }
      if (!is_tiling_failure(tiled.status())) return tiled.status();
      failure = tiled.status();
    }
    if (!report->fallback_reason.empty()) report->fallback_reason += "; ";
    report->fallback_reason += (refinements == 0 ? std::string("as it is: ")
                                                 : "split " + std::to_string(refinements) + "x: ") +
                               failure.message();
    if (refinements >= fallback.max_refinements ||
        c.mesh.face_count() < fallback.coarse_component_faces) {
      break;
    }
    mesh = split_at_midpoints(mesh);
  }
  return identity_base_domain(c.mesh);
}

}  // namespace

const char* domain_path_name(DomainPath path) {
  switch (path) {
    case DomainPath::kVoronoi:
      return "voronoi";
    case DomainPath::kVoronoiRefined:
      return "voronoi-refined";
    case DomainPath::kIdentity:
      return "identity";
  }
  return "unknown";
}

TriMesh split_at_midpoints(const TriMesh& mesh) {
  TriMesh out;
  out.positions = mesh.positions;
  out.triangles.reserve(4 * mesh.face_count());
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint;
  auto mid = [&](uint32_t a, uint32_t b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto [it, inserted] = midpoint.emplace(key, static_cast<uint32_t>(out.positions.size()));
    if (inserted) out.positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[b]));
    return it->second;
  };
  for (const Triangle& t : mesh.triangles) {
    const uint32_t ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

BaseDomain identity_base_domain(const TriMesh& mesh) {
  BaseDomain d;
  d.base = mesh;
  d.site_vertex.resize(mesh.vertex_count());
  std::iota(d.site_vertex.begin(), d.site_vertex.end(), 0u);
  d.vertex_tile = d.site_vertex;
  const Vec2 corner[3] = {{0, 0}, {1, 0}, {0, 1}};
  d.vertex_map.assign(mesh.vertex_count(), DomainPoint{kUnset, 0.0, 0.0});
  d.charts.resize(mesh.face_count());
  for (uint32_t f = 0; f < mesh.face_count(); ++f) {
    const Triangle& t = mesh.triangles[f];
    Chart& chart = d.charts[f];
    chart.uv = {corner[0], corner[1], corner[2]};
    chart.xyz = {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
    chart.triangles = {{0, 1, 2}};
    for (int k = 0; k < 3; ++k) {
      if (d.vertex_map[t[k]].face == kUnset) d.vertex_map[t[k]] = {f, corner[k].x, corner[k].y};
    }
  }
  for (DomainPoint& p : d.vertex_map) {
    if (p.face == kUnset) p = DomainPoint{0, 0.0, 0.0};
  }
  return d;
}

Result<BaseDomain> build_base_domain_for_any_mesh(const TriMesh& input,
                                                  const BaseDomainOptions& options,
                                                  const DomainFallbackOptions& fallback) {
  // Non-manifold input is the caller's to repair (repair_mesh), not a tiling failure.
  Result<HalfedgeConnectivity> adjacency = validate_base_domain_input(input);
  if (!adjacency.is_ok()) return adjacency.status();
  std::vector<Component> components = split_components(input);
  // A mesh of small components only is its own base mesh; the tiling refuses components under
  // 8 faces outright (voronoi_tiling.h).
  const bool all_small = std::all_of(components.begin(), components.end(), [&](const Component& c) {
    return c.mesh.face_count() < fallback.small_component_faces;
  });
  const bool any_untileable =
      std::any_of(components.begin(), components.end(),
                  [](const Component& c) { return c.mesh.face_count() < 8; });
  std::string whole_failure;
  if (!all_small && !any_untileable) {
    // The seed's method on the whole mesh first: what every mesh that tiles gets.
    Result<BaseDomain> whole = build_base_domain(input, options);
    if (whole.is_ok()) {
      BaseDomain& d = whole.value();
      std::vector<uint32_t> component_of_vertex(input.vertex_count(), kUnset);
      for (uint32_t c = 0; c < components.size(); ++c) {
        for (uint32_t v : components[c].input_vertex) component_of_vertex[v] = c;
      }
      d.components.resize(components.size());
      for (uint32_t c = 0; c < components.size(); ++c) {
        d.components[c].input_faces = components[c].mesh.face_count();
        d.components[c].input_vertices = components[c].mesh.vertex_count();
      }
      for (uint32_t s : d.site_vertex) ++d.components[component_of_vertex[s]].base_vertices;
      for (const Triangle& t : d.base.triangles) {
        ++d.components[component_of_vertex[d.site_vertex[t[0]]]].base_faces;
      }
      return whole;
    }
    if (!is_tiling_failure(whole.status())) return whole.status();
    whole_failure = whole.status().message();
  }

  // One component at a time, each with its share (by area) of the whole mesh's target.
  double total_area = 0;
  for (const Component& c : components) total_area += c.area;
  const int requested =
      options.target_base_faces > 0 ? options.target_base_faces : options.tiling.target_base_faces;
  const double target =
      requested > 0 ? requested
                    : static_cast<double>(std::min(
                          kAutomaticMaxBaseFaces, input.face_count() / kAutomaticFacesPerBaseFace));
  BaseDomain out;
  out.vertex_map.assign(input.vertex_count(), DomainPoint{0, 0.0, 0.0});
  out.vertex_tile.assign(input.vertex_count(), kUnset);
  for (const Component& c : components) {
    BaseDomainOptions component_options = options;
    const double share = total_area > 0 ? c.area / total_area : 1.0 / components.size();
    component_options.target_base_faces =
        std::max(1, static_cast<int>(std::lround(target * share)));
    ComponentDomain report;
    const auto start = std::chrono::steady_clock::now();
    const std::string& as_is = components.size() == 1 ? whole_failure : std::string();
    Result<BaseDomain> part = build_component(c, component_options, fallback, as_is, &report);
    if (!part.is_ok()) return part.status();
    if (report.path == DomainPath::kIdentity) out.seconds.tiling += seconds_since(start);
    report.base_vertices = part.value().base.vertex_count();
    report.base_faces = part.value().base.face_count();
    append_domain(part.value(), c.input_vertex, &out);
    out.components.push_back(std::move(report));
  }
  return out;
}

}  // namespace semiwave
