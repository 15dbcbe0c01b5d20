// Test helper: a config's ToYaml node written as YAML text and loaded back by `load` (a function of a
// MapReader), so that a round trip tests the text a file would hold, not only the node.
#pragma once

#include <yaml-cpp/yaml.h>

#include "core/config/yaml_reader.hpp"

namespace mwf::config::testing {

template <class Load>
auto ReloadAsText(const YAML::Node& node, Load load) {
  const Document d = LoadString(YAML::Dump(node), "round_trip.yaml");
  MapReader r(d.root, d.file);
  return load(r);
}

}  // namespace mwf::config::testing
