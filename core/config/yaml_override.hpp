// Command-line overrides of YAML configuration: `--set a.b.c=VALUE` puts VALUE (parsed as YAML, so
// `0.3`, `true`, `[1, 2]` or `{x: 1}`) at key path a.b.c of a mapping, creating the mappings on the
// way. The module that then reads the mapping validates the value as it would one from a file, and
// NameOverrides() turns its message into one that names the `--set` argument.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

namespace mwf::config {

struct Override {
  std::string arg;                // as given: "filter.zeta_m=0.3"
  std::vector<std::string> keys;  // {"filter", "zeta_m"}
  YAML::Node value;               // without marks
};

// Parses "KEY.PATH=VALUE"; throws ConfigError naming the argument when the '=' or a key is missing
// or the value is not YAML.
Override ParseOverride(const std::string& arg);
// Sets the override's value at its key path below `root` (a mapping; `root_path` names it in
// messages, e.g. "parameters"). Throws ConfigError when a mapping on the way is another kind of node.
void ApplyOverride(YAML::Node& root, const Override& o, const std::string& root_path = "");
// A message that names a key at or below one of the overrides' paths ('<root_path>.<key path>'), or
// a mapping on such a path, as "--set ARG: key '…': …" (the file position it had dropped: the key
// came from the command line); any other message unchanged.
std::string NameOverrides(const std::string& message, const std::vector<Override>& overrides,
                          const std::string& root_path = "");
// Runs f(), which reads configuration the overrides went into; a ConfigError or
// std::invalid_argument it throws is rethrown as the same type with NameOverrides' message (as it
// is when there are no overrides).
void WithOverrideNames(const std::vector<Override>& overrides, const std::string& root_path,
                       const std::function<void()>& f);

}  // namespace mwf::config
