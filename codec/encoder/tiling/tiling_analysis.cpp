#include "codec/encoder/tiling/tiling_analysis.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>

#include "codec/encoder/tiling/surface_topology.h"

namespace semiwave::tiling_internal {
namespace {

struct Run {
  uint32_t tile, begin, length;  // fan positions begin .. begin + length - 1 (mod fan size)
};

// Maximal runs of equal tiles around v's fan (a closed fan's first and last runs merged).
std::vector<Run> fan_runs(const MeshGraph& graph, const std::vector<uint32_t>& face_tile,
                          uint32_t v) {
  std::vector<Run> runs;
  const uint32_t n = graph.fan_size(v);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t t = face_tile[graph.fan_face(v, i)];
    if (!runs.empty() && runs.back().tile == t) {
      ++runs.back().length;
    } else {
      runs.push_back({t, i, 1});
    }
  }
  if (!graph.boundary_vertex[v] && runs.size() > 1 && runs.front().tile == runs.back().tile) {
    runs.front().begin = runs.back().begin;
    runs.front().length += runs.back().length;
    runs.pop_back();
  }
  return runs;
}

size_t distinct_tiles(const std::vector<Run>& runs) {
  std::vector<uint32_t> t;
  for (const Run& r : runs) t.push_back(r.tile);
  std::sort(t.begin(), t.end());
  return static_cast<size_t>(std::unique(t.begin(), t.end()) - t.begin());
}

std::vector<uint32_t> vertex_and_ring(const MeshGraph& graph, uint32_t v) {
  std::vector<uint32_t> out{v};
  out.insert(out.end(), graph.vertex_neighbors.begin() + graph.vertex_start[v],
             graph.vertex_neighbors.begin() + graph.vertex_start[v + 1]);
  return out;
}

struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

// Connected sets of edges (sharing vertices) of one chain group.
struct Chain {
  std::vector<uint32_t> vertices;
  std::vector<uint32_t> ends;  // vertices of degree 1
  double length = 0;
  bool branched = false;  // a vertex of degree > 2
};

std::vector<Chain> split_chains(const MeshGraph& graph, const std::vector<uint32_t>& edges) {
  const HalfedgeConnectivity& he = *graph.adjacency;
  std::map<uint32_t, uint32_t> local;
  auto index = [&](uint32_t v) {
    auto it = local.emplace(v, static_cast<uint32_t>(local.size())).first;
    return it->second;
  };
  std::vector<std::pair<uint32_t, uint32_t>> ends;
  for (uint32_t e : edges) {
    const uint32_t h = he.edge_halfedge(e);
    ends.push_back({index(he.from_vertex(h)), index(he.to_vertex(h))});
  }
  UnionFind uf(local.size());
  for (const auto& [a, b] : ends) uf.unite(a, b);
  std::vector<uint32_t> degree(local.size(), 0);
  for (const auto& [a, b] : ends) {
    ++degree[a];
    ++degree[b];
  }
  std::map<uint32_t, Chain> by_root;
  for (const auto& [v, i] : local) {
    Chain& c = by_root[uf.find(i)];
    c.vertices.push_back(v);
    if (degree[i] == 1) c.ends.push_back(v);
    if (degree[i] > 2) c.branched = true;
  }
  for (size_t k = 0; k < edges.size(); ++k) {
    const uint32_t h = he.edge_halfedge(edges[k]);
    by_root[uf.find(ends[k].first)].length +=
        distance(graph.mesh->positions[he.from_vertex(h)], graph.mesh->positions[he.to_vertex(h)]);
  }
  std::vector<Chain> chains;
  for (auto& [root, c] : by_root) chains.push_back(std::move(c));
  return chains;
}

// How far v is from allowed: tiles beyond the limit plus extra intervals of self-touching tiles.
int excess(const MeshGraph& graph, const std::vector<uint32_t>& face_tile, uint32_t v) {
  const std::vector<Run> runs = fan_runs(graph, face_tile, v);
  const size_t distinct = distinct_tiles(runs);
  const size_t limit = graph.boundary_vertex[v] ? 2 : 3;
  return static_cast<int>((distinct > limit ? distinct - limit : 0) + (runs.size() - distinct));
}

}  // namespace

