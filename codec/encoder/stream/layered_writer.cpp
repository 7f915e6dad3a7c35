#include "codec/encoder/stream/layered_writer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "codec/decoder/region_ranges.h"
#include "codec/encoder/stream/region_boxes.h"
#include "format/bitplane_coding.h"
#include "format/container.h"
#include "format/range_coder.h"

namespace semiwave::stream {
namespace {

using format::plane_magnitude;

// The decoder's state before plane k: q's bits above k with its sign.
int32_t above(int32_t q, int k) {
  const auto m = static_cast<int32_t>(plane_magnitude(q) & ~((2u << k) - 1u));
  return q < 0 ? -m : m;
}

struct Unit {
  format::LayerUnit header;
  uint32_t group = 0;
  double gain = 0;   // estimated distortion decrease
  size_t bytes = 0;  // coded alone, header included
};

struct LevelData {
  const int32_t* q[3];
  double steps[3];
};

// Range-codes `units` as one chunk's coded bytes, as the decoder reads them: fresh models per
// unit, a continuation's the models the unit before it ended with. `models` (optional) holds
// those of the unit before the first, and receives the last unit's.
std::vector<uint8_t> code_units(const std::vector<format::LayerUnit>& units,
                                const std::vector<LevelData>& data, const SemiRegularLayout& layout,
                                const std::vector<uint32_t>& edge_starts,
                                format::PlaneContexts* models = nullptr) {
  format::RangeEncoder coder;
  format::PlaneContexts m = models ? *models : format::PlaneContexts{};
  std::vector<int32_t> state[3];
  for (const format::LayerUnit& u : units) {
    if (!u.continues) m = format::PlaneContexts{};
    const auto ranges = decoder::region_vertex_ranges(layout, edge_starts, u.level, u.first_face,
                                                      u.first_face + u.face_count);
    const LevelData& d = data[u.level];
    const uint32_t n = decoder::unit_vertex_count(layout, u.level);
    for (auto& s : state) s.assign(n, 0);
    for (const format::VertexRange& r : ranges) {
      for (int c = 0; c < 3; ++c) {
        for (uint32_t o = r.begin; o < r.end; ++o) state[c][o] = above(d.q[c][o], u.plane);
      }
    }
    int32_t* const a[3] = {state[0].data(), state[1].data(), state[2].data()};
    format::encode_plane(coder, m, d.q, a, ranges.data(), ranges.size(), u.plane);
  }
  if (models) *models = m;
  return coder.finish();
}

// Bits a static coder with the unit's own symbol frequencies per context would take (the
// empirical conditional entropy the adaptive coder approaches; model cost not included).
double unit_entropy_bits(const format::LayerUnit& u, const LevelData& d,
                         const SemiRegularLayout& layout,
                         const std::vector<uint32_t>& edge_starts) {
  const auto ranges = decoder::region_vertex_ranges(layout, edge_starts, u.level, u.first_face,
                                                    u.first_face + u.face_count);
  const uint32_t n = decoder::unit_vertex_count(layout, u.level);
  std::vector<int32_t> state[3];
  for (int c = 0; c < 3; ++c) {
    state[c].assign(n, 0);
    for (const format::VertexRange& r : ranges) {
      for (uint32_t o = r.begin; o < r.end; ++o) state[c][o] = above(d.q[c][o], u.plane);
    }
  }
  int32_t* const a[3] = {state[0].data(), state[1].data(), state[2].data()};
  std::map<const format::BitModel*, std::array<double, 2>> counts;
  format::PlaneContexts models;
  format::scan_plane(models, a, ranges.data(), ranges.size(), u.plane,
                     [&](format::BitModel& model, int kind, int c, uint32_t o) {
                       const int32_t v = d.q[c][o];
                       const int b = kind == 1
                                         ? (v < 0 ? 1 : 0)
                                         : static_cast<int>((plane_magnitude(v) >> u.plane) & 1u);
                       counts[&model][b] += 1;
                       return b;
                     });
  double bits = 0;
  for (const auto& [model, n01] : counts) {
    const double total = n01[0] + n01[1];
    for (double k : n01) {
      if (k > 0) bits -= k * std::log2(k / total);
    }
  }
  return bits;
}

// Part p of n of unit u: an equal share of its faces.
format::LayerUnit part_of(const format::LayerUnit& u, uint32_t p, uint32_t n) {
  format::LayerUnit part = u;
  const auto a = static_cast<uint32_t>(u.face_count * uint64_t{p} / n);
  const auto b = static_cast<uint32_t>(u.face_count * uint64_t{p + 1} / n);
  part.first_face = u.first_face + a;
  part.face_count = b - a;
  return part;
}

size_t unit_header_bytes(const format::LayerUnit& u) {
  format::ByteWriter w;
  format::write_layer_chunk_header(w, {u});
  return w.size() - 1;
}

// Chunk framing of `payload` as write_chunk lays it out, for the index's sizes.
size_t framed_size(const std::vector<uint8_t>& payload) {
  return payload.size() + format::kChunkOverhead;
}

// The preamble, HEAD and BASE every 2.0 stream starts with; their sizes into `st`.
format::ByteWriter write_head_and_base(const format::LayeredHeader& header,
                                       const std::vector<uint8_t>& draco_bytes,
                                       LayeredStatistics& st) {
  format::ByteWriter out;
  format::write_preamble(out, format::kLayeredMajorVersion);
  const std::vector<uint8_t> head = format::serialize_layered_header(header);
  format::write_chunk(out, format::kChunkHeader, head.data(), head.size());
  st.header_bytes = out.size();
  format::write_chunk(out, format::kChunkBaseMesh, draco_bytes.data(), draco_bytes.size());
  st.base_bytes = out.size() - st.header_bytes;
  return out;
}

// A region stream (spec/FORMAT-2.md 4.3): units in the greedy order, each group's pending
// units closing into a chunk of that group alone once they pass the group's share of the
// chunk size; then the index of the chunks kept under max_bytes, and the chunks.
Result<std::vector<uint8_t>> write_region_stream(
    const format::LayeredHeader& header, const std::vector<uint8_t>& draco_bytes,
    const SemiRegularLayout& layout, const std::vector<LevelData>& data,
    const std::vector<uint32_t>& edge_starts, const std::vector<Unit>& order,
    std::vector<format::RegionGroup> groups, double cap, const LayeredOptions& options,
    LayeredStatistics& st) {
  const size_t group_count = groups.size();
  format::RegionIndex index;
  index.groups = std::move(groups);
  std::vector<std::vector<uint8_t>> payloads;
  std::vector<std::vector<format::LayerUnit>> pending(group_count);
  std::vector<size_t> pending_bytes(group_count, 0);
  size_t closed = 0;
  auto flush = [&](uint32_t g) {
    if (pending[g].empty()) return;
    format::ByteWriter payload;
    format::write_layer_chunk_header(payload, pending[g]);
    const std::vector<uint8_t> coded = code_units(pending[g], data, layout, edge_starts);
    payload.raw(coded);
    st.coded_bytes += coded.size();
    payloads.push_back(std::move(payload.bytes()));
    index.chunks.push_back({static_cast<uint32_t>(framed_size(payloads.back())), g,
                            format::levels_of_units(pending[g])});
    closed += pending_bytes[g];
    pending[g].clear();
    pending_bytes[g] = 0;
  };
  const size_t fixed = format::kPreambleSize + 2 * format::kChunkOverhead +
                       format::kLayeredHeaderSize + draco_bytes.size();
  for (const Unit& u : order) {
    st.entropy_bytes += unit_entropy_bits(u.header, data[u.header.level], layout, edge_starts) / 8;
    // The single-group share (a fraction of the bytes before), split among the groups.
    const double share =
        std::max(64.0, std::min(cap, options.chunk_growth * static_cast<double>(fixed + closed)) /
                           static_cast<double>(group_count));
    const uint32_t g = u.group;
    if (!pending[g].empty() && (pending_bytes[g] + u.bytes > share || pending[g].size() == 255)) {
      flush(g);
    }
    pending[g].push_back(u.header);
    pending_bytes[g] += u.bytes;
  }
  for (uint32_t g = 0; g < group_count; ++g) flush(g);

  format::ByteWriter out = write_head_and_base(header, draco_bytes, st);
  // Stream size with the first n chunks: the index shrinks with n, so the largest n within
  // max_bytes is found by counting down.
  auto size_with = [&](size_t n) {
    format::RegionIndex kept = index;
    kept.chunks.resize(n);
    size_t size =
        out.size() + format::serialize_region_index(kept).size() + 2 * format::kChunkOverhead;
    for (size_t i = 0; i < n; ++i) size += index.chunks[i].size;
    return size;
  };
  st.complete_bytes = size_with(payloads.size());
  size_t kept = payloads.size();
  if (options.max_bytes) {
    if (size_with(0) > options.max_bytes) {
      return Status(StatusCode::kInvalidArgument,
                    "layered writer: " + std::to_string(options.max_bytes) +
                        " bytes cannot hold the header, the base mesh and the region index (" +
                        std::to_string(size_with(0)) + ")");
    }
    while (size_with(kept) > options.max_bytes) --kept;
  }
  index.chunks.resize(kept);
  const std::vector<uint8_t> index_bytes = format::serialize_region_index(index);
  format::write_chunk(out, format::kChunkRegionIndex, index_bytes.data(), index_bytes.size());
  st.index_bytes = framed_size(index_bytes);
  for (size_t i = 0; i < kept; ++i) {
    format::write_chunk(out, format::kChunkLayer, payloads[i].data(), payloads[i].size());
    st.refinement_points.push_back(out.size());
    st.units += payloads[i][0];
  }
  format::write_chunk(out, format::kChunkEnd, nullptr, 0);
  return std::move(out.bytes());
}

}  // namespace

Result<std::vector<uint8_t>> write_layered_stream(
    const format::LayeredHeader& header, const std::vector<uint8_t>& draco_bytes,
    const SemiRegularLayout& layout, const std::vector<QuantizedLevel>& levels,
    const std::vector<double>& weights, const std::vector<Vec3>& finest,
    const std::vector<std::vector<double>>& plane_distortion, const LayeredOptions& options,
    LayeredStatistics* stats) {
  const int J = header.levels;
  if (levels.size() != static_cast<size_t>(J) + 1 || weights.size() != levels.size() ||
      layout.levels() != J || options.regions == 0 || finest.size() != layout.vertex_count(J) ||
      (!plane_distortion.empty() && plane_distortion.size() != levels.size())) {
    return Status(StatusCode::kInvalidArgument,
                  "layered writer: levels, weights and layout differ");
  }
  LayeredStatistics local;
  LayeredStatistics& st = stats ? *stats : local;
  st = LayeredStatistics{};
  const std::vector<uint32_t> edge_starts = decoder::first_edge_of_faces(layout);
  const uint32_t faces = layout.base_face_count();
  const uint32_t groups = std::min(options.regions, faces);
  // Level 0: the base vertices' coordinates, refined in units over every face (spec 3.3).
  const int first_level = header.step_base > 0 ? 0 : 1;
  if (first_level == 0 && options.region_index && groups > 1) {
    return Status(StatusCode::kInvalidArgument,
                  "layered writer: base units cover every face, a region stream has none");
  }

  // Every unit of every level: plane k over each face group, its gain and its own size.
  std::vector<LevelData> data(J + 1);
  std::vector<std::vector<std::vector<Unit>>> planes(J + 1);  // [j][top - k][group]
  size_t total = 0;
  for (int j = first_level; j <= J; ++j) {
    const QuantizedLevel& q = levels[j];
    const size_t n = decoder::unit_vertex_count(layout, j);
    if (q.size() != n || q.tangent.size() != n || q.bitangent.size() != n) {
      return Status(StatusCode::kInvalidArgument,
                    "layered writer: level " + std::to_string(j) + " has the wrong size");
    }
    data[j] = {{q.normal.data(), q.tangent.data(), q.bitangent.data()},
               {q.steps.normal, q.steps.tangent, q.steps.tangent}};
    uint32_t largest = 0;
    for (const auto* c : data[j].q) {
      for (size_t o = 0; o < n; ++o) largest = std::max(largest, plane_magnitude(c[o]));
    }
    if (largest >= (1u << 30)) {
      return Status(StatusCode::kInvalidArgument,
                    "layered writer: a coefficient of level " + std::to_string(j) +
                        " needs more than 30 bit-planes (step too fine for the mesh)");
    }
    if (largest == 0) continue;  // every coefficient 0: no unit, the decoder's default
    int top = 0;
    while ((largest >> (top + 1)) != 0) ++top;
    for (int k = top; k >= 0; --k) {
      std::vector<Unit> group_units;
      const uint32_t level_groups = j == 0 ? 1 : groups;
      for (uint32_t g = 0; g < level_groups; ++g) {
        Unit u;
        const uint32_t f0 = group_first_face(faces, level_groups, g);
        const uint32_t f1 = group_first_face(faces, level_groups, g + 1);
        u.group = g;
        u.header = {static_cast<uint8_t>(j), static_cast<uint8_t>(k), f0, f1 - f0};
        for (const format::VertexRange& r :
             decoder::region_vertex_ranges(layout, edge_starts, j, f0, f1)) {
          for (int c = 0; c < 3; ++c) {
            const double s2 = data[j].steps[c] * data[j].steps[c];
            for (uint32_t o = r.begin; o < r.end; ++o) {
              const int32_t v = data[j].q[c][o];
              const double before = v - format::plane_reconstruction(v, k + 1),
                           after = v - format::plane_reconstruction(v, k);
              u.gain += weights[j] * s2 * (before * before - after * after);
            }
          }
        }
        u.bytes =
            code_units({u.header}, data, layout, edge_starts).size() + unit_header_bytes(u.header);
        total += u.bytes;
        group_units.push_back(u);
      }
      if (!plane_distortion.empty()) {
        const std::vector<double>& d = plane_distortion[j];
        if (d.size() != static_cast<size_t>(top) + 2) {
          return Status(StatusCode::kInvalidArgument,
                        "layered writer: level " + std::to_string(j) + "'s plane distortions");
        }
        double estimate = 0;
        for (const Unit& u : group_units) estimate += u.gain;
        const double measured = std::max(0.0, d[k + 1] - d[k]);
        for (Unit& u : group_units) {
          u.gain = estimate > 0 ? u.gain * (measured / estimate)
                                : measured / static_cast<double>(group_units.size());
        }
      }
      planes[j].push_back(std::move(group_units));
    }
  }

  // Units larger than chunk_cap of the stream are split into equal groups of faces; in a
  // plain stream the parts after the first continue its models (their sizes coded so).
  const bool continuations = !(options.region_index && groups > 1);
  const size_t fixed = format::kPreambleSize + 3 * format::kChunkOverhead +
                       format::kLayeredHeaderSize + draco_bytes.size();
  const double cap = std::max(64.0, options.chunk_cap * static_cast<double>(total + fixed));
  for (int j = 1; j <= J; ++j) {  // level 0's units cover every face
    for (auto& plane : planes[j]) {
      std::vector<Unit> split;
      for (const Unit& u : plane) {
        const auto parts =
            static_cast<uint32_t>(std::min<double>(u.header.face_count, std::ceil(u.bytes / cap)));
        if (parts <= 1) {
          split.push_back(u);
          continue;
        }
        format::PlaneContexts carried;
        for (uint32_t p = 0; p < parts; ++p) {
          Unit s = u;
          s.header = part_of(u.header, p, parts);
          s.header.continues = continuations && p > 0;
          s.bytes = code_units({s.header}, data, layout, edge_starts, &carried).size() +
                    unit_header_bytes(s.header);
          s.gain = u.gain * s.header.face_count / u.header.face_count;  // estimate: even
          split.push_back(s);
        }
      }
      plane = std::move(split);
    }
  }

  // Greedy order: each level's planes in order; next, the level whose run of next planes has
  // the largest gain per byte (a plane's groups go together). A run, not the next plane alone:
  // a level's top plane is mostly significance bits and gains little, but opens the planes
  // under it (bunny00's level 3 came 1.2 KB late at 0.6 bpv, 1.5 dB under separate encodes).
  std::vector<Unit> order;
  std::vector<size_t> next(J + 1, 0);
  for (;;) {
    int best = -1;
    double best_slope = -1;
    for (int j = first_level; j <= J; ++j) {
      double gain = 0, bytes = 0;
      for (size_t t = next[j]; t < planes[j].size(); ++t) {
        for (const Unit& u : planes[j][t]) gain += u.gain, bytes += u.bytes;
        const double slope = gain / std::max(1.0, bytes);
        if (slope > best_slope) best = j, best_slope = slope;
      }
    }
    if (best < 0) break;
    for (const Unit& u : planes[best][next[best]]) order.push_back(u);
    ++next[best];
  }

  if (options.region_index && groups > 1) {
    return write_region_stream(header, draco_bytes, layout, data, edge_starts, order,
                               region_groups(layout, groups, finest), cap, options, st);
  }

  // Chunks: consecutive units until the chunk reaches its share; then code and frame them.
  format::ByteWriter out = write_head_and_base(header, draco_bytes, st);
  if (options.max_bytes && out.size() + format::kChunkOverhead > options.max_bytes) {
    return Status(StatusCode::kInvalidArgument,
                  "layered writer: " + std::to_string(options.max_bytes) +
                      " bytes cannot hold the header and the base mesh (" +
                      std::to_string(out.size() + format::kChunkOverhead) + ")");
  }
  bool cut = false;
  size_t estimate = out.size();
  std::vector<format::LayerUnit> pending;
  size_t pending_bytes = 0;
  format::PlaneContexts models;  // the last unit's, where a continuation in the next chunk starts
  auto flush = [&]() {
    if (pending.empty()) return;
    format::ByteWriter payload;
    format::write_layer_chunk_header(payload, pending);
    const std::vector<uint8_t> coded = code_units(pending, data, layout, edge_starts, &models);
    payload.raw(coded);
    st.coded_bytes += coded.size();
    const size_t end = out.size() + payload.size() + format::kChunkOverhead;
    if (cut || (options.max_bytes && end + format::kChunkOverhead > options.max_bytes)) {
      cut = true;
    } else {
      format::write_chunk(out, format::kChunkLayer, payload.bytes().data(), payload.size());
      st.refinement_points.push_back(out.size());
      st.units += pending.size();
    }
    st.complete_bytes += payload.size() + format::kChunkOverhead;
    pending.clear();
    pending_bytes = 0;
  };
  st.complete_bytes = out.size();
  // A chunk closes before the unit that would take it past its share (at most chunk_cap of
  // the stream, so refinement points are never further apart than that plus one unit).
  auto place = [&](const format::LayerUnit& unit, double bytes) {
    const double share = std::max(
        64.0, std::min(cap, options.chunk_growth * static_cast<double>(estimate - pending_bytes)));
    if (!pending.empty() && (pending_bytes + bytes > share || pending.size() == 255)) flush();
    pending.push_back(unit);
    pending_bytes += static_cast<size_t>(bytes);
    estimate += static_cast<size_t>(bytes);
  };
  for (const Unit& u : order) {
    st.entropy_bytes += unit_entropy_bits(u.header, data[u.header.level], layout, edge_starts) / 8;
    // With split_share, a unit of more than split_share chunk shares (the share a chunk
    // starting with it gets) goes in parts of about one share, continuing each other's models:
    // refinement points inside it.
    const double bytes = static_cast<double>(u.bytes);
    const double share =
        std::max(64.0, std::min(cap, options.chunk_growth * static_cast<double>(estimate)));
    const double parts = std::min<double>(u.header.face_count, std::ceil(bytes / share));
    if (options.split_share <= 0 || u.header.level == 0 || parts < 2 ||
        bytes <= options.split_share * share) {
      place(u.header, bytes);
      continue;
    }
    const auto n = static_cast<uint32_t>(parts);
    for (uint32_t p = 0; p < n; ++p) {
      format::LayerUnit part = part_of(u.header, p, n);
      part.continues = p > 0 || u.header.continues;
      place(part, bytes * part.face_count / u.header.face_count);
    }
  }
  flush();
  format::write_chunk(out, format::kChunkEnd, nullptr, 0);
  st.complete_bytes += format::kChunkOverhead;
  return std::move(out.bytes());
}

}  // namespace semiwave::stream
