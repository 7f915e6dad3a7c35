#include "codec/common/lattice_synthesis.h"

#include <algorithm>
#include <string>
#include <utility>

#include "codec/common/butterfly_stencil.h"
#include "codec/common/lattice_adjacency.h"
#include "codec/common/lattice_corner_rings.h"
#include "codec/common/lattice_vertex_batch.h"

// Single-threaded targets (wasm32-wasi, Emscripten without pthreads) build without <thread>.
#if defined(__wasi__) || (defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)) || \
    defined(SEMIWAVE_NO_THREADS)
#define SEMIWAVE_LATTICE_THREADS 0
#else
#define SEMIWAVE_LATTICE_THREADS 1
#include <thread>
#endif

namespace semiwave {
namespace {

constexpr uint32_t kNone = SemiRegularLayout::kNone;
// Lanes a row is rounded up to, so that the vector loops need no scalar remainder: x86-64
// runs 4 (AVX2) or 8 with a 4-lane remainder (AVX-512); 2-lane SIMD 2; scalar code (the
// wasm32 build) none.
#if defined(__x86_64__)
constexpr int kVectorLanes = 4;
#elif defined(__wasm_simd128__) || defined(__ARM_NEON) || defined(__SSE2__)
constexpr int kVectorLanes = 2;
#else
constexpr int kVectorLanes = 1;
#endif
// Lattice directions in counter-clockwise order; the triangle left of x -> x + kDir[d] has
// its third vertex at x + kDir[d + 1], the one on the right at x + kDir[d - 1].
constexpr int kDir[6][2] = {{1, 0}, {0, 1}, {-1, 1}, {-1, 0}, {0, -1}, {1, -1}};

using Stencil = LaneRule::Stencil;

LaneRule rule_of(WaveletTransform t) {
  LaneRule r;
  switch (t) {
    case WaveletTransform::kLinear:
      break;
    case WaveletTransform::kLoop:
      r.stencil = Stencil::kLoop;
      break;
    case WaveletTransform::kLoopCrease:
      r.stencil = Stencil::kLoop;
      r.crease = true;
      break;
    case WaveletTransform::kButterfly:
      r.stencil = Stencil::kButterfly;
      break;
    case WaveletTransform::kButterflyNormal:
      r.stencil = Stencil::kButterfly;
      r.normal_part = true;
      break;
    case WaveletTransform::kButterflyNormalCrease:
      r.stencil = Stencil::kButterfly;
      r.normal_part = true;
      r.crease = true;
      break;
  }
  return r;
}

// A stencil summed term by term as it is emitted: the spec's order, with no list.
struct StencilSum {
  const Vec3* coarse;
  Vec3 p;
  void add(uint32_t v, double w) { p += w * coarse[v]; }
};

// The new vertices of a range of base faces at one level. One per thread, each on its own
// cache lines (the workers sit side by side in a vector).
class alignas(64) FaceSynthesizer {
 public:
  FaceSynthesizer(const SemiRegularLayout& layout, const LaneRule& rule, int level,
                  const CornerRings& rings, const Vec3* coarse,
                  const LevelCoefficients& coefficients, Vec3* fine)
      : layout_(layout),
        rule_(rule),
        rings_(rings),
        coarse_level_(level - 1),
        n_(1u << (level - 1)),
        stride_(n_ + 3),
        coarse_count_(layout.vertex_count(level - 1)),
        coarse_(coarse),
        q_(coefficients),
        fine_(fine),
        adjacency_(layout, level - 1) {
    grid_.assign(size_t{stride_} * stride_, kNone);
    special_.assign(grid_.size(), 1);
    // Rows run in whole vectors (4 lanes): the lanes past a row's end read up to 3 cells
    // (of any step) and 2 grid rows past the grid, into the padding; their results are dropped.
    pad_ = 8 * size_t{stride_} + 16;
    plane_ = grid_.size() + 2 * pad_;
    positions_.assign(3 * plane_, 0.0);
    lattice_.resize(size_t{n_ + 1} * (n_ + 2) / 2);
    for (int d = 0; d < 6; ++d) step_[d] = kDir[d][1] * int(stride_) + kDir[d][0];
    for (int d = 0; d < 6; ++d) {
      const int dir = step_[d], left = step_[(d + 1) % 6], right = step_[(d + 5) % 6];
      const int offsets[kLanePoints] = {
          0, dir, left, right, dir + left, step_[(d + 2) % 6], step_[(d + 4) % 6], dir + right};
      std::copy(offsets, offsets + kLanePoints, stencil_[d]);
    }
  }

