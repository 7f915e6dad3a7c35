#include "codec/common/lattice_synthesis.h"

#include <algorithm>
#include <string>
#include <utility>

#include "codec/common/butterfly_stencil.h"
#include "codec/common/lattice_adjacency.h"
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
// Lattice directions in counter-clockwise order; the triangle left of x -> x + kDir[d] has
// its third vertex at x + kDir[d + 1], the one on the right at x + kDir[d - 1].
constexpr int kDir[6][2] = {{1, 0}, {0, 1}, {-1, 1}, {-1, 0}, {0, -1}, {1, -1}};

enum class Rule { kLinear, kLoop, kButterfly };

struct Plan {
  Rule rule = Rule::kLinear;
  bool normal_part = false;  // butterfly-normal: midpoint + normal part of the offset
  bool crease = false;       // crease transforms: midpoint on crease edges
};

Plan plan_of(WaveletTransform t) {
  Plan p;
  switch (t) {
    case WaveletTransform::kLinear:
      break;
    case WaveletTransform::kLoop:
      p.rule = Rule::kLoop;
      break;
    case WaveletTransform::kLoopCrease:
      p.rule = Rule::kLoop;
      p.crease = true;
      break;
    case WaveletTransform::kButterfly:
      p.rule = Rule::kButterfly;
      break;
    case WaveletTransform::kButterflyNormal:
      p.rule = Rule::kButterfly;
      p.normal_part = true;
      break;
    case WaveletTransform::kButterflyNormalCrease:
      p.rule = Rule::kButterfly;
      p.normal_part = true;
      p.crease = true;
      break;
  }
  return p;
}

// Stencil terms of one new vertex on the general path, in emission order. Its capacity is
// reserved up front (the largest stencil the base's valences allow), so worker threads
// never allocate.
struct TermList {
  std::vector<std::pair<uint32_t, double>> terms;
  void add(uint32_t v, double w) { terms.emplace_back(v, w); }
};

