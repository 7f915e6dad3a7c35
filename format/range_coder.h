// Adaptive binary range coder of format 2.0 (spec/FORMAT-2.md section 5.1): LZMA's carry-less
// scheme (Martin 1979 as LZMA uses it) with 16-bit probabilities adapted after every symbol, at
// a rate that slows from 1/2 to 1/64 as the model sees more symbols.
// The encoder's first output byte is always 0 and is not written; the decoder reads a byte
// past the end as 0 and counts it, so any byte string decodes to some symbols (safe) and a
// caller can check that exactly the coded bytes were consumed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace semiwave::format {

// Probability (of a 0) in units of 2^-16, adapted after every symbol. Stays in [1, 65535] (a
// shift of at least 1 never reaches 0 or 65536), so neither symbol ever gets an empty interval:
// range >= 2^24 leaves both at least range >> 16.
struct BitModel {
  uint16_t p0 = 1u << 15;
  uint8_t seen = 0;  // symbols coded with it, counted up to kBitModelSeenCap
};

inline constexpr uint8_t kBitModelSeenCap = 62;

// Adaptation by 2^-shift, shift = min(6, floor(log2(seen + 2))): 1/2 (x2), 1/4 (x4), 1/8 (x8),
// 1/16 (x16), 1/32 (x32), then 1/64. A fresh model learns about as fast as the count-based
// estimate (n0 + 1/2) / (n + 1) would, and settles slower than LZMA's fixed 1/32: the 2.0
// streams of the 9 dev meshes were 1.7 to 5.7 % smaller at the default step (region streams
// at R = 8: 4.6 to 14.5 %, each of their units learning from scratch) than with 1/32 alone.
inline int bit_model_shift(BitModel& m) {
  const int seen = m.seen;
  if (m.seen < kBitModelSeenCap) ++m.seen;
  return seen >= 62 ? 6 : seen >= 30 ? 5 : seen >= 14 ? 4 : seen >= 6 ? 3 : seen >= 2 ? 2 : 1;
}

class RangeEncoder {
 public:
  void encode(BitModel& m, int bit) {
    const uint32_t bound = (range_ >> 16) * m.p0;
    const int shift = bit_model_shift(m);
    if (bit == 0) {
      range_ = bound;
      m.p0 = static_cast<uint16_t>(m.p0 + ((65536u - m.p0) >> shift));
    } else {
      low_ += bound;
      range_ -= bound;
      m.p0 = static_cast<uint16_t>(m.p0 - (m.p0 >> shift));
    }
    while (range_ < (1u << 24)) {
      range_ <<= 8;
      shift_low();
    }
  }
  // Writes the pending bytes; the encoder is then spent. Returns the coded bytes.
  std::vector<uint8_t> finish() {
    for (int i = 0; i < 5; ++i) shift_low();
    // The first byte is the initial cache, always 0 (the interval never leaves [0, 2^32)).
    if (!out_.empty()) out_.erase(out_.begin());
    return std::move(out_);
  }

 private:
  void shift_low() {
    if (static_cast<uint32_t>(low_) < 0xFF000000u || (low_ >> 32) != 0) {
      const auto carry = static_cast<uint8_t>(low_ >> 32);
      uint8_t temp = cache_;
      do {
        out_.push_back(static_cast<uint8_t>(temp + carry));
        temp = 0xFF;
      } while (--cache_size_ != 0);
      cache_ = static_cast<uint8_t>(low_ >> 24);
    }
    ++cache_size_;
    low_ = (low_ & 0x00FFFFFFu) << 8;
  }

  uint64_t low_ = 0;
  uint32_t range_ = 0xFFFFFFFFu;
  uint8_t cache_ = 0;
  uint64_t cache_size_ = 1;
  std::vector<uint8_t> out_;
};

class RangeDecoder {
 public:
  RangeDecoder(const uint8_t* data, size_t size) : data_(data), size_(size) {
    for (int i = 0; i < 4; ++i) code_ = (code_ << 8) | next();
  }
  int decode(BitModel& m) {
    const uint32_t bound = (range_ >> 16) * m.p0;
    const int shift = bit_model_shift(m);
    int bit;
    if (code_ < bound) {
      range_ = bound;
      m.p0 = static_cast<uint16_t>(m.p0 + ((65536u - m.p0) >> shift));
      bit = 0;
    } else {
      code_ -= bound;
      range_ -= bound;
      m.p0 = static_cast<uint16_t>(m.p0 - (m.p0 >> shift));
      bit = 1;
    }
    while (range_ < (1u << 24)) {
      range_ <<= 8;
      code_ = (code_ << 8) | next();
    }
    return bit;
  }
  // Bytes read so far, those past the end included (each read as 0).
  size_t consumed() const { return position_; }

 private:
  uint32_t next() { return position_ < size_ ? data_[position_++] : (++position_, 0u); }

  const uint8_t* data_;
  size_t size_;
  size_t position_ = 0;
  uint32_t code_ = 0;
  uint32_t range_ = 0xFFFFFFFFu;
};

}  // namespace semiwave::format