int resolve_crowded_vertices(const MeshGraph& graph, FaceTiles* tiles) {
  int changed = 0;
  std::vector<uint32_t> seeds_left;
  for (uint32_t f = 0; f < graph.face_count(); ++f) {
    if (!tiles->seed[f]) continue;
    if (tiles->tile[f] >= seeds_left.size()) seeds_left.resize(tiles->tile[f] + 1, 0);
    ++seeds_left[tiles->tile[f]];
  }
  std::vector<uint32_t>& tile = tiles->tile;
  for (uint32_t v = 0; v < graph.vertex_count(); ++v) {
    if (!graph.vertex_used[v] || excess(graph, tile, v) == 0) continue;
    const std::vector<Run> runs = fan_runs(graph, tile, v);
    const uint32_t n = graph.fan_size(v);
    const bool closed = !graph.boundary_vertex[v];
    // Try handing each run to the tile of either neighbouring run; keep the move that lowers the
    // total excess over the vertices it touches the most (a run's tile must keep a seed face).
    int best_gain = 0;
    size_t best_run = runs.size();
    uint32_t best_into = kNone;
    for (size_t r = 0; r < runs.size(); ++r) {
      std::vector<uint32_t> faces;
      uint32_t seeds = 0;
      for (uint32_t i = 0; i < runs[r].length; ++i) {
        faces.push_back(graph.fan_face(v, (runs[r].begin + i) % n));
        seeds += tiles->seed[faces.back()];
      }
      if (seeds >= seeds_left[runs[r].tile]) continue;
      std::vector<uint32_t> touched;
      for (uint32_t f : faces) {
        touched.insert(touched.end(), graph.mesh->triangles[f].begin(),
                       graph.mesh->triangles[f].end());
      }
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      int before = 0;
      for (uint32_t u : touched) before += excess(graph, tile, u);
      for (int side = 0; side < 2; ++side) {
        if (!closed && ((side == 0 && r == 0) || (side == 1 && r + 1 == runs.size()))) continue;
        const uint32_t into = runs[(r + runs.size() + (side == 0 ? -1 : 1)) % runs.size()].tile;
        if (into == runs[r].tile) continue;
        for (uint32_t f : faces) tile[f] = into;
        int after = 0;
        for (uint32_t u : touched) after += excess(graph, tile, u);
        for (uint32_t f : faces) tile[f] = runs[r].tile;
        if (before - after > best_gain) {
          best_gain = before - after;
          best_run = r;
          best_into = into;
        }
      }
    }
    if (best_run == runs.size()) continue;
    for (uint32_t i = 0; i < runs[best_run].length; ++i) {
      const uint32_t f = graph.fan_face(v, (runs[best_run].begin + i) % n);
      if (tiles->seed[f]) {
        --seeds_left[runs[best_run].tile];
        tiles->seed[f] = 0;
      }
      tile[f] = best_into;
    }
    ++changed;
  }
  return changed;
}

