// The base mesh coder (pins.md "stream"): the base mesh as a Draco 1.5.5 bitstream, and
// the mesh exactly as the decoder will see it. Draco reorders vertices and faces and
// quantizes positions, so everything after this stage must be built on `decoded`, never on
// the mesh given here.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/quantization.h"
#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/stream/draco_encode.h"

namespace semiwave::stream {

// Defaults chosen by measurement on base meshes of a few hundred faces (spec/FORMAT.md,
// section 9.2): edgebreaker, 14-bit positions, Draco speed 0 (best compression).
// Draco's encoder allocates about 2^bits * 9 bytes beyond 24 bits (2.4 GB at 28, killed at 30),
// and it decodes positions to floats, whose 24-bit mantissa holds no finer grid: 24 is the most
// the base is coded with.
inline constexpr int kMaxBaseQuantizationBits = 24;

struct BaseMeshCoderOptions {
  DracoMethod method = DracoMethod::kEdgebreaker;
  int quantization_bits = 14;  // positions, 1..24 (Draco quantizes on the bounding box)
  int speed = 0;               // Draco encoder speed 0..10 (decoder speed is set equal)
};

struct CodedBaseMesh {
  std::vector<uint8_t> draco_bytes;
  TriMesh decoded;  // what Draco's decoder returns (the semiwave decoder's own code path)
};

// Precondition: `base` is a triangle mesh with every index in range. Fails with
// kInvalidArgument for options out of range, kInvalidMesh when Draco refuses the mesh or
// the decoded mesh has a different vertex or face count (Draco split or merged vertices).
Result<CodedBaseMesh> encode_base_mesh(const TriMesh& base,
                                       const BaseMeshCoderOptions& options = {});

// Format 2.0's base units (spec/FORMAT-2.md 3.3): BASE codes the base coarsely, `coarse` is
// what Draco decodes of it, and q (x, y, z as normal, tangent, bitangent; steps `step`)
// refines that to the full base (format::refined_base_coordinate). step 0: none.
struct BaseRefinement {
  double step = 0;
  std::vector<Vec3> coarse;
  QuantizedLevel q;
};

// Codes `base` again with `coarse_bits` and returns the base units that take that decoding to
// within half a step of full's decoded positions, the step being the cell of full's own bits
// (options.quantization_bits over the base's largest extent). `full` (encode_base_mesh(base,
// options)) becomes what a decoder rebuilds from the coarse bytes and every base unit: its
// Draco bytes the coarse ones, its positions the refined ones. Draco orders vertices and faces
// by connectivity alone, so both decodings have one order; kInternal if they do not.
// Precondition: 1 <= coarse_bits < options.quantization_bits.
Result<BaseRefinement> code_coarse_base(const TriMesh& base, const BaseMeshCoderOptions& options,
                                        int coarse_bits, CodedBaseMesh* full);

}  // namespace semiwave::stream
