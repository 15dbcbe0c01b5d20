// Overrides of YAML configuration: `--set a.b.c=VALUE` puts VALUE (parsed as YAML, so `0.3`, `true`,
// `[1, 2]` or `{x: 1}`) at key path a.b.c of a mapping, creating the mappings on the way; a config
// file given on top of another (OverridesFromFile) is the same as one override per value in it. The
// module that then reads the mapping validates the value as it would one from its own file, and
// NameOverrides() turns its message into one that names the `--set` argument or the file position.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

namespace mwf::config {

struct Override {
  std::string arg;                // as given: "filter.zeta_m=0.3" (from a file: the file's path)
  std::string source;             // how messages name it: "--set filter.zeta_m=0.3", "f.yaml:3:12"
  std::vector<std::string> keys;  // {"filter", "zeta_m"}
  YAML::Node value;               // without marks
};

// Parses "KEY.PATH=VALUE"; throws ConfigError naming the argument when the '=' or a key is missing
// or the value is not YAML.
Override ParseOverride(const std::string& arg);
// The values of a YAML config file as overrides below key path `prefix`: each value that is not a
// mapping (a scalar or a list) is one override at its key path, named by its file position, so a file
// of `matcher: {sigma: 0.1}` sets matcher.sigma and leaves the other matcher keys as they were; an
// empty file or mapping sets nothing. Throws ConfigError naming the file (and the line, column and key
// where there is one) when it cannot be read, is not YAML, repeats a key, is not a mapping at the
// top, has a key that is not one plain name (empty, dotted, a list), or a key without a value.
std::vector<Override> OverridesFromFile(const std::string& path, const std::vector<std::string>& prefix = {});
// Sets the override's value at its key path below `root` (a mapping; `root_path` names it in
// messages, e.g. "parameters"). Throws ConfigError when a mapping on the way is another kind of node.
void ApplyOverride(YAML::Node& root, const Override& o, const std::string& root_path = "");
// A message that names a key at or below one of the overrides' paths ('<root_path>.<key path>'), or a
// mapping on such a path, as "SOURCE: key '…': …" of the last such override (the one in effect);
// SOURCE replaces the message's file position, which is not where the value came from. Any other
// message is returned unchanged.
std::string NameOverrides(const std::string& message, const std::vector<Override>& overrides,
                          const std::string& root_path = "");
// Runs f(), which reads configuration the overrides went into; a ConfigError or
// std::invalid_argument it throws is rethrown as the same type with NameOverrides' message (as it
// is when there are no overrides).
void WithOverrideNames(const std::vector<Override>& overrides, const std::string& root_path,
                       const std::function<void()>& f);

}  // namespace mwf::config