  void run(uint32_t first_face, uint32_t last_face) {
    for (uint32_t f = first_face; f < last_face; ++f) run_face(f);
  }
  bool all_finite() const { return finite_; }

 private:
  int offset(int i, int k) const { return (k + 1) * int(stride_) + (i + 1); }
  void set_cell(int at, uint32_t v) {
    grid_[at] = v;
    const Vec3& p = coarse_[v];
    double* cell = positions_.data() + pad_ + at;
    cell[0] = p.x;
    cell[plane_] = p.y;
    cell[2 * plane_] = p.z;
  }

  // Whether lattice point (i, k) of the current face is a base vertex or on a boundary
  // side: there the flat-lattice neighbourhood does not hold.
  bool is_special(int i, int k) const {
    const int n = static_cast<int>(n_);
    if ((i == 0 || i == n) && (k == 0 || k == n)) return true;  // corners (and (n, n): none)
    return (k == 0 && boundary_side_[0]) || (i + k == n && boundary_side_[1]) ||
           (i == 0 && boundary_side_[2]);
  }

  // The coarse lattice of face f plus, across each non-boundary side, the row of the
  // neighbouring face next to it (its vertices opposite the side's lattice edges).
  void fill_grid(uint32_t f) {
    const int n = static_cast<int>(n_);
    for (uint32_t s = 0; s < 3; ++s) boundary_side_[s] = layout_.base_twin(3 * f + s) == kNone;
    layout_.face_lattice(f, coarse_level_, lattice_.data());
    const uint32_t* from = lattice_.data();
    for (int k = 0; k <= n; ++k) {
      for (int i = 0; i + k <= n; ++i) set_cell(offset(i, k), *from++);
    }
    // special_ depends only on which sides are on the boundary: most faces reuse it.
    const int sides =
        int(boundary_side_[0]) | int(boundary_side_[1]) << 1 | int(boundary_side_[2]) << 2;
    if (sides != special_sides_) {
      special_sides_ = sides;
      for (int k = 0; k <= n; ++k) {
        for (int i = 0; i + k <= n; ++i) special_[offset(i, k)] = is_special(i, k) ? 1 : 0;
      }
    }
    for (uint32_t s = 0; s < 3; ++s) {
      if (boundary_side_[s]) continue;
      // The neighbour g across side s holds the side's lattice edge at parameter p as its
      // side t's edge at q = n - 1 - p; the ghost is the third vertex of g's lattice
      // triangle on that edge (LatticeAdjacency's twin and opposite, in g's coordinates).
      const uint32_t twin = layout_.base_twin(3 * f + s), g = twin / 3, t = twin % 3;
      for (int p = 0; p < n; ++p) {
        const auto q = static_cast<uint32_t>(n - 1 - p);
        const uint32_t gi = t == 0 ? q : (t == 1 ? n_ - 1 - q : 1);
        const uint32_t gk = t == 0 ? 1 : (t == 1 ? q : n_ - 1 - q);
        // Inside g (not its side ends), the row next to side t is all new at this level.
        const uint32_t ghost = p > 0 && p + 1 < n
                                   ? layout_.new_interior_vertex(g, gi, gk, coarse_level_)
                                   : layout_.vertex(g, gi, gk, coarse_level_);
        if (s == 0) set_cell(offset(p + 1, -1), ghost);
        if (s == 1) set_cell(offset(n - p, p + 1), ghost);
        if (s == 2) set_cell(offset(-1, n - p), ghost);
      }
    }
  }

