// New vertices with the flat (regular, inner) stencil, finished together (the decoder's
// lattice path): the prediction, the local frame, the normal part, the detail. The lanes of
// a run are new vertices along one lattice row, read from a face's positions kept as
// structure of arrays, so the compiler vectorizes the loads, the square roots and the
// divisions across vertices. Every lane runs the scalar operations in their order
// (spec/FORMAT.md section 6: IEEE binary64, no contraction), so the bits are the scalar
// code's; a lane where local_frame would branch (degenerate face normal, a normal sum near
// zero, a tangent near the 1e-12 threshold, a non-finite input or result) is flagged, and the
// caller redoes it with finish_vertex. Standard library only (decoder side).
#pragma once

#include <cstddef>
#include <cstdint>

#include "codec/common/vec3.h"

namespace semiwave {

// How a transform predicts a new vertex and turns the prediction into its base point.
struct LaneRule {
  enum class Stencil : uint8_t { kLinear, kLoop, kButterfly };
  Stencil stencil = Stencil::kLinear;
  bool normal_part = false;  // butterfly-normal: midpoint + normal part of the offset
  bool crease = false;       // crease transforms (loop or butterfly-normal): midpoint on creases
};

// A lane's stencil points: edge x -> y, the third vertices c (left face) and d (right
// face), the butterfly wings across y-c, c-x, x-d and d-y (read by the butterfly only).
enum LanePoint { kLaneX, kLaneY, kLaneC, kLaneD, kLaneW1, kLaneW2, kLaneW3, kLaneW4, kLanePoints };

// Where the lanes of a run read their points: coordinate j of cell `cell` at
// positions[j * cells + cell]; lane i's point k in cell first + i * step + offset[k].
// Precondition: every position a lane reads is inside the caller's buffer (`positions` may
// point past its start, so that padding cells before cell 0 can be read).
struct LaneRun {
  const double* positions = nullptr;
  size_t cells = 0;
  int first = 0, step = 1;
  int offset[kLanePoints] = {};
  int count = 0;       // at most LaneOutput::kCapacity
  bool given = false;  // some lanes take their prediction from LaneOutput::p (LaneOutput::given)
  // Every lane's local detail is +-0 (most of a finest level's): the frame's tangent and
  // bitangent are not needed, since to_world then gives +-0 and the position is the base point
  // (a lane whose base point has a zero coordinate, where that sign would show, is flagged).
  bool zero_detail = false;
};

struct LaneOutput {
  static constexpr int kCapacity = 64;
  // In: the local detail of each lane; with LaneRun::given, 1 in `given` where p already
  // holds the lane's prediction (a stencil the flat lattice does not have: the lane still
  // gets its frame from the run's points). Out: the prediction used, the finished position,
  // and 1 where that position holds and is finite (0: redo the lane with finish_vertex).
  alignas(64) double local[3][kCapacity] = {};
  alignas(64) double given[kCapacity] = {};
  alignas(64) double p[3][kCapacity] = {};
  alignas(64) double out[3][kCapacity] = {};
  alignas(64) double ok[kCapacity] = {};

  static Vec3 get(const double (&a)[3][kCapacity], int i) { return {a[0][i], a[1][i], a[2][i]}; }
};

// Runs the lanes [0, run.count).
void finish_run(const LaneRule& rule, const LaneRun& run, LaneOutput* output);

// The scalar definition one lane follows after its prediction: the vertex on coarse edge
// x -> y with third vertices c and d (d null on the boundary), summed stencil p and local
// detail.
Vec3 finish_vertex(const LaneRule& rule, const Vec3& x, const Vec3& y, const Vec3& c, const Vec3* d,
                   const Vec3& p, const Vec3& local);

}  // namespace semiwave
