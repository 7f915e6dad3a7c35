// Access to the real meshes (fetched by tools/fetch_test_data.sh) and to the CLI binary.
#pragma once

#include <string>
#include <vector>

namespace semiwave::test {

// Absolute path of a real mesh, e.g. real_mesh("bunny00.off"). Fails the current test
// (it does not skip) when the file is missing: CI fetches the data first.
std::string real_mesh(const std::string& name);

// A fresh empty directory for a test's files, removed at process exit.
std::string temp_dir();

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs the `semiwave` CLI built alongside the tests with the given arguments.
CommandResult run_cli(const std::vector<std::string>& args);

// Writes `contents` to `path` (binary), failing the test on error.
void write_file(const std::string& path, const std::string& contents);
std::string read_file(const std::string& path);

}  // namespace semiwave::test
