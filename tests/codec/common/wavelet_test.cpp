#include "codec/common/wavelet.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "codec/common/quantization.h"
#include "tests/support/procedural_meshes.h"

using namespace semiwave;

namespace {

void check_orthonormal(const LocalFrame& f) {
  CHECK(std::fabs(norm(f.normal) - 1) < 1e-12);
  CHECK(std::fabs(norm(f.tangent) - 1) < 1e-12);
  CHECK(std::fabs(norm(f.bitangent) - 1) < 1e-12);
  CHECK(std::fabs(dot(f.normal, f.tangent)) < 1e-12);
  CHECK(std::fabs(dot(f.normal, f.bitangent)) < 1e-12);
  CHECK(std::fabs(dot(f.tangent, f.bitangent)) < 1e-12);
}

SemiRegularHierarchy hierarchy_of(const TriMesh& m, int levels) {
  auto h =
      SemiRegularHierarchy::build(static_cast<uint32_t>(m.positions.size()), m.triangles, levels);
  REQUIRE(h.is_ok());
  return std::move(h).value();
}

}  // namespace

TEST_CASE("local frame: normal from the two faces, tangent along the edge", "[wavelet]") {
  // Two faces folded symmetrically about the x axis: the normal bisects them (+z here).
  const Vec3 x{0, 0, 0}, y{2, 0, 0}, c{1, 1, -0.3}, d{1, -1, -0.3};
  const LocalFrame f = local_frame(x, y, c, &d);
  check_orthonormal(f);
  CHECK(f.normal.z > 0.999999);
  CHECK(f.tangent.x > 0.999999);
  // Boundary edge: the one face decides.
  const LocalFrame b = local_frame(x, y, Vec3{1, 1, 0}, nullptr);
  check_orthonormal(b);
  CHECK(b.normal.z == 1.0);
  // Round trip through the frame.
  const Vec3 w{0.3, -1.2, 2.5};
  const Vec3 back = to_world(f, to_local(f, w));
  CHECK(distance(back, w) < 1e-15);
}

TEST_CASE("local frame: degenerate input falls back to an orthonormal frame", "[wavelet]") {
  const Vec3 o{0, 0, 0}, e{1, 0, 0};
  // Collinear faces (zero normals), a zero-length edge, everything coincident, a fold.
  const Vec3 collinear_c{2, 0, 0}, collinear_d{-1, 0, 0};
  check_orthonormal(local_frame(o, e, collinear_c, &collinear_d));
  check_orthonormal(local_frame(o, o, Vec3{0, 1, 0}, nullptr));
  check_orthonormal(local_frame(o, o, o, &o));
  const Vec3 up{0.5, 1, 0}, same_side{0.5, 1, 1e-30};  // the twin face folded onto the first
  check_orthonormal(local_frame(o, e, up, &same_side));
  // Deterministic: the same input gives bitwise the same frame.
  const LocalFrame a = local_frame(o, o, o, &o), b = local_frame(o, o, o, &o);
  CHECK(a.normal == b.normal);
  CHECK(a.tangent == b.tangent);
}

TEST_CASE("prediction stencils are affine: weights sum to one", "[wavelet]") {
  for (const TriMesh& base : {test::icosphere(0), test::torus(6, 4), test::planar_grid(3, 2)}) {
    const SemiRegularHierarchy h = hierarchy_of(base, 3);
    for (WaveletTransform t :
         {WaveletTransform::kLinear, WaveletTransform::kLoop, WaveletTransform::kButterfly}) {
      for (int j = 1; j <= 3; ++j) {
        auto s = build_level_stencil(t, h, j);
        REQUIRE(s.is_ok());
        const LevelStencil& st = s.value();
        REQUIRE(st.predict_offsets.size() == st.new_count() + 1);
        for (uint32_t o = 0; o < st.new_count(); ++o) {
          double sum = 0;
          for (uint32_t i = st.predict_offsets[o]; i < st.predict_offsets[o + 1]; ++i) {
            REQUIRE(st.predict_vertices[i] < st.coarse_count);
            sum += st.predict_weights[i];
            if (t != WaveletTransform::kButterfly) CHECK(st.predict_weights[i] > 0);
          }
          CHECK(std::fabs(sum - 1.0) < 1e-12);
        }
        // Every new vertex feeds the update of both parents.
        CHECK(st.update_details.size() == 2 * size_t{st.new_count()});
      }
    }
  }
}