  // New vertices on `count` coarse edges of one lattice row: edge m leaves lattice point
  // (xi + m di, xk + m dk) in direction d and is vertex first + m * index_step.
  struct Row {
    uint32_t first;
    int index_step, xi, xk, di, dk, d, count;
    bool on_boundary;  // a boundary side's edges
  };

  void run_face(uint32_t f) {
    fill_grid(f);
    const int n = static_cast<int>(n_);
    // Edge vertices of the sides whose canonical halfedge is this face's.
    for (uint32_t s = 0; s < 3; ++s) {
      if (!layout_.is_canonical(3 * f + s)) continue;
      const uint32_t first = coarse_count_ + layout_.base_edge(3 * f + s) * n_;
      if (s == 0) run_row(f, {first, 1, 0, 0, 1, 0, 0, n, boundary_side_[0]});
      if (s == 1) run_row(f, {first, 1, n, 0, -1, 1, 2, n, boundary_side_[1]});
      if (s == 2) run_row(f, {first, 1, 0, n, 0, -1, 4, n, boundary_side_[2]});
    }
    // Interior vertices in the spec's row-major order: fine row 2K holds the edges along
    // coarse row K (direction 0); fine row 2K + 1 alternates the diagonal edges
    // (direction 2) and the upward ones (direction 1) of coarse row K.
    uint32_t index = layout_.first_interior_vertex(coarse_level_ + 1, f);
    const int fine_n = 2 * n;
    for (int k = 1; k + 1 < fine_n; ++k) {
      if (k % 2 == 0) {
        const int count = (fine_n - k) / 2;
        run_row(f, {index, 1, 0, k / 2, 1, 0, 0, count, false});
        index += count;
      } else {
        const int count = (fine_n - k - 1) / 2;
        run_row(f, {index, 2, 1, (k - 1) / 2, 1, 0, 2, count, false});
        run_row(f, {index + 1, 2, 1, (k - 1) / 2, 1, 0, 1, count, false});
        index += 2 * count;
      }
    }
  }

