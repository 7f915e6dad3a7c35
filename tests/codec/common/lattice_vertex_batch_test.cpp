// The vectorized lanes against their scalar definition: a lane marked ok holds the bits
// finish_vertex gives (with the stencil summed in the spec's order), on ordinary geometry
// and on the cases where local_frame branches (degenerate and folded faces, tiny, huge and
// non-finite coordinates, crease angles at the threshold), for every rule and any step.
#include "codec/common/lattice_vertex_batch.h"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace semiwave;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

// One lane's points in LanePoint order.
using Stencil = std::array<Vec3, kLanePoints>;

Vec3 scalar_prediction(LaneRule::Stencil rule, const Stencil& s) {
  Vec3 p;
  if (rule == LaneRule::Stencil::kLinear) {
    p += 0.5 * s[kLaneX];
    p += 0.5 * s[kLaneY];
  } else if (rule == LaneRule::Stencil::kLoop) {
    p += 0.375 * s[kLaneX];
    p += 0.375 * s[kLaneY];
    p += 0.125 * s[kLaneC];
    p += 0.125 * s[kLaneD];
  } else {
    const double w[kLanePoints] = {0.5,       0.5,       0.125,     0.125,
                                   -1.0 / 16, -1.0 / 16, -1.0 / 16, -1.0 / 16};
    for (int k = 0; k < kLanePoints; ++k) p += w[k] * s[k];
  }
  return p;
}

// A planar-ish butterfly around edge x -> y, scaled and shifted.
Stencil ordinary(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const Vec3 base[kLanePoints] = {{0, 0, 0},     {1, 0, 0},      {0.5, 0.9, 0},   {0.5, -0.9, 0},
                                  {1.5, 0.9, 0}, {-0.5, 0.9, 0}, {-0.5, -0.9, 0}, {1.5, -0.9, 0}};
  Stencil s;
  for (int k = 0; k < kLanePoints; ++k) {
    s[k] = scale * (base[k] + Vec3{u(rng), u(rng), u(rng)});
  }
  return s;
}

// The inputs where local_frame or the crease test branch, or sit at their thresholds, and
// whether the lanes must leave them to finish_vertex (a frame input non-finite, a zero edge,
// a zero face normal, normals that cancel). (The tangent threshold needs a normal along the
// edge, which two faces on the edge cannot give short of rounding.)
struct Awkward {
  std::vector<Stencil> cases;
  std::vector<bool> must_redo;
  void add(const Stencil& s, bool redo) {
    cases.push_back(s);
    must_redo.push_back(redo);
  }
};

Awkward awkward(std::mt19937& rng) {
  Awkward out;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Stencil s = ordinary(rng, 1.0);
  Stencil t = s;
  t[kLaneC] = 0.5 * (t[kLaneX] + t[kLaneY]);  // degenerate left face (up to rounding)
  out.add(t, false);
  t = s;
  t[kLaneC] = t[kLaneX];  // degenerate left face, exactly
  out.add(t, true);
  t = s;
  t[kLaneD] = t[kLaneC];  // folded pair: the normals cancel
  out.add(t, true);
  t = s;
  t[kLaneY] = t[kLaneX];  // zero edge
  out.add(t, true);
  for (double angle : {44.0, 45.0, 45.0000001, 46.0, 90.0, 170.0}) {
    // Dihedral angles at the crease threshold.
    const double a = angle * 3.14159265358979323846 / 180.0;
    t = s;
    t[kLaneX] = {0, 0, 0};
    t[kLaneY] = {1, 0, 0};
    t[kLaneC] = {0.5, 1, 0};
    t[kLaneD] = {0.5, -std::cos(a), std::sin(a)};
    out.add(t, false);
  }
  for (double scale : {1e-160, 1e-200, 1e-300, 1e150, 1e300}) out.add(ordinary(rng, scale), false);
  for (double bad : {inf, -inf, nan}) {
    for (int k = 0; k < kLanePoints; ++k) {
      t = s;
      t[k].y = bad;
      out.add(t, k <= kLaneD);
    }
  }
  return out;
}

