// Loading and validating YAML configs (DESIGN.md "Parameters"). Every error names the file, the
// line and column, the key path and what was expected:
//   worlds/corridor.yaml:12:7: key 'robot.start.theta': expected a number, got 'north'
// yaml-cpp accepts duplicate keys silently, so files are scanned for them first.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mwf::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A parsed YAML document and the name it came from (file path, or a label for in-memory text).
struct Document {
  std::string file;
  YAML::Node root;
};

// Parses a file; throws ConfigError on a missing file, a syntax error or a duplicate key.
Document LoadFile(const std::string& path);
// Parses text given as `name` (used in messages); same checks as LoadFile.
Document LoadString(const std::string& text, const std::string& name);

// Formats "file:line:col: key 'path': message" for a node (line/col 1-based; omitted when unknown).
std::string Where(const std::string& file, const YAML::Node& node, const std::string& key_path);

// An allowed interval for a number read by MapReader::Read, each end inclusive, exclusive or absent:
//   config::AtLeast(0.0)                  v >= 0
//   config::Greater(0.0)                  v > 0
//   config::InRange(0.0, 1.0)             0 <= v <= 1
//   config::AtLeast(0.0).Below(1.0)       0 <= v < 1   (AtMost / Below bound the top)
// Describe() gives the text of the error: ">= 0", "> 0", "in [0, 1]", "in [0, 1)".
class Range {
 public:
  Range AtMost(double hi) const;  // also v <= hi
  Range Below(double hi) const;   // also v < hi
  bool Contains(double v) const;  // false for NaN
  std::string Describe() const;

 private:
  friend Range AtLeast(double lo);
  friend Range Greater(double lo);
  std::optional<double> lo_, hi_;
  bool lo_open_ = false, hi_open_ = false;
};
Range AtLeast(double lo);
Range Greater(double lo);
Range AtMost(double hi);
Range Below(double hi);
Range InRange(double lo, double hi);

// Shortest text that reads back as the same double (17 significant digits at most): 0.1 -> "0.1";
// a whole value keeps a fraction, 1 -> "1.0".
// A float is written as the shortest text of the float (0.85f -> "0.85", which reads back as 0.85f).
std::string FormatNumber(double v);
std::string FormatNumber(float v);
// A YAML scalar holding FormatNumber(v); yaml-cpp's own encoding writes 0.1 as 0.10000000000000001.
YAML::Node NumberNode(double v);
YAML::Node NumberNode(float v);

// Reads one YAML mapping field by field, tracking which keys were read so that Finish() can reject
// unknown keys. Readers for nested mappings come from Child(). Type errors and failed checks throw
// ConfigError naming the exact key.
class MapReader {
 public:
  // `path` is the key path of this mapping ("" for the root); the node must be a mapping.
  MapReader(YAML::Node node, std::string file, std::string path = "");

  bool Has(const std::string& key) const;
  // Reads `key` into `value` when present (keeps the default otherwise). Returns whether present.
  template <class T>
  bool Optional(const std::string& key, T& value);
  template <class T>
  T Required(const std::string& key);
  // Reads `key` into *value when present (keeps the value otherwise), then checks that the value,
  // read or kept, lies in `range`; else throws
  //   "FILE:LINE:COL: key 'tracker.gate_m': expected a number > 0, got '-1'"
  // (ExpectedName<T>() names the number). Returns whether the key was present.
  template <class T>
  bool Read(const std::string& key, T* value);
  template <class T>
  bool Read(const std::string& key, T* value, const Range& range);
  // Reader for a nested mapping; a missing optional child reads as an empty mapping.
  MapReader Child(const std::string& key, bool required = false);
  // The raw node of a key (marked as read); throws when required and missing.
  YAML::Node Node(const std::string& key, bool required = true);
  // Throws unless `ok`, naming `key` and saying what is allowed.
  void Expect(bool ok, const std::string& key, const std::string& expected) const;
  // Rejects keys never read. Call once every known key has been read.
  void Finish() const;
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string KeyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const YAML::Node& node() const { return node_; }

 private:
  template <class T>
  T Convert(const std::string& key, const YAML::Node& n) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> used_;
};

// Type names for messages ("a number", "a whole number", ...).
template <class T>
const char* ExpectedName();

// Conversion with messages; defined for double, float, int, unsigned, uint64, bool, string and
// std::vector<double>.
template <class T>
T ConvertNode(const YAML::Node& n, const std::string& file, const std::string& key_path);

template <class T>
T MapReader::Convert(const std::string& key, const YAML::Node& n) const {
  return ConvertNode<T>(n, file_, KeyPath(key));
}

template <class T>
bool MapReader::Optional(const std::string& key, T& value) {
  used_.insert(key);
  const YAML::Node n = std::as_const(node_)[key];
  if (!n.IsDefined() || n.IsNull()) return false;
  value = Convert<T>(key, n);
  return true;
}

template <class T>
bool MapReader::Read(const std::string& key, T* value) {
  return Optional(key, *value);
}

template <class T>
bool MapReader::Read(const std::string& key, T* value, const Range& range) {
  const bool present = Optional(key, *value);
  Expect(range.Contains(static_cast<double>(*value)), key, std::string(ExpectedName<T>()) + " " + range.Describe());
  return present;
}

template <class T>
T MapReader::Required(const std::string& key) {
  used_.insert(key);
  const YAML::Node n = std::as_const(node_)[key];
  if (!n.IsDefined() || n.IsNull()) Fail(key, std::string("missing required key; expected ") + ExpectedName<T>());
  return Convert<T>(key, n);
}

}  // namespace mwf::config
