// `semiwave info` for Semiwave streams (cmd_info.cpp dispatches here on the "SWV" magic):
// the header fields, every chunk with its offset, size and checksum status, and the levels
// the decoder rebuilds with the bytes each one needs.
#pragma once

#include <string>

namespace semiwave::cli {

// Prints the description (text, or one JSON object with --json) and returns the exit code:
// 0 for a valid complete stream, 1 unreadable file, 2 a stream with an error (described).
int print_stream_info(const std::string& path, bool json);

}  // namespace semiwave::cli
