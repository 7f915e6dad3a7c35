// Status-style errors (after Draco's draco::Status): every fallible stage returns one.
// Codes are grouped by who is at fault so callers (and the CLI's exit codes) can tell
// unreadable input from input the codec cannot take from a bug.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace semiwave {

enum class StatusCode {
  kOk = 0,
  kIoError,            // file missing or unreadable
  kUnsupportedFormat,  // unknown file format or unsupported format version
  kMalformedInput,     // input that cannot be parsed: truncated, NaN, corrupt bytes
  kInvalidMesh,        // parsed, but the codec cannot take it (non-manifold, empty, ...)
  kInvalidArgument,    // caller passed bad options
  kLimitExceeded,      // a caller-set or built-in resource limit
  kInternal,           // a broken invariant: a bug
};

const char* status_code_name(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  static Status ok() { return {}; }

  bool is_ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "<code name>: <message>", for logs and the CLI.
  std::string to_string() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

// A value or the Status explaining why there is none.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}         // NOLINT(google-explicit-constructor)
  Result(Status status) : data_(std::move(status)) {}  // NOLINT(google-explicit-constructor)

  bool is_ok() const { return std::holds_alternative<T>(data_); }
  const Status& status() const {
    static const Status kOkStatus;
    return is_ok() ? kOkStatus : std::get<Status>(data_);
  }
  T& value() & { return std::get<T>(data_); }
  const T& value() const& { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }

 private:
  std::variant<T, Status> data_;
};

#define SEMIWAVE_RETURN_IF_ERROR(expr)            \
  do {                                            \
    ::semiwave::Status status_tmp_ = (expr);      \
    if (!status_tmp_.is_ok()) return status_tmp_; \
  } while (0)

}  // namespace semiwave
