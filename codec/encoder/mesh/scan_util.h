// Small parsing helpers shared by the format scans (internal to semiwave_mesh).
#pragma once

#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "codec/common/status.h"

namespace semiwave::mesh_internal {

// Walks text line by line, counting lines from 1.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}

  // The next line without its end-of-line characters; false at the end of the text.
  bool next(std::string_view* line) {
    if (pos_ >= text_.size()) return false;
    size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view l = text_.substr(pos_, end - pos_);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    pos_ = end + 1;
    ++line_number_;
    *line = l;
    return true;
  }
  // The next line holding something other than blanks or a '#' comment.
  bool next_content(std::string_view* line) {
    while (next(line)) {
      const size_t first = line->find_first_not_of(" \t");
      if (first != std::string_view::npos && (*line)[first] != '#') return true;
    }
    return false;
  }
  size_t line_number() const { return line_number_; }
  size_t offset() const { return pos_ > text_.size() ? text_.size() : pos_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  size_t line_number_ = 0;
};

// Splits on blanks into `tokens` (cleared first).
inline void split_tokens(std::string_view line, std::vector<std::string_view>* tokens) {
  tokens->clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) tokens->push_back(line.substr(i, j - i));
    i = j;
  }
}

// The line up to a '#' comment (OFF and OBJ allow one at the end of any line).
inline std::string_view strip_comment(std::string_view line) {
  return line.substr(0, line.find('#'));
}

// Whole-token number parsing (locale independent); "nan" and "inf" parse, so callers can
// name non-finite values instead of failing on them.
inline bool parse_double(std::string_view token, double* value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), *value);
  return error == std::errc() && end == token.data() + token.size() && !token.empty();
}
inline bool parse_int(std::string_view token, int64_t* value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), *value);
  return error == std::errc() && end == token.data() + token.size() && !token.empty();
}

inline Status malformed(const std::string& path, const std::string& what) {
  return Status(StatusCode::kMalformedInput, "'" + path + "': " + what);
}

inline std::string quoted(std::string_view s) {
  constexpr size_t kMax = 40;
  std::string q(s.substr(0, kMax));
  if (s.size() > kMax) q += "...";
  return "'" + q + "'";
}

// Little-endian reads from raw bytes; the caller checks the bounds.
template <typename T>
T load_le(const char* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;  // every target we build for is little-endian
}

}  // namespace semiwave::mesh_internal
