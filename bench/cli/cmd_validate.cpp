// `mwf validate FILE...`: loads world geometry and scenario files (formats: worlds/README.md) and
// prints a one-line summary of each; the first invalid file stops it with its file:line:col message.
#include <cstdio>
#include <string>
#include <vector>

#include "bench/cli/command.hpp"
#include "core/config/yaml_reader.hpp"
#include "sim/scenario/geometry_loader.hpp"
#include "sim/scenario/scenario.hpp"

namespace {
void Summarise(const mwf::world::Geometry& g, const char* prefix) {
  std::printf("%sworld '%s': %zu walls, %zu solids, %zu posts\n", prefix, g.name.c_str(), g.walls.size(),
              g.solids.size(), g.posts.size());
}

const mwf::cli::Registrar kValidate("validate", [](CLI::App& app) {
  auto* c = app.add_subcommand("validate", "Check world and scenario YAML files (a file with a 'world:' key is a scenario)");
  auto files = std::make_shared<std::vector<std::string>>();
  c->add_option("files", *files, "world or scenario files")->required()->check(CLI::ExistingFile);
  c->callback([files] {
    for (const std::string& f : *files) {
      const mwf::config::Document doc = mwf::config::LoadFile(f);
      if (doc.root.IsMap() && doc.root["world"]) {
        const mwf::scenario::Scenario s = mwf::scenario::LoadScenario(f);
        std::printf("%s: ok: scenario '%s', %s, %zu robot waypoints, %zu people, %.1f s, seed %llu\n", f.c_str(),
                    s.name.c_str(), mwf::scenario::RobotTypeName(s.robot.type), s.robot.route.waypoints.size(),
                    s.people.size(), s.duration_s, static_cast<unsigned long long>(s.seed));
        Summarise(s.geometry, "  ");
      } else {
        const mwf::world::Geometry g = mwf::world::ParseGeometry(doc);  // throws before "ok" is printed
        std::printf("%s: ok: ", f.c_str());
        Summarise(g, "");
      }
    }
  });
});
}  // namespace
