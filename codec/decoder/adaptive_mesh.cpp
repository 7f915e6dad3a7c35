// StreamDecoder::adaptive_mesh (spec/FORMAT-2.md 7, "Adaptive mesh"): each base face at the
// finest level it has received units of, the coarse side of a base edge split to the finer
// side's vertices, so the mesh is watertight and conforming without moving any vertex.
#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "codec/decoder/stream_decoder.h"

namespace semiwave::decoder {
namespace {

uint32_t row_offset(uint32_t n, uint32_t k) { return k * (n + 1) - k * (k - 1) / 2; }

// Points of side s (corner s to corner s + 1) of a face's lattice of size n.
std::vector<uint32_t> lattice_side(const std::vector<uint32_t>& grid, uint32_t n, uint32_t s) {
  std::vector<uint32_t> side(n + 1);
  for (uint32_t j = 0; j <= n; ++j) {
    side[j] = s == 0   ? grid[j]
              : s == 1 ? grid[row_offset(n, j) + n - j]
                       : grid[row_offset(n, n - j)];
  }
  return side;
}

}  // namespace

int StreamDecoder::face_level(uint32_t f) const {
  const int finest = levels_ready() - 1;
  if (!layered_) return finest;
  for (int j = finest; j >= 1; --j) {
    if (!lowest_plane_[j].empty() && lowest_plane_[j][f] != kNoPlane) return j;
  }
  return 0;
}

void StreamDecoder::adaptive_mesh(std::vector<Vec3>* positions,
                                  std::vector<uint32_t>* triangles) const {
  const uint32_t faces = header_.base_face_count;
  std::vector<int> level(faces);
  for (uint32_t f = 0; f < faces; ++f) level[f] = face_level(f);
  *positions = positions_.back();
  triangles->clear();
  // The finer side's points inside each coarse segment, keyed by the segment as the coarse
  // face runs it (its triangles are counter-clockwise, like the base face).
  std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> inserted;
  std::vector<uint32_t> grid;
  for (uint32_t f = 0; f < faces; ++f) {
    for (uint32_t s = 0; s < 3; ++s) {
      const uint32_t twin = layout_->base_twin(3 * f + s);
      if (twin == SemiRegularLayout::kNone || level[twin / 3] <= level[f]) continue;
      const int b = level[twin / 3];
      const uint32_t n = 1u << b, stride = 1u << (b - level[f]);
      grid.resize(row_offset(n, n) + 1);
      layout_->face_lattice(twin / 3, b, grid.data());
      std::vector<uint32_t> fine = lattice_side(grid, n, twin % 3);
      std::reverse(fine.begin(), fine.end());  // the twin runs the edge the other way
      for (uint32_t k = 0; k < n; k += stride) {
        inserted[{fine[k], fine[k + stride]}].assign(fine.begin() + k + 1,
                                                     fine.begin() + k + stride);
      }
    }
  }
  std::vector<uint32_t> own;
  for (uint32_t f = 0; f < faces; ++f) {
    own.resize(3 * (size_t{1} << (2 * level[f])));
    layout_->write_triangles(level[f], f, f + 1, own.data());
    for (size_t t = 0; t < own.size(); t += 3) {
      const uint32_t c[3] = {own[t], own[t + 1], own[t + 2]};
      const std::vector<uint32_t>* on[3] = {nullptr, nullptr, nullptr};
      int split = 0;
      for (int e = 0; e < 3; ++e) {
        const auto it = inserted.find({c[e], c[(e + 1) % 3]});
        if (it != inserted.end()) on[e] = &it->second, ++split;
      }
      if (split == 0) {
        triangles->insert(triangles->end(), c, c + 3);
        continue;
      }
      if (split == 1) {  // a fan from the corner opposite the split edge
        const int e = on[0] ? 0 : on[1] ? 1 : 2;
        std::vector<uint32_t> path = {c[e]};
        path.insert(path.end(), on[e]->begin(), on[e]->end());
        path.push_back(c[(e + 1) % 3]);
        for (size_t i = 0; i + 1 < path.size(); ++i) {
          triangles->insert(triangles->end(), {path[i], path[i + 1], c[(e + 2) % 3]});
        }
        continue;
      }
      // Two or three split edges: a fan from a new vertex at the corners' centroid.
      const auto centre = static_cast<uint32_t>(positions->size());
      positions->push_back((1.0 / 3) *
                           ((*positions)[c[0]] + (*positions)[c[1]] + (*positions)[c[2]]));
      std::vector<uint32_t> ring;
      for (int e = 0; e < 3; ++e) {
        ring.push_back(c[e]);
        if (on[e]) ring.insert(ring.end(), on[e]->begin(), on[e]->end());
      }
      for (size_t i = 0; i < ring.size(); ++i) {
        triangles->insert(triangles->end(), {ring[i], ring[(i + 1) % ring.size()], centre});
      }
    }
  }
}

}  // namespace semiwave::decoder
