// `mwf defaults`: prints every module's default parameters as YAML, the text of
// worlds/params/defaults.yaml (bench/run/module_defaults.hpp).
#include <cstdio>

#include "bench/cli/command.hpp"
#include "bench/run/module_defaults.hpp"

namespace {
const mwf::cli::Registrar kDefaults("defaults", [](CLI::App& app) {
  auto* c = app.add_subcommand("defaults",
                               "Print every module's default parameters (the sections of a scenario's parameters:) as "
                               "YAML; regenerate worlds/params/defaults.yaml with: mwf defaults > "
                               "worlds/params/defaults.yaml");
  c->callback([] { std::fputs(mwf::run::ModuleDefaultsText().c_str(), stdout); });
});
}  // namespace
