// StreamDecoder's format 2.0 side (spec/FORMAT-2.md): the compact header, the layer chunks
// (bit-plane units decoded into the per-level coefficient state) and the re-synthesis of the levels
// they touched, once per feed().
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "codec/decoder/region_ranges.h"
#include "codec/decoder/stream_decoder.h"
#include "format/bitplane_coding.h"

namespace semiwave::decoder {

swv_status StreamDecoder::handle_layered_header(const format::ChunkView& chunk) {
  const std::string label = chunk_label(chunk.type);
  std::string why;
  const format::FormatStatus parsed =
      format::parse_layered_header(chunk.payload, chunk.length, &layered_header_, &why);
  if (parsed != format::FormatStatus::kOk) return fail_header(parsed, label + ": " + why);
  // The 1.0 view of the header, for header() and the synthesis (same steps at every level).
  const format::LayeredHeader& h = layered_header_;
  header_ = format::StreamHeader{};
  header_.transform = h.transform;
  header_.levels = h.levels;
  header_.update = h.update;
  header_.base_vertex_count = h.base_vertex_count;
  header_.base_face_count = h.base_face_count;
  for (int k = 0; k < 3; ++k) {
    header_.bbox_min[k] = h.bbox_min[k];
    header_.bbox_max[k] = h.bbox_max[k];
  }
  header_.steps.assign(h.levels, {h.step_normal, h.step_tangent});
  return accept_header(label);
}

swv_status StreamDecoder::handle_layer(const format::ChunkView& chunk) {
  const std::string label = chunk_label(chunk.type);
  std::vector<format::LayerUnit> units;
  size_t header_size = 0;
  std::string why;
  if (format::parse_layer_chunk_header(
          chunk.payload, chunk.length, header_.levels, header_.base_face_count, &units,
          &header_size, &why, layered_header_.step_base > 0) != format::FormatStatus::kOk) {
    return fail(SWV_ERROR_MALFORMED, label + ": " + why);
  }
  // A region stream's chunk serves the one group the index names.
  if (have_index_) {
    const format::IndexedChunk& indexed = region_index_.chunks[next_indexed_];
    if (format::levels_of_units(units) != indexed.levels) {
      return fail(SWV_ERROR_MALFORMED, label + ": units refine levels " +
                                           std::to_string(format::levels_of_units(units)) +
                                           ", the region index says " +
                                           std::to_string(indexed.levels));
    }
    const uint32_t g = indexed.group;
    const format::RegionGroup& group = region_index_.groups[g];
    for (const format::LayerUnit& u : units) {
      if (u.first_face < group.first_face ||
          u.first_face + u.face_count > group.first_face + group.face_count) {
        return fail(SWV_ERROR_MALFORMED,
                    label + ": unit on faces " + std::to_string(u.first_face) + " +" +
                        std::to_string(u.face_count) + " outside group " + std::to_string(g) +
                        " (faces " + std::to_string(group.first_face) + " +" +
                        std::to_string(group.face_count) + ") the region index gives it");
      }
    }
  }
  // A continuation continues the unit before it in the stream (this chunk's or the last one
  // applied): the same level and plane, over the faces just before its own. A region stream
  // has none (its chunks may come in any order).
  for (size_t i = 0; i < units.size(); ++i) {
    const format::LayerUnit& u = units[i];
    if (!u.continues) continue;
    const format::LayerUnit* previous =
        i > 0 ? &units[i - 1] : (have_last_unit_ ? &last_unit_ : nullptr);
    if (have_index_ || previous == nullptr || !format::continues_unit(*previous, u)) {
      return fail(SWV_ERROR_MALFORMED,
                  label + ": unit " + std::to_string(i) + " (level " + std::to_string(u.level) +
                      ", plane " + std::to_string(u.plane) + ", faces " +
                      std::to_string(u.first_face) + " +" + std::to_string(u.face_count) +
                      ") continues " +
                      (have_index_ ? std::string("in a region stream")
                       : previous == nullptr
                           ? std::string("no unit")
                           : "a unit of level " + std::to_string(previous->level) + ", plane " +
                                 std::to_string(previous->plane) + " ending at face " +
                                 std::to_string(previous->first_face + previous->face_count)));
    }
  }
  // Plane order per (level, face), checked for the whole chunk before any unit is applied:
  // every face of a unit must be at the plane above it (or have none yet, for any plane).
  std::vector<std::pair<int, std::vector<uint8_t>>> planes;  // levels this chunk changes
  auto planes_of = [&](int level) -> std::vector<uint8_t>& {
    for (auto& [j, p] : planes) {
      if (j == level) return p;
    }
    planes.emplace_back(level, lowest_plane_[level].empty()
                                   ? std::vector<uint8_t>(header_.base_face_count, kNoPlane)
                                   : lowest_plane_[level]);
    return planes.back().second;
  };
  for (const format::LayerUnit& u : units) {
    std::vector<uint8_t>& lowest = planes_of(u.level);
    const uint8_t last = lowest[u.first_face];
    for (uint32_t f = u.first_face; f < u.first_face + u.face_count; ++f) {
      if (lowest[f] != last || (last != kNoPlane && u.plane + 1 != last)) {
        return fail(
            SWV_ERROR_MALFORMED,
            label + ": plane " + std::to_string(u.plane) + " of level " + std::to_string(u.level) +
                " on base face " + std::to_string(f) +
                (lowest[f] == kNoPlane ? ", which has no plane yet, next to faces that do"
                                       : ", whose last plane is " + std::to_string(lowest[f])));
      }
      lowest[f] = u.plane;
    }
  }
  // Decode, keeping the values the units overwrite: a chunk applies whole or not at all.
  std::vector<std::array<int32_t, 3>> saved;
  std::vector<std::pair<int, format::VertexRange>> touched;
  format::RangeDecoder coder(chunk.payload + header_size, chunk.length - header_size);
  format::PlaneContexts models = last_models_;  // kept only if the chunk applies
  for (const format::LayerUnit& u : units) {
    if (!u.continues) models = format::PlaneContexts{};
    auto& level = received_[u.level];
    if (level[0].empty()) {
      for (auto& component : level) component.assign(unit_vertex_count(*layout_, u.level), 0);
    }
    const auto ranges = region_vertex_ranges(*layout_, edge_starts_, u.level, u.first_face,
                                             u.first_face + u.face_count);
    for (const format::VertexRange& r : ranges) {
      touched.emplace_back(u.level, r);
      for (uint32_t o = r.begin; o < r.end; ++o) {
        saved.push_back({level[0][o], level[1][o], level[2][o]});
      }
    }
    int32_t* const a[3] = {level[0].data(), level[1].data(), level[2].data()};
    format::decode_plane(coder, models, a, ranges.data(), ranges.size(), u.plane);
  }
  const size_t coded = chunk.length - header_size;
  if (coder.consumed() != coded) {
    size_t i = 0;
    for (const auto& [lvl, r] : touched) {
      for (uint32_t o = r.begin; o < r.end; ++o, ++i) {
        for (int c = 0; c < 3; ++c) received_[lvl][c][o] = saved[i][c];
      }
    }
    return fail(SWV_ERROR_COEFFICIENTS, label + ": the units take " +
                                            std::to_string(coder.consumed()) + " coded bytes, " +
                                            std::to_string(coded) + " present");
  }
  for (auto& [j, p] : planes) lowest_plane_[j] = std::move(p);
  have_last_unit_ = true;
  last_unit_ = units.back();
  last_models_ = models;
  for (const format::LayerUnit& u : units) {
    dirty_from_ = std::min<int>(dirty_from_, u.level);
    finest_received_ = std::max<int>(finest_received_, u.level);
  }
  units_applied_ += units.size();
  return SWV_OK;
}

// The reconstruction of section 6 at twice the resolution: sign(a) (2 |a| + 2^k - 1) halves
// of a step (exactly 2 q at plane 0), 0 for a coefficient not yet significant.
void StreamDecoder::twice_reconstruction(int level, QuantizedLevel* q) const {
  const size_t n = unit_vertex_count(*layout_, level);
  q->normal.assign(n, 0);
  q->tangent.assign(n, 0);
  q->bitangent.assign(n, 0);
  // The plane table is set only when a chunk applied (a refused one may leave the
  // coefficient arrays allocated): it says whether the level has data.
  if (lowest_plane_[level].empty()) return;
  int32_t* const out[3] = {q->normal.data(), q->tangent.data(), q->bitangent.data()};
  const std::vector<uint8_t>& lowest = lowest_plane_[level];
  // Runs of base faces at the same plane share one pair of ranges.
  for (uint32_t f0 = 0, f1 = 0; f0 < header_.base_face_count; f0 = f1) {
    while (f1 < header_.base_face_count && lowest[f1] == lowest[f0]) ++f1;
    const uint8_t k = lowest[f0];
    if (k == kNoPlane) continue;
    const int32_t offset = static_cast<int32_t>((1u << k) - 1);
    for (const format::VertexRange& range :
         region_vertex_ranges(*layout_, edge_starts_, level, f0, f1)) {
      for (int c = 0; c < 3; ++c) {
        const int32_t* a = received_[level][c].data();
        for (uint32_t o = range.begin; o < range.end; ++o) {
          out[c][o] = a[o] == 0 ? 0 : a[o] > 0 ? 2 * a[o] + offset : 2 * a[o] - offset;
        }
      }
    }
  }
}

swv_status StreamDecoder::resynthesize() {
  // Levels between the finest one synthesized so far and a finer one just received have no
  // units yet: they are synthesized too (zero details).
  int from = std::min<int>(dirty_from_, static_cast<int>(positions_.size()));
  const int to = finest_received_;
  dirty_from_ = 1 << 30;
  positions_.resize(std::min<size_t>(positions_.size(), from));
  if (from == 0) {  // base units: BASE's coordinates plus their refinement (section 6)
    QuantizedLevel q;
    twice_reconstruction(0, &q);
    std::vector<Vec3> base = base_decoded_;
    const double step = layered_header_.step_base;
    for (size_t v = 0; v < base.size(); ++v) {
      base[v] = {format::refined_base_coordinate(base[v].x, q.normal[v], step),
                 format::refined_base_coordinate(base[v].y, q.tangent[v], step),
                 format::refined_base_coordinate(base[v].z, q.bitangent[v], step)};
      if (!std::isfinite(base[v].x) || !std::isfinite(base[v].y) || !std::isfinite(base[v].z)) {
        if (error_ != SWV_OK) return error_;
        return fail(SWV_ERROR_MALFORMED,
                    "base units give base vertex " + std::to_string(v) + " a non-finite position");
      }
    }
    positions_.push_back(std::move(base));
    from = 1;
  }
  const double half_n = layered_header_.step_normal * 0.5;
  const double half_t = layered_header_.step_tangent * 0.5;
  for (int j = from; j <= to; ++j) {
    QuantizedLevel q;
    q.steps = {half_n, half_t};
    twice_reconstruction(j, &q);
    std::vector<Vec3> fine;
    const Status s = synthesize(j, positions_.back(), &q, &fine);
    if (!s.is_ok()) {
      if (error_ != SWV_OK) return error_;  // the first error stays
      const std::string what =
          "level " + std::to_string(j) + " after " + std::to_string(units_applied_) + " units: ";
      if (s.code() == StatusCode::kMalformedInput) {
        return fail(SWV_ERROR_MALFORMED, what + "coefficients give non-finite positions");
      }
      return fail(SWV_ERROR_INTERNAL, what + s.message());
    }
    positions_.push_back(std::move(fine));
  }
  return SWV_OK;
}

}  // namespace semiwave::decoder
