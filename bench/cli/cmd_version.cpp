// `mwf version`: prints the program version.
#include <cstdio>

#include "bench/cli/command.hpp"

namespace {
const mwf::cli::Registrar kVersion("version", [](CLI::App& app) {
  auto* c = app.add_subcommand("version", "Print the mwf version");
  c->callback([] { std::printf("mwf 0.1\n"); });
});
}  // namespace
