#include "core/config/yaml_override.hpp"

#include <stdexcept>

#include "core/config/yaml_reader.hpp"

namespace mwf::config {
namespace {

// A copy of `n` built node by node, so no node keeps the mark of the text it was parsed from.
YAML::Node Unmarked(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      return YAML::Node(n.Scalar());
    case YAML::NodeType::Sequence: {
      YAML::Node s(YAML::NodeType::Sequence);
      for (const YAML::Node& e : n) s.push_back(Unmarked(e));
      return s;
    }
    case YAML::NodeType::Map: {
      YAML::Node m(YAML::NodeType::Map);
      for (const auto& kv : n) m[kv.first.Scalar()] = Unmarked(kv.second);
      return m;
    }
    default:
      return YAML::Node(YAML::NodeType::Null);
  }
}

std::string Joined(const std::string& root_path, const std::vector<std::string>& keys, std::size_t n) {
  std::string s = root_path;
  for (std::size_t i = 0; i < n; ++i) s += (s.empty() ? "" : ".") + keys[i];
  return s;
}

}  // namespace

Override ParseOverride(const std::string& arg) {
  Override o;
  o.arg = arg;
  o.source = "--set " + arg;
  const std::size_t eq = arg.find('=');
  if (eq == std::string::npos)
    throw ConfigError("--set " + arg + ": expected KEY.PATH=VALUE, e.g. filter.zeta_m=0.3");
  const std::string path = arg.substr(0, eq), text = arg.substr(eq + 1);
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty())
      throw ConfigError("--set " + arg + ": empty key in '" + path + "'; expected KEY.PATH=VALUE, e.g. filter.zeta_m=0.3");
    o.keys.push_back(key);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (text.empty()) throw ConfigError("--set " + arg + ": no value after '='");
  try {
    o.value = Unmarked(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + arg + ": the value is not valid YAML (" + e.msg + ")");
  }
  return o;
}

namespace {

void CollectLeaves(const Document& d, const YAML::Node& n, std::size_t prefix, std::vector<std::string>& keys,
                   std::vector<Override>& out) {
  for (const auto& kv : n) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
    // A key must be one name: a dotted one would read as a path here but name no key of the module.
    if (key.empty() || key.find('.') != std::string::npos)
      throw ConfigError(Where(d.file, kv.first, "") + ": expected a key name (no dots, not empty, not a list or "
                        "mapping), got '" + (kv.first.IsScalar() ? key : YAML::Dump(kv.first)) + "'");
    keys.push_back(key);
    if (kv.second.IsMap()) {
      CollectLeaves(d, kv.second, prefix, keys, out);
    } else if (kv.second.IsNull()) {
      // A key without a value would replace the value (or the whole section) the scenario has.
      const std::vector<std::string> in_file(keys.begin() + static_cast<std::ptrdiff_t>(prefix), keys.end());
      throw ConfigError(Where(d.file, kv.first, Joined("", in_file, in_file.size())) +
                        ": no value; give one, or remove the key (an empty section is {})");
    } else {
      Override o;
      o.arg = d.file;
      o.source = Where(d.file, kv.second, "");  // the value's position
      o.keys = keys;
      o.value = Unmarked(kv.second);
      out.push_back(std::move(o));
    }
    keys.pop_back();
  }
}

}  // namespace

std::vector<Override> OverridesFromFile(const std::string& path, const std::vector<std::string>& prefix) {
  const Document d = LoadFile(path);
  if (!d.root.IsMap() && !d.root.IsNull())
    throw ConfigError(Where(d.file, d.root, "") + ": expected a mapping of keys at the top");
  std::vector<Override> out;
  std::vector<std::string> keys = prefix;
  if (d.root.IsMap()) CollectLeaves(d, d.root, prefix.size(), keys, out);
  return out;
}

void ApplyOverride(YAML::Node& root, const Override& o, const std::string& root_path) {
  // yaml-cpp's operator[] on a non-const node returns a reference-like node; walking with
  // reset() keeps the chain pointing into `root`.
  YAML::Node at;
  at.reset(root);
  for (std::size_t i = 0; i + 1 < o.keys.size(); ++i) {
    YAML::Node next = at[o.keys[i]];
    if (!next.IsDefined() || next.IsNull()) next = YAML::Node(YAML::NodeType::Map);
    if (!next.IsMap())
      throw ConfigError(o.source + ": key '" + Joined(root_path, o.keys, i + 1) +
                        "' holds a value, not a mapping of keys");
    at[o.keys[i]] = next;
    YAML::Node child = at[o.keys[i]];
    at.reset(child);
  }
  at[o.keys.back()] = YAML::Clone(o.value);
}

std::string NameOverrides(const std::string& message, const std::vector<Override>& overrides,
                          const std::string& root_path) {
  // The last override of a key is the one in effect (they are applied in order), so it is named.
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    const Override& o = *it;
    const std::string key = Joined(root_path, o.keys, o.keys.size());
    // The override's key or a key below it (a list element, a field of a mapping value) ...
    bool named = message.find("key '" + key + "'") != std::string::npos ||
                 message.find("key '" + key + ".") != std::string::npos ||
                 message.find("key '" + key + "[") != std::string::npos;
    // ... or a mapping on its path, which may be one it created (an unknown section).
    for (std::size_t n = 1; n < o.keys.size() && !named; ++n)
      named = message.find("key '" + Joined(root_path, o.keys, n) + "'") != std::string::npos;
    // The file position in front (line 1:1 of a node built in memory) is not where the key came from.
    if (named) return o.source + ": " + message.substr(message.find("key '"));
  }
  return message;
}

void WithOverrideNames(const std::vector<Override>& overrides, const std::string& root_path,
                       const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    if (overrides.empty()) throw;
    throw ConfigError(NameOverrides(e.what(), overrides, root_path));
  } catch (const std::invalid_argument& e) {
    if (overrides.empty()) throw;
    throw std::invalid_argument(NameOverrides(e.what(), overrides, root_path));
  }
}

}  // namespace mwf::config