TilingAnalysis analyze_tiling(const MeshGraph& graph, const std::vector<uint32_t>& sites,
                              const std::vector<uint32_t>& face_tile) {
  const HalfedgeConnectivity& he = *graph.adjacency;
  const TriMesh& mesh = *graph.mesh;
  const size_t nt = sites.size();
  const size_t nf = graph.face_count();
  TilingAnalysis out;
  auto violate = [&](std::string message, std::vector<uint32_t> candidates, bool on_boundary) {
    out.violations.push_back({std::move(message), std::move(candidates), on_boundary});
  };
  auto tile_vertices = [&](uint32_t t) {
    std::vector<uint32_t> vs;
    for (uint32_t f = 0; f < nf; ++f) {
      if (face_tile[f] == t)
        vs.insert(vs.end(), mesh.triangles[f].begin(), mesh.triangles[f].end());
    }
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    return vs;
  };
  const std::string T = "tile ";

  // Fans: crowded vertices, self-touching tiles, the Euler characteristic's V term, the dual.
  std::vector<int64_t> euler(nt, 0);
  for (uint32_t v = 0; v < graph.vertex_count(); ++v) {
    if (!graph.vertex_used[v]) continue;
    const std::vector<Run> runs = fan_runs(graph, face_tile, v);
    const size_t distinct = distinct_tiles(runs);
    std::vector<uint32_t> seen;
    for (const Run& r : runs) {
      if (std::find(seen.begin(), seen.end(), r.tile) != seen.end()) {
        violate(T + std::to_string(r.tile) + " touches itself at vertex " + std::to_string(v),
                vertex_and_ring(graph, v), false);
      } else {
        seen.push_back(r.tile);
        euler[r.tile] += 1;
      }
    }
    const size_t limit = graph.boundary_vertex[v] ? 2 : 3;
    if (distinct > limit) {
      violate(std::to_string(distinct) + " tiles meet at vertex " + std::to_string(v),
              vertex_and_ring(graph, v), graph.boundary_vertex[v]);
    }
    if (!graph.boundary_vertex[v] && runs.size() == 3 && distinct == 3) {
      out.base_triangles.push_back({runs[0].tile, runs[1].tile, runs[2].tile});
      out.corner_vertex.push_back(v);
    }
  }
  // Faces and edges: connectivity, Euler characteristic, chains between tiles, boundary chains.
  UnionFind faces(nf);
  std::vector<std::vector<uint32_t>> boundary_edges(nt);
  std::vector<std::pair<uint64_t, uint32_t>> pair_edges;
  for (uint32_t f = 0; f < nf; ++f) euler[face_tile[f]] += 1;
  for (uint32_t e = 0; e < he.edge_count(); ++e) {
    const uint32_t h = he.edge_halfedge(e);
    const uint32_t a = face_tile[HalfedgeConnectivity::face(h)];
    euler[a] -= 1;
    if (he.is_boundary_edge(e)) {
      boundary_edges[a].push_back(e);
      continue;
    }
    const uint32_t b = face_tile[HalfedgeConnectivity::face(he.twin(h))];
    if (a == b) {
      faces.unite(HalfedgeConnectivity::face(h), HalfedgeConnectivity::face(he.twin(h)));
    } else {
      euler[b] -= 1;
      pair_edges.push_back({(uint64_t{std::min(a, b)} << 32) | std::max(a, b), e});
    }
  }
  std::vector<uint32_t> tile_root(nt, kNone);
  std::vector<uint8_t> reported(nt, 0);
  for (uint32_t f = 0; f < nf; ++f) {
    const uint32_t t = face_tile[f];
    const uint32_t r = faces.find(f);
    if (tile_root[t] == kNone) {
      tile_root[t] = r;
    } else if (tile_root[t] != r && !reported[t]) {
      reported[t] = 1;
      violate(T + std::to_string(t) + " is not connected", tile_vertices(t), false);
    }
  }
  for (uint32_t t = 0; t < nt; ++t) {
    if (tile_root[t] == kNone) {
      violate(T + std::to_string(t) + " has no face", {sites[t]}, false);
    } else if (euler[t] != 1 && !reported[t]) {
      violate(T + std::to_string(t) + " has Euler characteristic " + std::to_string(euler[t]),
              tile_vertices(t), false);
    }
  }

  std::sort(pair_edges.begin(), pair_edges.end());
  std::vector<std::vector<uint32_t>> neighbours(nt);
  for (size_t i = 0; i < pair_edges.size();) {
    size_t j = i;
    std::vector<uint32_t> edges;
    while (j < pair_edges.size() && pair_edges[j].first == pair_edges[i].first) {
      edges.push_back(pair_edges[j++].second);
    }
    const auto a = static_cast<uint32_t>(pair_edges[i].first >> 32);
    const auto b = static_cast<uint32_t>(pair_edges[i].first & 0xffffffffu);
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
    const std::string pair = "tiles " + std::to_string(a) + " and " + std::to_string(b);
    std::vector<Chain> chains = split_chains(graph, edges);
    if (chains.size() > 1) {
      std::sort(chains.begin(), chains.end(),
                [](const Chain& x, const Chain& y) { return x.length > y.length; });
      std::vector<uint32_t> candidates;
      for (size_t c = 1; c < chains.size(); ++c) {
        candidates.insert(candidates.end(), chains[c].vertices.begin(), chains[c].vertices.end());
      }
      violate(pair + " share " + std::to_string(chains.size()) + " chains", candidates, false);
    }
    for (const Chain& c : chains) {
      if (c.branched || c.ends.size() != 2) {
        violate(pair + " share a closed or branched chain", c.vertices, false);
      } else if (graph.boundary_vertex[c.ends[0]] && graph.boundary_vertex[c.ends[1]]) {
        std::vector<uint32_t> candidates;
        for (uint32_t end : c.ends) {
          const std::vector<uint32_t> ring = vertex_and_ring(graph, end);
          for (uint32_t w : ring) {
            if (graph.boundary_vertex[w]) candidates.push_back(w);
          }
        }
        violate(pair + " share a chain with both ends on the boundary", candidates, true);
      }
    }
    i = j;
  }

  // Input boundaries.
  for (uint32_t t = 0; t < nt; ++t) {
    if (boundary_edges[t].empty()) {
      if (neighbours[t].size() < 3) {
        violate(T + std::to_string(t) + " has only " + std::to_string(neighbours[t].size()) +
                    " neighbouring tiles",
                tile_vertices(t), false);
      }
      continue;
    }
    std::vector<Chain> chains = split_chains(graph, boundary_edges[t]);
    const uint32_t site = sites[t];
    auto holds_site = [&](const Chain& c) {
      return std::find(c.vertices.begin(), c.vertices.end(), site) != c.vertices.end();
    };
    if (!graph.boundary_vertex[site] || std::none_of(chains.begin(), chains.end(), holds_site)) {
      std::vector<uint32_t> candidates;
      for (const Chain& c : chains)
        candidates.insert(candidates.end(), c.vertices.begin(), c.vertices.end());
      violate(T + std::to_string(t) + " touches an input boundary but its site is not on it",
              candidates, true);
    } else if (chains.size() > 1) {
      std::vector<uint32_t> candidates;
      for (const Chain& c : chains) {
        if (!holds_site(c))
          candidates.insert(candidates.end(), c.vertices.begin(), c.vertices.end());
      }
      violate(T + std::to_string(t) + " touches the input boundary in " +
                  std::to_string(chains.size()) + " chains",
              candidates, true);
    }
  }
  for (uint32_t l = 0; l < graph.loops.size(); ++l) {
    std::vector<uint32_t> tiles_on_loop;
    for (uint32_t v : graph.loops[l]) {
      tiles_on_loop.push_back(
          face_tile[graph.fan_face(v, 0)]);  // the face of v's outgoing boundary edge
    }
    std::sort(tiles_on_loop.begin(), tiles_on_loop.end());
    const auto count =
        std::unique(tiles_on_loop.begin(), tiles_on_loop.end()) - tiles_on_loop.begin();
    if (count < 3) {
      violate(
          "boundary loop " + std::to_string(l) + " meets only " + std::to_string(count) + " tiles",
          graph.loops[l], true);
    }
  }
  if (!out.violations.empty()) return out;

  // The dual: a valid oriented 2-manifold over the sites with the input's topology.
  std::vector<uint32_t> corners_of_tile_count(nt, 0);
  for (const Triangle& b : out.base_triangles) {
    for (uint32_t t : b) ++corners_of_tile_count[t];
  }
  for (uint32_t t = 0; t < nt; ++t) {
    if (corners_of_tile_count[t] == 0) {
      violate(T + std::to_string(t) + " has no Voronoi vertex", tile_vertices(t), false);
    }
  }
  if (!out.violations.empty()) return out;
  std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> directed;
  for (uint32_t i = 0; i < out.base_triangles.size(); ++i) {
    const Triangle& b = out.base_triangles[i];
    for (int k = 0; k < 3; ++k) directed[{b[k], b[(k + 1) % 3]}].push_back(i);
  }
  for (const auto& [edge, triangles] : directed) {
    if (triangles.size() > 1) {
      std::vector<uint32_t> candidates;
      for (uint32_t i : triangles) {
        const std::vector<uint32_t> ring = vertex_and_ring(graph, out.corner_vertex[i]);
        candidates.insert(candidates.end(), ring.begin(), ring.end());
      }
      violate("base edge (" + std::to_string(edge.first) + ", " + std::to_string(edge.second) +
                  ") is used " + std::to_string(triangles.size()) + " times",
              candidates, false);
    }
  }
  if (!out.violations.empty()) return out;
  Result<HalfedgeConnectivity> base = HalfedgeConnectivity::build(nt, out.base_triangles);
  if (!base.is_ok()) {
    std::vector<uint32_t> candidates;
    for (uint32_t v : out.corner_vertex) candidates.push_back(v);
    violate("the dual is not a manifold: " + base.status().message(), candidates, false);
    return out;
  }
  const SurfaceTopology topo = surface_topology(base.value(), out.base_triangles);
  // Base component of each input component (through the sites), then compare invariants.
  uint32_t base_components = 0;
  const std::vector<uint32_t> base_face_component = base.value().face_components(&base_components);
  std::vector<uint32_t> input_of_base(base_components, kNone);
  bool same_topology = base_components == graph.component_count;
  for (uint32_t i = 0; i < out.base_triangles.size() && same_topology; ++i) {
    const uint32_t input = graph.vertex_component[sites[out.base_triangles[i][0]]];
    uint32_t& mapped = input_of_base[base_face_component[i]];
    if (mapped != kNone && mapped != input) same_topology = false;
    mapped = input;
  }
  for (uint32_t c = 0; c < base_components && same_topology; ++c) {
    const uint32_t input = input_of_base[c];
    if (input == kNone || topo.component_euler[c] != graph.component_euler[input] ||
        topo.component_loops[c] != graph.component_loops[input]) {
      std::vector<uint32_t> candidates;
      for (uint32_t v = 0; v < graph.vertex_count(); ++v) {
        if (input != kNone && graph.vertex_component[v] == input) candidates.push_back(v);
      }
      violate("base component " + std::to_string(c) + " has Euler characteristic " +
                  std::to_string(topo.component_euler[c]) + " and " +
                  std::to_string(topo.component_loops[c]) + " boundary loops, unlike its input",
              candidates, false);
      return out;
    }
  }
  if (!same_topology) {
    violate("the dual has " + std::to_string(base_components) + " components for " +
                std::to_string(graph.component_count) + " input components",
            out.corner_vertex, false);
  }
  return out;
}

}  // namespace semiwave::tiling_internal
