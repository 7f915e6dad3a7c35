// Subcommand registry of the `semiwave` CLI. Each cmd_*.cpp file defines a setup
// function that adds its subcommand to the app and registers it with
// SEMIWAVE_REGISTER_COMMAND; main() runs whichever the user picked.
//
// Exit codes, shared by every subcommand: 0 success, 1 unreadable input or I/O error,
// 2 input the codec cannot take (or a bad stream), 3 internal error; CLI11 uses its own
// codes (106 and up) for usage errors.
#pragma once

#include <CLI/CLI.hpp>

#include "codec/common/status.h"

namespace semiwave::cli {

using SetupFunction = void (*)(CLI::App& app);

// Adds `setup` to the registry; returns true so it can initialise a static.
bool register_command(const char* name, SetupFunction setup);

// The exit code the chosen subcommand asks main() to return.
int& exit_code();

// Maps a Status to the exit code convention above and prints it to stderr.
int report_error(const Status& status);

}  // namespace semiwave::cli

#define SEMIWAVE_CLI_CONCAT_(a, b) a##b
#define SEMIWAVE_CLI_CONCAT(a, b) SEMIWAVE_CLI_CONCAT_(a, b)
// One registration per file; `setup` may be a qualified name.
#define SEMIWAVE_REGISTER_COMMAND(name, setup)                                             \
  [[maybe_unused]] static const bool SEMIWAVE_CLI_CONCAT(semiwave_registered_, __LINE__) = \
      ::semiwave::cli::register_command(name, setup)
