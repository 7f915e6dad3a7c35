// The rate-distortion suite's view of a codec: something that encodes a mesh at a sweep of
// settings and hands back every state a decoder can reach, with the bytes it had to read.
// Baselines (Draco, simplify + Draco, Draco LOD chain) and Semiwave are all RdCodecs, so the
// suite measures them identically.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/rd/simplify.h"

namespace semiwave::rd {

// One decodable state: a single-rate file, or a progressive stream cut after some level.
struct DecodedState {
  std::string setting;  // the sweep parameter, e.g. "q11", "1/8 q10", "q12"
  int level = 0;        // 0 for single-rate; the truncation point for progressive streams
  uint64_t bytes = 0;   // bytes a viewer must have read to show this state (cumulative)
  TriMesh mesh;         // what the decoder returns
  double decode_seconds = 0;
};

using StateSink = std::function<void(DecodedState&&)>;

class RdCodec {
 public:
  virtual ~RdCodec() = default;
  virtual std::string name() const = 0;  // the CSV's "codec" column; no commas
  // Encodes `input` at every setting of the sweep and passes each decodable state to `sink`
  // (states of one setting in increasing level order). Stops at the first error.
  virtual Status run(const TriMesh& input, const StateSink& sink) const = 0;
};

// Draco alone: positions quantized to each of `bits`, compression level 10.
std::unique_ptr<RdCodec> make_draco_codec(std::vector<int> bits = {6, 7, 8, 9, 10, 11, 12, 13, 14,
                                                                   15, 16});

// Simplify + Draco: the input decimated to each fraction of its vertices (denominators, e.g.
// 64 means 1/64; 1 is the input itself, so the family's envelope is the whole single-rate
// frontier), each coded by Draco at each of `bits`; every pair is one single-rate state.
std::unique_ptr<RdCodec> make_simplify_draco_codec(
    Simplifier simplifier, std::vector<int> denominators = {64, 32, 16, 8, 4, 2, 1},
    std::vector<int> bits = {8, 9, 10, 11, 12, 13, 14});

// Draco LOD chain: one Draco file per level of detail, from 1/`coarsest` of the input's
// vertices up to the full input, each level `spacing` times the vertices of the previous one,
// all at one quantization; level k's bytes are the sum of files 0..k, what a viewer downloads
// to reach it. One setting ("x<spacing> q<bits>") per spacing and quantization.
std::unique_ptr<RdCodec> make_draco_lod_codec(Simplifier simplifier, int coarsest = 64,
                                              std::vector<int> spacings = {2, 4},
                                              std::vector<int> bits = {10, 11, 12, 14});

}  // namespace semiwave::rd