  // A row in lanes of at most LaneOutput::kCapacity. A lane whose edge ends at a base vertex
  // or on a boundary side point takes its stencil from special_prediction and its frame
  // from the lanes (both faces are in the grid), unless the edge is on the boundary: that
  // one is redone by the scalar rule over the implicit halfedges, as is any lane
  // finish_run flags.
  void run_row(uint32_t f, const Row& row) {
    const int d = row.d, dir = step_[d];
    const int cell_step = row.dk * static_cast<int>(stride_) + row.di;
    LaneRun run;
    run.positions = positions_.data() + pad_;
    run.cells = plane_;
    run.step = cell_step;
    std::copy(stencil_[d], stencil_[d] + kLanePoints, run.offset);
    for (int start = 0; start < row.count; start += LaneOutput::kCapacity) {
      const int count = std::min(row.count - start, LaneOutput::kCapacity);
      const uint32_t first = row.first + static_cast<uint32_t>(start * row.index_step);
      run.zero_detail = true;  // without coefficients the local details stay 0
      if (q_.normal != nullptr) {
        const uint32_t o = first - coarse_count_;
        run.zero_detail = row.index_step == 1 ? dequantize<1>(o, count) : dequantize<2>(o, count);
      }
      const int first_cell = offset(row.xi + start * row.di, row.xk + start * row.dk);
      int given = 0;
      if (!row.on_boundary) {
        for (int lane = 0; lane < count; ++lane) {
          const int at = first_cell + lane * cell_step;
          if ((special_[at] | special_[at + dir]) == 0) continue;
          const int m = start + lane;
          const Vec3 p = special_prediction(f, row.xi + m * row.di, row.xk + m * row.dk, d, at);
          lanes_.p[0][lane] = p.x;
          lanes_.p[1][lane] = p.y;
          lanes_.p[2][lane] = p.z;
          lanes_.given[lane] = 1.0;
          given_lanes_[given++] = lane;
        }
      }
      run.first = first_cell;
      run.count = (count + kVectorLanes - 1) / kVectorLanes * kVectorLanes;
      run.given = given != 0;
      finish_run(rule_, run, &lanes_);
      for (int k = 0; k < given; ++k) lanes_.given[given_lanes_[k]] = 0.0;
      // Nearly always: an inner row whose lanes all hold (ok lanes are finite).
      if (!row.on_boundary && all_ok(count)) {
        if (row.index_step == 1) {
          store_lanes<1>(first, count);
        } else {
          store_lanes<2>(first, count);
        }
        continue;
      }
      for (int lane = 0; lane < count; ++lane) {
        const uint32_t index = first + static_cast<uint32_t>(lane * row.index_step);
        const int at = first_cell + lane * cell_step;
        const bool flat = (special_[at] | special_[at + dir]) == 0;
        // Off the boundary every lane's frame is the lanes' (ok lanes are finite).
        if ((flat | !row.on_boundary) & (lanes_.ok[lane] != 0.0)) {
          fine_[index] = LaneOutput::get(lanes_.out, lane);
          continue;
        }
        const Vec3 local = LaneOutput::get(lanes_.local, lane);
        if (!flat & row.on_boundary) {
          const int m = start + lane;
          general_vertex(f, index, row.xi + m * row.di, row.xk + m * row.dk, d, local);
        } else {
          const uint32_t* g = grid_.data() + at;
          store(index,
                finish_vertex(rule_, coarse_[g[0]], coarse_[g[dir]],
                              coarse_[g[stencil_[d][kLaneC]]], &coarse_[g[stencil_[d][kLaneD]]],
                              LaneOutput::get(lanes_.p, lane), local));
        }
      }
    }
  }

  bool all_ok(int count) const {
    double all = 1.0;
    for (int lane = 0; lane < count; ++lane) all = std::min(all, lanes_.ok[lane]);
    return all != 0.0;
  }
  template <int kStep>
  void store_lanes(uint32_t first, int count) {
    Vec3* to = fine_ + first;
    for (int lane = 0; lane < count; ++lane) to[lane * kStep] = LaneOutput::get(lanes_.out, lane);
  }

  // The local details of `count` lanes from new vertex o on, every kStep-th (a constant,
  // so that the loop vectorizes); true when all of them are 0.
  template <int kStep>
  bool dequantize(uint32_t o, int count) {
    const int32_t* qn = q_.normal + o;
    const int32_t* qt = q_.tangent + o;
    const int32_t* qb = q_.bitangent + o;
    const double sn = q_.steps.normal, st = q_.steps.tangent;
    int32_t any = 0;
    for (int lane = 0; lane < count; ++lane) {
      lanes_.local[0][lane] = qn[lane * kStep] * sn;
      lanes_.local[1][lane] = qt[lane * kStep] * st;
      lanes_.local[2][lane] = qb[lane * kStep] * st;
      any |= qn[lane * kStep] | qt[lane * kStep] | qb[lane * kStep];
    }
    return any == 0;
  }

  // New vertex `index` on the boundary edge from lattice point (xi, xk) of face f in
  // direction d: the rule over the implicit halfedges.
  void general_vertex(uint32_t f, uint32_t index, int xi, int xk, int d, const Vec3& local) {
    const LatticeHalfedge h = adjacency_.leaving(f, xi, xk, d);
    const LatticeHalfedge t = adjacency_.twin(h);
    const uint32_t x = adjacency_.from_vertex(h), y = adjacency_.to_vertex(h);
    const uint32_t c = butterfly::opposite(adjacency_, h);
    const uint32_t e = LatticeAdjacency::is_valid(t) ? butterfly::opposite(adjacency_, t) : kNone;
    StencilSum sum{coarse_, {}};
    if (rule_.stencil == Stencil::kLinear || (rule_.stencil == Stencil::kLoop && e == kNone)) {
      sum.add(x, 0.5);
      sum.add(y, 0.5);
    } else if (rule_.stencil == Stencil::kLoop) {
      sum.add(x, 0.375);
      sum.add(y, 0.375);
      sum.add(c, 0.125);
      sum.add(e, 0.125);
    } else {
      butterfly::add_butterfly(adjacency_, h, &sum);
    }
    store(index, finish_vertex(rule_, coarse_[x], coarse_[y], coarse_[c],
                               e == kNone ? nullptr : &coarse_[e], sum.p, local));
  }

