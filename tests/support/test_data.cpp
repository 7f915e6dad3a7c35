#include "tests/support/test_data.h"

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace semiwave::test {
namespace {

std::string env_or_fail(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') {
    FAIL(std::string("environment variable ") + name + " is not set (run the tests through ctest)");
  }
  return value;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

struct TempRoot {
  std::filesystem::path path;
  TempRoot() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "semiwave-test-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) path = pattern;
  }
  ~TempRoot() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

std::string real_mesh(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(env_or_fail("SEMIWAVE_DATA_DIR")) / name;
  if (!std::filesystem::exists(path)) {
    FAIL("real mesh " << path.string() << " is missing: run tools/fetch_test_data.sh");
  }
  return path.string();
}

std::string temp_dir() {
  static TempRoot root;
  static int counter = 0;
  REQUIRE_FALSE(root.path.empty());
  const std::filesystem::path dir = root.path / std::to_string(counter++);
  std::filesystem::create_directories(dir);
  return dir.string();
}

CommandResult run_cli(const std::vector<std::string>& args) {
  const std::string cli = env_or_fail("SEMIWAVE_CLI");
  const std::string dir = temp_dir();
  std::string command = shell_quote(cli);
  for (const std::string& a : args) command += " " + shell_quote(a);
  command += " >" + shell_quote(dir + "/out") + " 2>" + shell_quote(dir + "/err") + " </dev/null";
  const int raw = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  result.out = read_file(dir + "/out");
  result.err = read_file(dir + "/err");
  return result;
}

void write_file(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary);
  REQUIRE(out.good());
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  REQUIRE(out.good());
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace semiwave::test
