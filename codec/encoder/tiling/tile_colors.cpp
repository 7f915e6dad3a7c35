#include <cmath>
#include <limits>

#include "codec/encoder/tiling/voronoi_tiling.h"

namespace semiwave {

std::vector<uint32_t> vertex_tiles(const TriMesh& mesh, const HalfedgeConnectivity& adjacency,
                                   const Tiling& tiling) {
  std::vector<uint32_t> out(mesh.vertex_count(), HalfedgeConnectivity::kInvalid);
  for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    double best = std::numeric_limits<double>::infinity();
    for (uint32_t h : adjacency.outgoing_halfedges(v)) {
      const uint32_t t = tiling.face_tile[HalfedgeConnectivity::face(h)];
      const double d = distance(mesh.positions[v], mesh.positions[tiling.sites[t]]);
      if (d < best) {
        best = d;
        out[v] = t;
      }
    }
  }
  return out;
}

std::vector<std::array<uint8_t, 3>> tile_colors(const Tiling& tiling) {
  std::vector<std::array<uint8_t, 3>> colors(tiling.sites.size());
  for (size_t t = 0; t < colors.size(); ++t) {
    // Golden-ratio hue steps keep consecutive tiles (often neighbours) apart; three value levels.
    const double hue = std::fmod(0.5 + 0.6180339887498949 * static_cast<double>(t), 1.0) * 6.0;
    const double value = 1.0 - 0.2 * static_cast<double>(t % 3);
    const double saturation = 0.65;
    const int sector = static_cast<int>(hue) % 6;
    const double frac = hue - std::floor(hue);
    const double p = value * (1 - saturation), q = value * (1 - saturation * frac),
                 r = value * (1 - saturation * (1 - frac));
    double rgb[3];
    switch (sector) {
      case 0:
        rgb[0] = value, rgb[1] = r, rgb[2] = p;
        break;
      case 1:
        rgb[0] = q, rgb[1] = value, rgb[2] = p;
        break;
      case 2:
        rgb[0] = p, rgb[1] = value, rgb[2] = r;
        break;
      case 3:
        rgb[0] = p, rgb[1] = q, rgb[2] = value;
        break;
      case 4:
        rgb[0] = r, rgb[1] = p, rgb[2] = value;
        break;
      default:
        rgb[0] = value, rgb[1] = p, rgb[2] = q;
        break;
    }
    for (int k = 0; k < 3; ++k) colors[t][k] = static_cast<uint8_t>(std::lround(255 * rgb[k]));
  }
  return colors;
}

}  // namespace semiwave
