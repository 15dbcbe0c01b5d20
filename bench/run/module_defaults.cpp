#include "bench/run/module_defaults.hpp"

#include <map>
#include <sstream>
#include <utility>

#include "core/runner/pipeline_config.hpp"

namespace mwf::run {
namespace {

// Comments appended to a section's top-level key: what `mwf run` puts there instead of the default.
const std::map<std::pair<std::string, std::string>, std::string>& KeyComments() {
  static const std::map<std::pair<std::string, std::string>, std::string> comments = {
      {{"perception", "model_path"}, "\"\" = the shipped model chosen by the scanner's resolution (DefaultModelPath)"},
      {{"rbpf", "seed"}, "mwf run: the run's seed (--seed, else the scenario's) unless given"},
  };
  return comments;
}

}  // namespace

YAML::Node ModuleDefaults() { return runner::ToYaml(runner::ModuleConfigs{}); }

std::string ModuleDefaultsText() {
  std::ostringstream out;
  out << "# Every module's default parameters, in the sections of a scenario's `parameters:` (mwf run,\n"
         "# --set SECTION.KEY=VALUE). GENERATED from the code, each module's ToYaml of its default config\n"
         "# (bench/run/module_defaults.cpp): do not edit. After changing a default, regenerate it with\n"
         "#   "
      << kRegenerateDefaultsCommand
      << "\n"
         "# (tests/config/defaults_file_test.cpp fails while it differs).\n";
  for (const auto& section : ModuleDefaults()) {
    const std::string name = section.first.as<std::string>();
    YAML::Node one;
    one[name] = section.second;
    std::istringstream lines(YAML::Dump(one));
    out << "\n";
    for (std::string line; std::getline(lines, line);) {
      out << line;
      // A top-level key of the section: "  key: value".
      if (line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ') {
        const auto it = KeyComments().find({name, line.substr(2, line.find(':') - 2)});
        if (it != KeyComments().end()) out << "  # " << it->second;
      }
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace mwf::run
