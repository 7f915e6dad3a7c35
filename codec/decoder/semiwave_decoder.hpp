// Thin C++ wrapper over the C API (semiwave_decoder.h): RAII ownership and std::vector
// outputs. Same promises and costs as the C calls it forwards to.
#pragma once

#include <cstdint>
#include <new>
#include <string>
#include <vector>

#include "codec/decoder/semiwave_decoder.h"

namespace semiwave {

class Decoder {
 public:
  explicit Decoder(const swv_limits* limits = nullptr) : d_(swv_decoder_create(limits)) {
    if (d_ == nullptr) throw std::bad_alloc();
  }
  ~Decoder() { swv_decoder_destroy(d_); }
  Decoder(const Decoder&) = delete;
  Decoder& operator=(const Decoder&) = delete;

  swv_status feed(const uint8_t* data, size_t size) { return swv_decoder_feed(d_, data, size); }
  swv_status feed(const std::vector<uint8_t>& bytes) { return feed(bytes.data(), bytes.size()); }
  swv_status finish() { return swv_decoder_finish(d_); }
  swv_status set_threads(int threads) { return swv_decoder_set_threads(d_, threads); }
  int levels_ready() const { return swv_decoder_levels_ready(d_); }
  int level_count() const { return swv_decoder_level_count(d_); }
  bool complete() const { return swv_decoder_complete(d_) != 0; }
  swv_status error() const { return swv_decoder_error(d_); }
  std::string error_message() const { return swv_decoder_error_message(d_); }

  // Level `level` as flat xyz positions and 3 indices per triangle (cleared on failure).
  template <typename Real>
  swv_status mesh(int level, std::vector<Real>* positions, std::vector<uint32_t>* indices) const {
    return get_mesh(false, level, positions, indices);
  }
  // Any level 0..J, the missing coefficients taken as zero (swv_decoder_predicted_mesh).
  template <typename Real>
  swv_status predicted_mesh(int level, std::vector<Real>* positions,
                            std::vector<uint32_t>* indices) const {
    return get_mesh(true, level, positions, indices);
  }

  // The adaptive mesh (swv_decoder_adaptive_mesh), cleared on failure.
  template <typename Real>
  swv_status adaptive_mesh(std::vector<Real>* positions, std::vector<uint32_t>* indices) const {
    size_t v = 0, t = 0;
    swv_status s = adaptive(static_cast<Real*>(nullptr), 0, nullptr, 0, &v, &t);
    if (s != SWV_OK) return s;
    positions->resize(3 * v);
    indices->resize(3 * t);
    s = adaptive(positions->data(), v, indices->data(), 3 * t, nullptr, nullptr);
    if (s != SWV_OK) {
      positions->clear();
      indices->clear();
    }
    return s;
  }

  // Region streams (swv_decoder_region_index and the calls after it).
  swv_status region_index(swv_region_index_info* info) const {
    return swv_decoder_region_index(d_, info);
  }
  swv_status region(uint32_t i, swv_region_info* info) const {
    return swv_decoder_region(d_, i, info);
  }
  swv_status indexed_chunk(uint32_t i, swv_indexed_chunk* info) const {
    return swv_decoder_indexed_chunk(d_, i, info);
  }
  swv_status skip_to(uint64_t offset) { return swv_decoder_skip_to(d_, offset); }

  const swv_decoder* get() const { return d_; }

 private:
  template <typename Real>
  swv_status get_mesh(bool predicted, int level, std::vector<Real>* positions,
                      std::vector<uint32_t>* indices) const {
    size_t v = 0, t = 0;
    swv_status s = call(predicted, level, static_cast<Real*>(nullptr), 0, nullptr, 0, &v, &t);
    if (s != SWV_OK) return s;
    positions->resize(3 * v);
    indices->resize(3 * t);
    s = call(predicted, level, positions->data(), v, indices->data(), 3 * t, nullptr, nullptr);
    if (s != SWV_OK) {
      positions->clear();
      indices->clear();
    }
    return s;
  }
  swv_status call(bool predicted, int level, float* p, size_t vc, uint32_t* i, size_t ic, size_t* v,
                  size_t* t) const {
    return predicted ? swv_decoder_predicted_mesh(d_, level, p, vc, i, ic, v, t)
                     : swv_decoder_mesh(d_, level, p, vc, i, ic, v, t);
  }
  swv_status call(bool predicted, int level, double* p, size_t vc, uint32_t* i, size_t ic,
                  size_t* v, size_t* t) const {
    return predicted ? swv_decoder_predicted_mesh_double(d_, level, p, vc, i, ic, v, t)
                     : swv_decoder_mesh_double(d_, level, p, vc, i, ic, v, t);
  }

  swv_status adaptive(float* p, size_t vc, uint32_t* i, size_t ic, size_t* v, size_t* t) const {
    return swv_decoder_adaptive_mesh(d_, p, vc, i, ic, v, t);
  }
  swv_status adaptive(double* p, size_t vc, uint32_t* i, size_t ic, size_t* v, size_t* t) const {
    return swv_decoder_adaptive_mesh_double(d_, p, vc, i, ic, v, t);
  }

  swv_decoder* d_;
};

}  // namespace semiwave
