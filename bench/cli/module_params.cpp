#include "bench/cli/module_params.hpp"

#include <stdexcept>

namespace mwf::cli {

void AddParamOptions(CLI::App* c, ParamArgs& a, bool slam_config) {
  c->add_option("--config", a.config,
                "module parameters file: sections perception, tracker, filter, follow, rbpf, graph "
                "(worlds/params/defaults.yaml lists every key)")
      ->check(CLI::ExistingFile);
  if (slam_config)
    c->add_option("--slam-config", a.slam_config,
                  "config of the SLAM back end chosen by --slam (its keys alone, e.g. worlds/params/rbpf_clearpath.yaml), "
                  "applied over --config and under --set")
        ->check(CLI::ExistingFile);
  c->add_option("--set", a.set,
                "override a module parameter, SECTION.KEY=VALUE (repeatable, applied last), e.g. --set filter.zeta_m=0.3 "
                "--set perception.cluster_distance_m=0.1 --set rbpf.particles=50")
      ->allow_extra_args(false)  // one value per --set, so a positional argument after it stays one
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

std::vector<config::Override> ParamOverrides(const ParamArgs& a, const std::string& backend) {
  std::vector<config::Override> out;
  if (!a.config.empty()) out = config::OverridesFromFile(a.config);
  if (!a.slam_config.empty()) {
    if (backend == "none") throw std::invalid_argument("--slam-config needs a SLAM back end (--slam rbpf or graph)");
    for (config::Override& o : config::OverridesFromFile(a.slam_config, {backend})) out.push_back(std::move(o));
  }
  for (const std::string& arg : a.set) out.push_back(config::ParseOverride(arg));
  return out;
}

YAML::Node ParamDocument(const std::vector<config::Override>& overrides) {
  YAML::Node root(YAML::NodeType::Map);
  for (const config::Override& o : overrides) config::ApplyOverride(root, o, "parameters");
  return root;
}

}  // namespace mwf::cli
