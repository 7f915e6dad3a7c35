// The baselines of the rate-distortion suite (issue #8): what a user would pick instead.
#include <chrono>
#include <map>
#include <string>
#include <utility>

#include "codec/encoder/rd/draco_coder.h"
#include "codec/encoder/rd/rd_codec.h"

namespace semiwave::rd {
namespace {

// Draco round trip: the decoded state, timed on the decoder alone.
Result<DecodedState> draco_round_trip(const TriMesh& mesh, int bits) {
  DracoSettings settings;
  settings.quantization_bits = bits;
  auto encoded = draco_encode(mesh, settings);
  if (!encoded.is_ok()) return encoded.status();
  const auto start = std::chrono::steady_clock::now();
  auto decoded = draco_decode(encoded.value());
  const auto stop = std::chrono::steady_clock::now();
  if (!decoded.is_ok()) return decoded.status();
  DecodedState state;
  state.bytes = encoded.value().size();
  state.mesh = std::move(decoded).value();
  state.decode_seconds = std::chrono::duration<double>(stop - start).count();
  return state;
}

size_t target_vertices(const TriMesh& input, int denominator) {
  return std::max<size_t>(4, input.positions.size() / static_cast<size_t>(denominator));
}

std::string fraction_name(int denominator) {
  return denominator == 1 ? std::string("1/1") : "1/" + std::to_string(denominator);
}

class DracoCodec : public RdCodec {
 public:
  explicit DracoCodec(std::vector<int> bits) : bits_(std::move(bits)) {}
  std::string name() const override { return "draco"; }
  Status run(const TriMesh& input, const StateSink& sink) const override {
    for (int b : bits_) {
      auto state = draco_round_trip(input, b);
      if (!state.is_ok()) return state.status();
      state.value().setting = "q" + std::to_string(b);
      sink(std::move(state).value());
    }
    return Status::ok();
  }

 private:
  std::vector<int> bits_;
};

class SimplifyDracoCodec : public RdCodec {
 public:
  SimplifyDracoCodec(Simplifier simplifier, std::vector<int> denominators, std::vector<int> bits)
      : simplifier_(simplifier), denominators_(std::move(denominators)), bits_(std::move(bits)) {}
  std::string name() const override {
    return std::string("simplify+draco[") + simplifier_name(simplifier_) + "]";
  }
  Status run(const TriMesh& input, const StateSink& sink) const override {
    for (int d : denominators_) {
      auto simplified = simplify(input, target_vertices(input, d), simplifier_);
      if (!simplified.is_ok()) return simplified.status();
      for (int b : bits_) {
        auto state = draco_round_trip(simplified.value(), b);
        if (!state.is_ok()) return state.status();
        state.value().setting = fraction_name(d) + " q" + std::to_string(b);
        sink(std::move(state).value());
      }
    }
    return Status::ok();
  }

 private:
  Simplifier simplifier_;
  std::vector<int> denominators_, bits_;
};

class DracoLodCodec : public RdCodec {
 public:
  DracoLodCodec(Simplifier simplifier, int coarsest, std::vector<int> spacings,
                std::vector<int> bits)
      : simplifier_(simplifier),
        coarsest_(coarsest),
        spacings_(std::move(spacings)),
        bits_(std::move(bits)) {}
  std::string name() const override {
    return std::string("draco-lod[") + simplifier_name(simplifier_) + "]";
  }
  Status run(const TriMesh& input, const StateSink& sink) const override {
    if (coarsest_ < 1) return Status(StatusCode::kInvalidArgument, "LOD chain: coarsest < 1");
    // Levels do not depend on the quantization, and the chains share them: simplify once each.
    std::map<int, TriMesh> levels;
    for (int spacing : spacings_) {
      if (spacing < 2) return Status(StatusCode::kInvalidArgument, "LOD chain: spacing < 2");
      for (int d = coarsest_; d >= 1; d /= spacing) {
        if (levels.count(d)) continue;
        auto simplified = simplify(input, target_vertices(input, d), simplifier_);
        if (!simplified.is_ok()) return simplified.status();
        levels.emplace(d, std::move(simplified).value());
      }
    }
    for (int spacing : spacings_) {
      for (int b : bits_) {
        uint64_t cumulative = 0;
        int level = 0;
        for (int d = coarsest_; d >= 1; d /= spacing) {
          auto state = draco_round_trip(levels.at(d), b);
          if (!state.is_ok()) return state.status();
          cumulative += state.value().bytes;
          state.value().bytes = cumulative;
          state.value().level = level++;
          state.value().setting = "x" + std::to_string(spacing) + " q" + std::to_string(b);
          sink(std::move(state).value());
        }
      }
    }
    return Status::ok();
  }

 private:
  Simplifier simplifier_;
  int coarsest_;
  std::vector<int> spacings_, bits_;
};

}  // namespace

std::unique_ptr<RdCodec> make_draco_codec(std::vector<int> bits) {
  return std::make_unique<DracoCodec>(std::move(bits));
}

std::unique_ptr<RdCodec> make_simplify_draco_codec(Simplifier simplifier,
                                                   std::vector<int> denominators,
                                                   std::vector<int> bits) {
  return std::make_unique<SimplifyDracoCodec>(simplifier, std::move(denominators), std::move(bits));
}

std::unique_ptr<RdCodec> make_draco_lod_codec(Simplifier simplifier, int coarsest,
                                              std::vector<int> spacings, std::vector<int> bits) {
  return std::make_unique<DracoLodCodec>(simplifier, coarsest, std::move(spacings),
                                         std::move(bits));
}

}  // namespace semiwave::rd