  void store(uint32_t index, const Vec3& out) {
    finite_ = finite_ && is_finite(out);
    fine_[index] = out;
  }

  // The prediction of the inner edge from lattice point (xi, xk) of face f in direction d
  // (grid cell `at`) that ends at a base vertex or on a boundary side point: x, y, c and d
  // are the grid's; the butterfly's irregular stencil comes from the level's rings, its
  // other cases (a valence-6 base vertex, a boundary near) from the implicit halfedges.
  Vec3 special_prediction(uint32_t f, int xi, int xk, int d, int at) {
    const uint32_t* g = grid_.data() + at;
    StencilSum sum{coarse_, {}};
    if (rule_.stencil == Stencil::kLinear) {
      sum.add(g[0], 0.5);
      sum.add(g[step_[d]], 0.5);
    } else if (rule_.stencil == Stencil::kLoop) {
      sum.add(g[0], 0.375);
      sum.add(g[step_[d]], 0.375);
      sum.add(g[stencil_[d][kLaneC]], 0.125);
      sum.add(g[stencil_[d][kLaneD]], 0.125);
    } else if (!irregular_corner(g[0], g[step_[d]], &sum)) {
      butterfly::add_butterfly(adjacency_, adjacency_.leaving(f, xi, xk, d), &sum);
    }
    return sum.p;
  }

  // The butterfly at an irregular inner base vertex x or y of a face without boundary
  // sides, into sum: the same terms in the same order as butterfly::add_butterfly (every
  // point involved is inner). False (nothing added): not such an edge.
  bool irregular_corner(uint32_t x, uint32_t y, StencilSum* sum) const {
    if (boundary_side_[0] | boundary_side_[1] | boundary_side_[2]) return false;
    const uint32_t bases = layout_.base_vertex_count();
    const bool x_base = x < bases, y_base = y < bases;
    if ((x_base && !rings_.has_ring(x)) || (y_base && !rings_.has_ring(y))) return false;
    const uint32_t ka = x_base ? layout_.base_valence(x) : 6;
    const uint32_t kb = y_base ? layout_.base_valence(y) : 6;
    if (ka == 6 && kb == 6) return false;  // the regular stencil: its wings leave the grid
    if (ka != 6 && kb != 6) {
      butterfly::add_irregular(rings_, rings_.leaving(x, y), ka, 0.5, sum);
      butterfly::add_irregular(rings_, rings_.leaving(y, x), kb, 0.5, sum);
    } else if (ka != 6) {
      butterfly::add_irregular(rings_, rings_.leaving(x, y), ka, 1.0, sum);
    } else {
      butterfly::add_irregular(rings_, rings_.leaving(y, x), kb, 1.0, sum);
    }
    return true;
  }

