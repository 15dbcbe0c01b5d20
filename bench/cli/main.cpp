// mwf — mapping while following: command-line front end. `mwf --help` lists the subcommands.
#include <cstdio>
#include <exception>
#include <map>

#include "bench/cli/command.hpp"

namespace mwf::cli {
namespace {
std::map<std::string, CommandSetup>& Registry() {
  static std::map<std::string, CommandSetup> r;
  return r;
}
}  // namespace

Registrar::Registrar(std::string name, CommandSetup setup) { Registry().emplace(std::move(name), std::move(setup)); }

void SetupAll(CLI::App& app) {
  for (auto& [name, setup] : Registry()) setup(app);
}

}  // namespace mwf::cli

int main(int argc, char** argv) {
  CLI::App app{"mwf — mapping while following: people tracking, filtering and following for 2D LiDAR SLAM"};
  app.require_subcommand(1);
  mwf::cli::SetupAll(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mwf: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
