#include <algorithm>
#include <cstring>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "tools/semiwave/command.h"

namespace semiwave::cli {
namespace {

std::vector<std::pair<std::string, SetupFunction>>& registry() {
  static std::vector<std::pair<std::string, SetupFunction>> commands;
  return commands;
}

}  // namespace

bool register_command(const char* name, SetupFunction setup) {
  registry().emplace_back(name, setup);
  return true;
}

int& exit_code() {
  static int code = 0;
  return code;
}

int report_error(const Status& status) {
  std::cerr << "semiwave: error: " << status.message() << " [" << status_code_name(status.code())
            << "]\n";
  switch (status.code()) {
    case StatusCode::kOk:
      return 0;
    case StatusCode::kIoError:
      return 1;
    case StatusCode::kInternal:
      return 3;
    default:
      return 2;
  }
}

}  // namespace semiwave::cli

int main(int argc, char** argv) {
  CLI::App app{"Semiwave: progressive mesh streaming codec (base domain + subdivision wavelets)",
               "semiwave"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "semiwave 0.1.0");
  auto& commands = semiwave::cli::registry();
  std::sort(commands.begin(), commands.end());
  for (auto& [name, setup] : commands) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "semiwave: internal error: " << e.what() << "\n";
    return 3;
  }
  return semiwave::cli::exit_code();
}