  const SemiRegularLayout& layout_;
  const LaneRule rule_;
  const CornerRings& rings_;
  const int coarse_level_;
  const uint32_t n_, stride_, coarse_count_;
  const Vec3* coarse_;
  const LevelCoefficients q_;
  Vec3* fine_;
  LatticeAdjacency adjacency_;
  std::vector<uint32_t> grid_;        // coarse vertex of each padded lattice cell
  std::vector<uint32_t> lattice_;     // face_lattice's output, copied into grid_
  std::vector<uint8_t> special_;      // 1: a base vertex or on a boundary side (or no point)
  int step_[6] = {0, 0, 0, 0, 0, 0};  // cell offset of each lattice direction
  bool boundary_side_[3] = {false, false, false};
  int special_sides_ = -1;  // the boundary_side_ bits special_ was computed for
  // grid_'s positions: the x of every cell, then y, then z, each plane padded by pad_ cells.
  std::vector<double> positions_;
  size_t pad_ = 0, plane_ = 0;
  int stencil_[6][kLanePoints] = {};  // cell offsets of a lane's points, per direction
  LaneOutput lanes_;
  int given_lanes_[LaneOutput::kCapacity] = {};  // the lanes of a run with LaneOutput::given
  bool finite_ = true;
};

}  // namespace

bool lattice_synthesis_supports(WaveletTransform transform, WaveletUpdate update) {
  return static_cast<int>(transform) <= static_cast<int>(kLastWaveletTransform) &&
         update == WaveletUpdate::kNone;
}

bool lattice_synthesis_has_threads() { return SEMIWAVE_LATTICE_THREADS != 0; }

Status synthesize_lattice_level(const SemiRegularLayout& layout, WaveletTransform transform,
                                int level, const std::vector<Vec3>& coarse,
                                const LevelCoefficients& coefficients, std::vector<Vec3>* fine,
                                int threads) {
  if (level < 1 || level > layout.levels() || !lattice_synthesis_supports(transform, {})) {
    return Status(StatusCode::kInvalidArgument,
                  "lattice synthesis: level " + std::to_string(level) + " of " +
                      std::to_string(layout.levels()) + ", transform " +
                      std::to_string(static_cast<int>(transform)));
  }
  const uint32_t coarse_count = layout.vertex_count(level - 1);
  if (coarse.size() != coarse_count) {
    return Status(StatusCode::kInvalidArgument,
                  "lattice synthesis of level " + std::to_string(level) + ": got " +
                      std::to_string(coarse.size()) + " coarse positions, expected " +
                      std::to_string(coarse_count));
  }
  // The old vertices keep their positions; the new ones are all written below.
  fine->clear();
  fine->reserve(layout.vertex_count(level));
  fine->insert(fine->end(), coarse.begin(), coarse.end());
  fine->resize(layout.vertex_count(level));
  const LaneRule rule = rule_of(transform);
  const uint32_t faces = layout.base_face_count();
  const auto groups =
      static_cast<uint32_t>(SEMIWAVE_LATTICE_THREADS ? std::clamp<int64_t>(threads, 1, faces) : 1);
  const CornerRings rings(layout, level - 1);
  std::vector<FaceSynthesizer> workers;
  workers.reserve(groups);
  do {  // one per group, at least one
    workers.emplace_back(layout, rule, level, rings, coarse.data(), coefficients, fine->data());
  } while (workers.size() < groups);
  auto first_face = [&](uint32_t g) { return static_cast<uint32_t>(uint64_t{faces} * g / groups); };
#if SEMIWAVE_LATTICE_THREADS
  std::vector<std::thread> pool;
  uint32_t inline_from = 1;  // groups not given a thread run here
  for (uint32_t g = 1; g < groups; ++g, ++inline_from) {
    try {
      pool.emplace_back([&, g] { workers[g].run(first_face(g), first_face(g + 1)); });
    } catch (...) {  // no thread to be had: the rest runs on this one
      break;
    }
  }
  workers[0].run(first_face(0), first_face(1));
  for (uint32_t g = inline_from; g < groups; ++g) workers[g].run(first_face(g), first_face(g + 1));
  for (std::thread& t : pool) t.join();
#else
  workers[0].run(first_face(0), first_face(groups));
#endif
  for (const FaceSynthesizer& w : workers) {
    if (!w.all_finite()) {
      return Status(StatusCode::kMalformedInput,
                    "coefficients give non-finite positions at level " + std::to_string(level));
    }
  }
  return Status::ok();
}

}  // namespace semiwave