// Runs `cases` as lanes of runs with the given cell step and checks every ok lane.
// Returns which lanes were ok.
// With `given`, every third lane takes a prediction of its own (LaneOutput::given); with
// `zero_detail` (LaneRun::zero_detail) every local must be +-0.
std::vector<bool> check_lanes(const LaneRule& rule, const std::vector<Stencil>& cases,
                              const std::vector<Vec3>& locals, int step, bool given = false,
                              bool zero_detail = false) {
  const int lanes = LaneOutput::kCapacity;
  std::vector<bool> ok(cases.size(), false);
  for (size_t first = 0; first < cases.size(); first += lanes) {
    const int count = static_cast<int>(std::min<size_t>(lanes, cases.size() - first));
    // Points in cells: lane i's point k at cell i * step + k * (lanes * step).
    const int span = lanes * step;
    const size_t cells = static_cast<size_t>(span) * kLanePoints;
    std::vector<double> positions(3 * cells, 0.0);
    LaneRun run;
    run.positions = positions.data();
    run.cells = cells;
    run.first = 0;
    run.step = step;
    run.count = count;
    run.given = given;
    run.zero_detail = zero_detail;
    for (int k = 0; k < kLanePoints; ++k) run.offset[k] = k * span;
    LaneOutput out;
    const auto given_p = [&](int i) {
      return scalar_prediction(rule.stencil, cases[first + i]) + Vec3{0.25, -0.125, 1.0 / 3};
    };
    const auto is_given = [&](int i) { return given && (first + i) % 3 == 0; };
    for (int i = 0; i < count; ++i) {
      const Stencil& s = cases[first + i];
      for (int k = 0; k < kLanePoints; ++k) {
        const size_t cell = static_cast<size_t>(i * step + k * span);
        positions[cell] = s[k].x;
        positions[cells + cell] = s[k].y;
        positions[2 * cells + cell] = s[k].z;
      }
      const Vec3& l = locals[(first + i) % locals.size()];
      out.local[0][i] = l.x;
      out.local[1][i] = l.y;
      out.local[2][i] = l.z;
      if (is_given(i)) {
        const Vec3 p = given_p(i);
        out.p[0][i] = p.x;
        out.p[1][i] = p.y;
        out.p[2][i] = p.z;
        out.given[i] = 1.0;
      }
    }
    finish_run(rule, run, &out);
    for (int i = 0; i < count; ++i) {
      const Stencil& s = cases[first + i];
      const Vec3 p = is_given(i) ? given_p(i) : scalar_prediction(rule.stencil, s);
      INFO("lane " << first + i << " step " << step);
      CHECK(same_bits(LaneOutput::get(out.p, i), p));
      if (out.ok[i] == 0.0) continue;
      ok[first + i] = true;
      const Vec3 expected = finish_vertex(rule, s[kLaneX], s[kLaneY], s[kLaneC], &s[kLaneD], p,
                                          locals[(first + i) % locals.size()]);
      CHECK(same_bits(LaneOutput::get(out.out, i), expected));
      CHECK(is_finite(expected));
    }
  }
  return ok;
}

std::vector<LaneRule> every_rule() {
  using S = LaneRule::Stencil;
  return {{S::kLinear, false, false},    {S::kLoop, false, false},     {S::kLoop, false, true},
          {S::kButterfly, false, false}, {S::kButterfly, true, false}, {S::kButterfly, true, true}};
}

}  // namespace

TEST_CASE("lanes: ok lanes hold finish_vertex's bits on ordinary geometry", "[lattice][lanes]") {
  std::mt19937 rng(7);
  std::vector<Stencil> cases;
  for (int i = 0; i < 203; ++i) cases.push_back(ordinary(rng, i % 2 ? 1.0 : 37.5));
  std::uniform_int_distribution<int> q(-9, 9);
  std::vector<Vec3> locals = {{0, 0, 0}, {-0.0, 0, 0}};
  for (int i = 0; i < 40; ++i) locals.push_back({q(rng) * 0.004, q(rng) * 0.008, q(rng) * 0.008});
  // Zero details (a finest level's usual case): the frame's tangent is skipped. Lanes whose
  // base point has a zero coordinate (the planar stencils below: z = 0) must be redone, as
  // +-0 + 0 would show the tangent's sign.
  const std::vector<Vec3> zeros = {{0, 0, 0}, {-0.0, 0, -0.0}, {0, -0.0, 0}};
  std::vector<Stencil> planar;
  for (int i = 0; i < 64; ++i) {
    Stencil t = ordinary(rng, 1.0);
    for (Vec3& v : t) v.z = 0;
    planar.push_back(t);
  }
  for (const LaneRule& rule : every_rule()) {
    for (int step : {1, 3}) {
      for (bool given : {false, true}) {
        // Ordinary geometry takes the fast path: nearly every lane is ok.
        const std::vector<bool> ok = check_lanes(rule, cases, locals, step, given);
        CHECK(static_cast<size_t>(std::count(ok.begin(), ok.end(), true)) >=
              cases.size() * 95 / 100);
        const std::vector<bool> zero_ok = check_lanes(rule, cases, zeros, step, given, true);
        CHECK(static_cast<size_t>(std::count(zero_ok.begin(), zero_ok.end(), true)) >=
              cases.size() * 95 / 100);
        const std::vector<bool> planar_ok = check_lanes(rule, planar, zeros, step, given, true);
        for (size_t i = 0; i < planar.size(); ++i) {
          // A given prediction has z = 1/3; the other lanes' base points lie in the plane z = 0
          // (butterfly-normal's normal part is 0 there too).
          INFO("planar lane " << i);
          if (!(given && i % 3 == 0)) CHECK(!planar_ok[i]);
        }
      }
    }
  }
}

TEST_CASE("lanes: where local_frame branches, a lane is redone or exact", "[lattice][lanes]") {
  std::mt19937 rng(11);
  const Awkward a = awkward(rng);
  const std::vector<Vec3> locals = {{0.01, -0.02, 0.03}, {0, 0, 0}, {1e300, 1e300, 0}};
  for (const LaneRule& rule : every_rule()) {
    for (bool given : {false, true}) {
      const std::vector<bool> ok = check_lanes(rule, a.cases, locals, 1, given);
      const std::vector<bool> zero_ok = check_lanes(rule, a.cases, {{0, 0, 0}}, 1, given, true);
      for (size_t i = 0; i < a.cases.size(); ++i) {
        INFO("case " << i << (given ? ", given predictions" : ""));
        if (a.must_redo[i]) CHECK(!ok[i]);
        if (a.must_redo[i]) CHECK(!zero_ok[i]);
      }
    }
  }
}