// The new vertices of a range of base faces at one level. One per thread, each on its own
// cache lines (the workers sit side by side in a vector).
class alignas(64) FaceSynthesizer {
 public:
  FaceSynthesizer(const SemiRegularLayout& layout, const Plan& plan, int level, const Vec3* coarse,
                  const LevelCoefficients& coefficients, Vec3* fine)
      : layout_(layout),
        plan_(plan),
        rule_{plan.normal_part, plan.crease},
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
    lattice_.resize(size_t{n_ + 1} * (n_ + 2) / 2);
    for (int d = 0; d < 6; ++d) step_[d] = kDir[d][1] * int(stride_) + kDir[d][0];
    uint32_t max_valence = 6;
    for (uint32_t v = 0; v < layout.base_vertex_count(); ++v)
      max_valence = std::max(max_valence, layout.base_valence(v));
    fallback_.terms.reserve(2 * (size_t{max_valence} + 1) + 16);
  }

  void run(uint32_t first_face, uint32_t last_face) {
    for (uint32_t f = first_face; f < last_face; ++f) run_face(f);
    flush();
  }
  bool all_finite() const { return finite_; }

 private:
  int offset(int i, int k) const { return (k + 1) * int(stride_) + (i + 1); }
  uint32_t& cell(int i, int k) { return grid_[offset(i, k)]; }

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
      for (int i = 0; i + k <= n; ++i) {
        cell(i, k) = *from++;
        special_[offset(i, k)] = is_special(i, k) ? 1 : 0;
      }
    }
    for (uint32_t s = 0; s < 3; ++s) {
      if (boundary_side_[s]) continue;
      for (int p = 0; p < n; ++p) {
        // The side's lattice edge at parameter p, as a halfedge of face f, and its twin.
        LatticeHalfedge h = s == 0   ? adjacency_.leaving(f, p, 0, 0)
                            : s == 1 ? adjacency_.leaving(f, n - p, p, 2)
                                     : adjacency_.leaving(f, 0, n - p, 4);
        const uint32_t ghost = butterfly::opposite(adjacency_, adjacency_.twin(h));
        if (s == 0) cell(p + 1, -1) = ghost;
        if (s == 1) cell(n - p, p + 1) = ghost;
        if (s == 2) cell(-1, n - p) = ghost;
      }
    }
  }

  void run_face(uint32_t f) {
    fill_grid(f);
    const int n = static_cast<int>(n_);
    // Edge vertices of the sides whose canonical halfedge is this face's.
    for (uint32_t s = 0; s < 3; ++s) {
      if (!layout_.is_canonical(3 * f + s)) continue;
      const uint32_t first = coarse_count_ + layout_.base_edge(3 * f + s) * n_;
      for (int m = 0; m < n; ++m) {
        if (s == 0) new_vertex(f, first + m, m, 0, 0);
        if (s == 1) new_vertex(f, first + m, n - m, m, 2);
        if (s == 2) new_vertex(f, first + m, 0, n - m, 4);
      }
    }
    // Interior vertices in the spec's row-major order.
    uint32_t index = layout_.first_interior_vertex(coarse_level_ + 1, f);
    const int fine_n = 2 * n;
    for (int k = 1; k + 1 < fine_n; ++k) {
      for (int i = 1; i + k < fine_n; ++i) {
        if (k % 2 == 0) {
          if (i % 2 == 0) continue;  // an old vertex
          new_vertex(f, index++, (i - 1) / 2, k / 2, 0);
        } else if (i % 2 == 0) {
          new_vertex(f, index++, i / 2, (k - 1) / 2, 1);
        } else {
          new_vertex(f, index++, (i + 1) / 2, (k - 1) / 2, 2);
        }
      }
    }
  }

  // New vertex `index` on the coarse edge from lattice point (xi, xk) of face f in
  // direction d (its parents in the hierarchy's order; the triangle on the left is f's).
  void new_vertex(uint32_t f, uint32_t index, int xi, int xk, int d) {
    const uint32_t* g = grid_.data();
    const int at_x = offset(xi, xk), at_y = at_x + step_[d];
    const int left = step_[(d + 1) % 6], right = step_[(d + 5) % 6];
    uint32_t x, y, c, e;  // e: the twin face's third vertex (d in the spec)
    const bool flat = (special_[at_x] | special_[at_y]) == 0;
    if (flat) {
      x = g[at_x];
      y = g[at_y];
      c = g[at_x + left];
      e = g[at_x + right];
    } else {
      const LatticeHalfedge h = adjacency_.leaving(f, xi, xk, d);
      const LatticeHalfedge t = adjacency_.twin(h);
      x = adjacency_.from_vertex(h);
      y = adjacency_.to_vertex(h);
      c = butterfly::opposite(adjacency_, h);
      e = LatticeAdjacency::is_valid(t) ? butterfly::opposite(adjacency_, t) : kNone;
    }
    const Vec3& px = coarse_[x];
    const Vec3& py = coarse_[y];
    const Vec3& pc = coarse_[c];
    const uint32_t o = index - coarse_count_;
    Vec3 local;
    if (q_.normal != nullptr) {
      local = {q_.normal[o] * q_.steps.normal, q_.tangent[o] * q_.steps.tangent,
               q_.bitangent[o] * q_.steps.tangent};
    }
    if (e == kNone) {  // boundary edge: no second face, the scalar frame
      const Vec3 p = general_prediction(f, xi, xk, d, x, y, c, e);
      store(index, finish_vertex(rule_, px, py, pc, nullptr, p, local));
      return;
    }
    const Vec3& pe = coarse_[e];
    const Vec3 p =
        flat ? flat_prediction(at_x, d, px, py, pc, pe) : general_prediction(f, xi, xk, d, x, y, c, e);
    batch_.push(index, px, py, pc, pe, p, local);
    if (batch_.full()) flush();
  }

  // The batched vertices finished in lanes; the lanes finish_batch flags, one by one.
  void flush() {
    finish_batch(rule_, &batch_);
    const VertexBatch& b = batch_;
    for (int i = 0; i < b.count; ++i) {
      if (b.ok[i] != 0.0) {
        store(b.index[i], VertexBatch::get(b.out, i));
      } else {
        const Vec3 pd = VertexBatch::get(b.d, i);
        store(b.index[i],
              finish_vertex(rule_, VertexBatch::get(b.x, i), VertexBatch::get(b.y, i),
                            VertexBatch::get(b.c, i), &pd, VertexBatch::get(b.p, i),
                            VertexBatch::get(b.local, i)));
      }
    }
    batch_.count = 0;
  }

  void store(uint32_t index, const Vec3& out) {
    finite_ = finite_ && is_finite(out);
    fine_[index] = out;
  }

  // Both ends regular and inner: the rule's stencil from the grid, terms in the spec's
  // order (P = 0; P += w_i v_i).
  Vec3 flat_prediction(int at_x, int d, const Vec3& px, const Vec3& py, const Vec3& pc,
                       const Vec3& pe) const {
    Vec3 p;
    if (plan_.rule == Rule::kLinear) {
      p += 0.5 * px;
      p += 0.5 * py;
      return p;
    }
    if (plan_.rule == Rule::kLoop) {
      p += 0.375 * px;
      p += 0.375 * py;
      p += 0.125 * pc;
      p += 0.125 * pe;
      return p;
    }
    const uint32_t* g = grid_.data();
    const int dir = step_[d], left = step_[(d + 1) % 6], right = step_[(d + 5) % 6];
    const Vec3& w1 = coarse_[g[at_x + dir + left]];          // across y-c
    const Vec3& w2 = coarse_[g[at_x + step_[(d + 2) % 6]]];  // across c-x
    const Vec3& w3 = coarse_[g[at_x + step_[(d + 4) % 6]]];  // across x-d
    const Vec3& w4 = coarse_[g[at_x + dir + right]];         // across d-y
    p += 0.5 * px;
    p += 0.5 * py;
    p += 0.125 * pc;
    p += 0.125 * pe;
    p += (-1.0 / 16.0) * w1;
    p += (-1.0 / 16.0) * w2;
    p += (-1.0 / 16.0) * w3;
    p += (-1.0 / 16.0) * w4;
    return p;
  }

  // Near a base vertex or the boundary: the rule over the implicit halfedges.
  Vec3 general_prediction(uint32_t f, int xi, int xk, int d, uint32_t x, uint32_t y, uint32_t c,
                          uint32_t e) {
    std::vector<std::pair<uint32_t, double>>& terms = fallback_.terms;
    terms.clear();
    if (plan_.rule == Rule::kLinear || (plan_.rule == Rule::kLoop && e == kNone)) {
      fallback_.add(x, 0.5);
      fallback_.add(y, 0.5);
    } else if (plan_.rule == Rule::kLoop) {
      fallback_.add(x, 0.375);
      fallback_.add(y, 0.375);
      fallback_.add(c, 0.125);
      fallback_.add(e, 0.125);
    } else {
      butterfly::add_butterfly(adjacency_, adjacency_.leaving(f, xi, xk, d), &fallback_);
    }
    Vec3 p;
    for (const auto& [v, w] : terms) p += w * coarse_[v];
    return p;
  }

  const SemiRegularLayout& layout_;
  const Plan plan_;
  const FinishRule rule_;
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
  TermList fallback_;
  VertexBatch batch_;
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
  fine->resize(layout.vertex_count(level));
  std::copy(coarse.begin(), coarse.end(), fine->begin());
  const Plan plan = plan_of(transform);
  const uint32_t faces = layout.base_face_count();
  const auto groups =
      static_cast<uint32_t>(SEMIWAVE_LATTICE_THREADS ? std::clamp<int64_t>(threads, 1, faces) : 1);
  std::vector<FaceSynthesizer> workers;
  workers.reserve(groups);
  do {  // one per group, at least one
    workers.emplace_back(layout, plan, level, coarse.data(), coefficients, fine->data());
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