TEST_CASE("Loop vertex rule lists: interior vertices take their ring, boundary ones two",
          "[wavelet]") {
  const TriMesh base = test::planar_grid(3, 3);  // 4 x 4 vertices, 12 on the boundary
  const SemiRegularHierarchy h = hierarchy_of(base, 2);
  for (int j = 1; j <= 2; ++j) {
    auto s = build_level_stencil(WaveletTransform::kLoop, h, j, WaveletUpdate::kLoopVertex);
    REQUIRE(s.is_ok());
    const LevelStencil& st = s.value();
    REQUIRE(st.vertex_weights.size() == st.coarse_count);
    REQUIRE(st.vertex_offsets.size() == st.coarse_count + 1);
    size_t boundary = 0;
    for (uint32_t e = 0; e < st.coarse_count; ++e) {
      const uint32_t first = st.vertex_offsets[e], last = st.vertex_offsets[e + 1];
      const uint32_t edges = st.update_offsets[e + 1] - st.update_offsets[e];
      for (uint32_t i = first; i + 1 < last; ++i)
        CHECK(st.vertex_details[i] < st.vertex_details[i + 1]);  // increasing o
      if (last - first == 2 && st.vertex_weights[e] == 0.25) {
        ++boundary;
        for (uint32_t i = first; i < last; ++i)
          CHECK(st.frame_vertices[st.vertex_details[i]][3] == LevelStencil::kNone);
      } else {
        CHECK(last - first == edges);
        CHECK(st.vertex_weights[e] == loop_vertex_weight(edges));
      }
    }
    // Boundary vertices of level j-1: 12 * 2^(j-1).
    CHECK(boundary == (size_t{12} << (j - 1)));
  }
  // Only built for that update (decoder memory); a stencil without them is refused.
  auto loop = build_level_stencil(WaveletTransform::kLoop, h, 1);
  REQUIRE(loop.is_ok());
  CHECK(loop.value().vertex_weights.empty());
  std::vector<Vec3> fine;
  const std::vector<Vec3> zero(loop.value().new_count());
  CHECK(synthesize_level(loop.value(), WaveletUpdate::kLoopVertex, base.positions, zero, &fine)
            .code() == StatusCode::kInvalidArgument);
  CHECK(build_level_stencil(WaveletTransform::kLinear, h, 1, WaveletUpdate::kLoopVertex)
            .status()
            .code() == StatusCode::kInvalidArgument);
}

TEST_CASE("butterfly reproduces planar geometry on a regular grid interior", "[wavelet]") {
  // On a flat uniform grid every interior regular stencil is exact (linear precision): the
  // prediction of an edge away from the border is the edge midpoint.
  const TriMesh base = test::planar_grid(8, 8);
  const SemiRegularHierarchy h = hierarchy_of(base, 1);
  auto s = build_level_stencil(WaveletTransform::kButterfly, h, 1);
  REQUIRE(s.is_ok());
  std::vector<Vec3> fine;
  const std::vector<Vec3> zero(s.value().new_count());
  REQUIRE(synthesize_level(s.value(), WaveletUpdate::kNone, base.positions, zero, &fine).is_ok());
  int regular = 0;
  for (uint32_t o = 0; o < s.value().new_count(); ++o) {
    const auto [a, b] = h.parents(1)[o];
    const Vec3 mid = 0.5 * (base.positions[a] + base.positions[b]);
    if (s.value().predict_offsets[o + 1] - s.value().predict_offsets[o] ==
        8) {  // a, b, c, d + 4 wings
      ++regular;
      CHECK(distance(fine[h.vertex_count(0) + o], mid) < 1e-15);
    }
  }
  CHECK(regular > 100);
}

TEST_CASE("synthesis refuses inconsistent sizes and unknown rules", "[wavelet]") {
  const TriMesh base = test::icosphere(0);
  const SemiRegularHierarchy h = hierarchy_of(base, 1);
  std::vector<Vec3> fine;
  const std::vector<Vec3> too_few(3);
  CHECK(synthesize_level(WaveletTransform::kLoop, h, 1, base.positions, too_few, &fine).code() ==
        StatusCode::kInvalidArgument);
  CHECK(!build_level_stencil(WaveletTransform::kLoop, h, 2).is_ok());
  CHECK(!build_level_stencil(static_cast<WaveletTransform>(7), h, 1).is_ok());
  const std::vector<Vec3> details(h.vertex_count(1) - h.vertex_count(0));
  CHECK(synthesize_level(WaveletTransform::kLoop, h, 1, base.positions, details, &fine,
                         static_cast<WaveletUpdate>(9))
            .code() == StatusCode::kInvalidArgument);
}

TEST_CASE("dequantization: q * step per component, validated input", "[wavelet]") {
  QuantizedLevel q;
  q.steps = {0.5, 2.0};
  q.normal = {1, -3};
  q.tangent = {0, 4};
  q.bitangent = {-1, 2};
  std::vector<Vec3> d;
  REQUIRE(dequantize_level(q, &d).is_ok());
  REQUIRE(d.size() == 2);
  CHECK(d[0] == Vec3{0.5, 0, -2});
  CHECK(d[1] == Vec3{-1.5, 8, 4});
  q.bitangent.pop_back();
  CHECK(dequantize_level(q, &d).code() == StatusCode::kInvalidArgument);
  q.bitangent.push_back(0);
  q.steps.tangent = std::numeric_limits<double>::quiet_NaN();
  CHECK(!dequantize_level(q, &d).is_ok());
  q.steps = {0.0, 1.0};
  CHECK(!dequantize_level(q, &d).is_ok());
}
