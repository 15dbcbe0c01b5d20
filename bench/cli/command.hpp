// Subcommands of the `mwf` program register themselves: each cmd_*.cpp in this folder defines one
// static Registrar, so adding a command never edits main.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace mwf::cli {

// Adds one subcommand (with its options and callback) to the top-level app.
using CommandSetup = std::function<void(CLI::App& app)>;

struct Registrar {
  Registrar(std::string name, CommandSetup setup);
};

// All registered commands, sorted by name.
void SetupAll(CLI::App& app);

}  // namespace mwf::cli
