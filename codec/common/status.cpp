#include "codec/common/status.h"

namespace semiwave {

const char* status_code_name(StatusCode code) {
  switch (code) {
    case StatusCode::kOk:
      return "ok";
    case StatusCode::kIoError:
      return "io_error";
    case StatusCode::kUnsupportedFormat:
      return "unsupported_format";
    case StatusCode::kMalformedInput:
      return "malformed_input";
    case StatusCode::kInvalidMesh:
      return "invalid_mesh";
    case StatusCode::kInvalidArgument:
      return "invalid_argument";
    case StatusCode::kLimitExceeded:
      return "limit_exceeded";
    case StatusCode::kInternal:
      return "internal";
  }
  return "unknown";
}

std::string Status::to_string() const {
  if (is_ok()) return "ok";
  return std::string(status_code_name(code_)) + ": " + message_;
}

}  // namespace semiwave
