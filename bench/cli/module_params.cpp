#include "bench/cli/module_params.hpp"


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
  return runner::ModuleOverrides(a.config, a.slam_config, backend, a.set);
}

runner::ModuleConfigs LoadModuleConfigs(const std::vector<config::Override>& overrides, const runner::SourceInfo& sensor,
                                        const std::optional<Pose2>& laser_in_base) {
  runner::ModuleConfigs m;
  config::WithOverrideNames(overrides, "parameters", [&] {
    YAML::Node root(YAML::NodeType::Map);
    for (const config::Override& o : overrides) config::ApplyOverride(root, o, "parameters");
    config::MapReader params(root, "--config/--set", "parameters");
    m = runner::LoadPipelineConfig(params, sensor, {}, laser_in_base);
    params.Finish();
  });
  return m;
}

}  // namespace mwf::cli
