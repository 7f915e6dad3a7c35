// glTF 2.0 (.gltf JSON and .glb binary) through tinygltf (internal to semiwave_mesh; the only
// place tinygltf is used, and it stays out of every header).
#pragma once

#include <string>
#include <string_view>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/mesh/polygon_soup.h"

namespace semiwave::mesh_internal {

struct GltfReadInfo {
  size_t nodes = 0;               // mesh-carrying node instances visited
  size_t primitives = 0;          // triangle primitives read (each instance counted)
  size_t primitives_skipped = 0;  // points and lines primitives (no faces)
};

// Every triangle primitive (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN; indexed or not, any
// index component type) of the default scene, else scene 0, else of every root node, with
// each node's transform (matrix or T * R * S, composed down the hierarchy) applied to its
// positions (float32 in the file, transformed in double). Each primitive instance gets its
// own vertices (read_mesh's welding joins the ones that coincide). `binary` picks GLB;
// external buffers of a .gltf are looked up beside `path`. Errors are kMalformedInput.
Result<PolygonSoup> read_soup_from_gltf(std::string_view bytes, bool binary,
                                        const std::string& path, GltfReadInfo* info);

// The bytes of a glTF 2.0 asset holding `mesh` as one indexed primitive: float32 VEC3
// positions with min/max, uint32 indices, asset.generator "semiwave". GLB when `binary`,
// else JSON with the buffer embedded as a base64 data: URI (one self-contained file).
Result<std::string> gltf_bytes(const TriMesh& mesh, bool binary);

}  // namespace semiwave::mesh_internal
