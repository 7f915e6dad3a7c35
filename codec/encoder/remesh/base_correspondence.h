// Correspondence between the base mesh the base domain built and the base mesh the decoder
// will have. Draco reorders vertices and faces (and rotates corners) and quantizes positions,
// so the encoder builds the semi-regular hierarchy on the Draco-decoded base mesh and needs,
// for each of its faces, the base-domain face it stands for to sample the surface there.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "codec/common/domain_point.h"
#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave {

struct BaseFaceMap {
  std::vector<uint32_t> domain_face;           // per face of the other mesh
  std::vector<std::array<uint8_t, 3>> corner;  // corner[f][k]: the domain face's corner that
                                               // corner k of face f stands for
};

// The identity map over `face_count` faces.
BaseFaceMap identity_face_map(size_t face_count);

// Matches `decoded` (the same base mesh after a lossy round trip: positions moved by at most
// `tolerance`, vertices and faces permuted, corners rotated) to `domain_base`. Each decoded
// vertex goes to the nearest domain vertex; fails (kInternal) unless that is a bijection,
// every decoded face is a domain face with the same orientation, and the face sets match.
Result<BaseFaceMap> match_base_meshes(const TriMesh& domain_base, const TriMesh& decoded,
                                      double tolerance);

// The map through `second` of what `first` maps to: `first` from mesh C to mesh B, `second`
// from B to the domain A; the result from C to A.
BaseFaceMap compose_face_maps(const BaseFaceMap& first, const BaseFaceMap& second);

// `p` (a point of face p.face of the other mesh) in the coordinates of its domain face.
DomainPoint to_domain(const BaseFaceMap& map, const DomainPoint& p);

}  // namespace semiwave
