// The whole encoder, mesh in, stream out: read -> base domain -> Draco base mesh -> remesh on
// the Draco-decoded base -> closed-loop wavelets -> stream. encode_mesh takes a TriMesh in
// memory (the rd suite, tests), encode_mesh_file files on both ends (`semiwave encode`).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/param/parameterize.h"
#include "codec/encoder/stream/stream_writer.h"

namespace semiwave::stream {

struct EncodeMeshOptions {
  int base_faces = 0;  // 0: automatic
  param::Weights weights = param::Weights::kShapePreserving;
  int geometric_levels = 0;  // remesh: levels sampled geometrically before parametric ones
  double psnr = 0;           // > 0: derive the step from this PSNR target (dB) instead
  StreamOptions stream;
  BaseMeshCoderOptions base_coder;
};

struct StageSeconds {
  double read = 0, base_domain = 0, base_coding = 0, remesh = 0, closed_loop = 0, entropy = 0,
         write = 0;
};

struct MeshEncoding {
  EncodedStream stream;
  TriMesh decoded_base;  // level 0 as every decoder has it
  size_t input_vertices = 0, input_faces = 0;
  StageSeconds seconds;
};

// Called at the start of each stage ("base domain", "remesh", ...) with its index and the
// number of stages, for a progress display.
using ProgressFunction = std::function<void(const char* stage, int index, int count)>;

// The step-independent part of the encoder (base domain, Draco base mesh, remesh on the
// Draco-decoded base), for encode_mesh and for sweeps that encode one mesh at many steps.
struct PreparedMesh {
  StreamInput stream_input;  // base, target, bbox filled; options = EncodeMeshOptions::stream
  BaseDomain::Seconds base_domain_stages;  // the base domain's own split of its time
  StageSeconds seconds;                    // base_domain, base_coding, remesh
};
Result<PreparedMesh> prepare_mesh(const TriMesh& input, const EncodeMeshOptions& options,
                                  const ProgressFunction& progress = {});

Result<MeshEncoding> encode_mesh(const TriMesh& input, const EncodeMeshOptions& options,
                                 const ProgressFunction& progress = {});

// Reads `input_path` (any format read_mesh takes), encodes, writes the stream to
// `output_path` (unless empty).
Result<MeshEncoding> encode_mesh_file(const std::string& input_path, const std::string& output_path,
                                      const EncodeMeshOptions& options,
                                      const ProgressFunction& progress = {});

}  // namespace semiwave::stream
