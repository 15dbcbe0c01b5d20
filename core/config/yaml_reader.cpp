#include "core/config/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

namespace mwf::config {
namespace {

// Walks parser events and throws on the first key repeated within one mapping.
class DuplicateKeyFinder : public YAML::EventHandler {
 public:
  explicit DuplicateKeyFinder(std::string file) : file_(std::move(file)) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { Value(); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { Value(); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    if (!stack_.empty() && stack_.back().is_map && stack_.back().expect_key) {
      Frame& f = stack_.back();
      if (!f.keys.insert(value).second) {
        std::ostringstream e;
        e << file_ << ":" << mark.line + 1 << ":" << mark.column + 1 << ": duplicate key '" << value
          << "'; each key may appear once in a mapping";
        throw ConfigError(e.str());
      }
      f.expect_key = false;
      return;
    }
    Value();
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Value();
    stack_.push_back({false, false, {}});
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Value();
    stack_.push_back({true, true, {}});
  }
  void OnMapEnd() override { stack_.pop_back(); }

 private:
  struct Frame {
    bool is_map;
    bool expect_key;
    std::set<std::string> keys;
  };
  // A value (or a complex key) was consumed in the enclosing container.
  void Value() {
    if (!stack_.empty() && stack_.back().is_map) stack_.back().expect_key = !stack_.back().expect_key;
  }
  std::string file_;
  std::vector<Frame> stack_;
};

std::string SyntaxMessage(const std::string& file, const YAML::Exception& e) {
  std::ostringstream s;
  s << file;
  if (!e.mark.is_null()) s << ":" << e.mark.line + 1 << ":" << e.mark.column + 1;
  s << ": YAML syntax error: " << e.msg;
  return s.str();
}

std::string Scalar(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

Document LoadString(const std::string& text, const std::string& name) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DuplicateKeyFinder finder(name);
    while (parser.HandleNextDocument(finder)) {
    }
    Document d{name, YAML::Load(text)};
    if (!d.root.IsDefined() || d.root.IsNull()) d.root = YAML::Node(YAML::NodeType::Map);
    return d;
  } catch (const YAML::Exception& e) {
    throw ConfigError(SyntaxMessage(name, e));
  }
}

Document LoadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::ostringstream buf;
  buf << in.rdbuf();
  return LoadString(buf.str(), path);
}

std::string Where(const std::string& file, const YAML::Node& node, const std::string& key_path) {
  std::ostringstream s;
  s << file;
  if (node.IsDefined()) {
    const YAML::Mark m = node.Mark();
    if (!m.is_null()) s << ":" << m.line + 1 << ":" << m.column + 1;
  }
  if (!key_path.empty()) s << ": key '" << key_path << "'";
  return s.str();
}

namespace {
// A missing (zombie) or null node reads as an empty mapping; zombies cannot be assigned to, so the
// replacement is made before the member is constructed.
YAML::Node MappingOrEmpty(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return YAML::Node(YAML::NodeType::Map);
  return n;
}
}  // namespace

MapReader::MapReader(YAML::Node node, std::string file, std::string path)
    : node_(MappingOrEmpty(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) throw ConfigError(Where(file_, node_, path_) + ": expected a mapping of keys, got " + Scalar(node_));
}

bool MapReader::Has(const std::string& key) const {
  const YAML::Node n = std::as_const(node_)[key];
  return n.IsDefined() && !n.IsNull();
}

MapReader MapReader::Child(const std::string& key, bool required) {
  used_.insert(key);
  const YAML::Node n = std::as_const(node_)[key];
  if (required && (!n.IsDefined() || n.IsNull())) Fail(key, "missing required key; expected a mapping");
  return MapReader(n.IsDefined() ? n : YAML::Node(), file_, KeyPath(key));
}

YAML::Node MapReader::Node(const std::string& key, bool required) {
  used_.insert(key);
  const YAML::Node n = std::as_const(node_)[key];
  if (required && (!n.IsDefined() || n.IsNull())) Fail(key, "missing required key");
  return n;
}

void MapReader::Expect(bool ok, const std::string& key, const std::string& expected) const {
  if (ok) return;
  const YAML::Node n = std::as_const(node_)[key];
  throw ConfigError(Where(file_, n.IsDefined() ? n : node_, KeyPath(key)) + ": expected " + expected +
                    (n.IsDefined() ? ", got " + Scalar(n) : ""));
}

void MapReader::Fail(const std::string& key, const std::string& message) const {
  const YAML::Node n = std::as_const(node_)[key];
  throw ConfigError(Where(file_, n.IsDefined() ? n : node_, KeyPath(key)) + ": " + message);
}

void MapReader::Finish() const {
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      throw ConfigError(Where(file_, kv.first, KeyPath("?")) + ": expected a plain key (a name), got a " +
                        (kv.first.IsSequence() ? "list" : "mapping"));
    const std::string key = kv.first.as<std::string>();
    if (!used_.count(key)) {
      std::string known;
      for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
      throw ConfigError(Where(file_, kv.first, KeyPath(key)) + ": unknown key; known keys here: " +
                        (known.empty() ? "none" : known));
    }
  }
}

namespace {
// The shortest text that reads back as v ("0.1", "1", "1e+06").
template <class T>
std::string Shortest(T v) {
  char buf[64];
  const std::to_chars_result res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}
// "1" -> "1.0", so that a whole-valued double reads as a number with a fraction in the file.
std::string AsFloatingPoint(std::string text) {
  if (text.find_first_not_of("-0123456789") == std::string::npos) text += ".0";
  return text;
}
}  // namespace

Range AtLeast(double lo) {
  Range r;
  r.lo_ = lo;
  return r;
}
Range Greater(double lo) {
  Range r = AtLeast(lo);
  r.lo_open_ = true;
  return r;
}
Range AtMost(double hi) { return Range().AtMost(hi); }
Range Below(double hi) { return Range().Below(hi); }
Range InRange(double lo, double hi) { return AtLeast(lo).AtMost(hi); }

Range Range::AtMost(double hi) const {
  Range r = *this;
  r.hi_ = hi;
  r.hi_open_ = false;
  return r;
}
Range Range::Below(double hi) const {
  Range r = AtMost(hi);
  r.hi_open_ = true;
  return r;
}

bool Range::Contains(double v) const {
  if (std::isnan(v)) return false;
  if (lo_ && (lo_open_ ? !(v > *lo_) : !(v >= *lo_))) return false;
  if (hi_ && (hi_open_ ? !(v < *hi_) : !(v <= *hi_))) return false;
  return true;
}

std::string Range::Describe() const {
  if (lo_ && hi_)
    return std::string("in ") + (lo_open_ ? "(" : "[") + Shortest(*lo_) + ", " + Shortest(*hi_) +
           (hi_open_ ? ")" : "]");
  if (lo_) return (lo_open_ ? "> " : ">= ") + Shortest(*lo_);
  if (hi_) return (hi_open_ ? "< " : "<= ") + Shortest(*hi_);
  return "(any value)";
}

std::string FormatNumber(double v) { return AsFloatingPoint(Shortest(v)); }

std::string FormatNumber(float v) { return AsFloatingPoint(Shortest(v)); }

YAML::Node NumberNode(double v) { return YAML::Node(FormatNumber(v)); }
YAML::Node NumberNode(float v) { return YAML::Node(FormatNumber(v)); }

template <>
const char* ExpectedName<double>() { return "a number"; }
template <>
const char* ExpectedName<float>() { return "a number"; }
template <>
const char* ExpectedName<int>() { return "a whole number"; }
template <>
const char* ExpectedName<unsigned>() { return "a non-negative whole number"; }
template <>
const char* ExpectedName<std::uint64_t>() { return "a non-negative whole number"; }
template <>
const char* ExpectedName<bool>() { return "true or false"; }
template <>
const char* ExpectedName<std::string>() { return "a string"; }
template <>
const char* ExpectedName<std::vector<double>>() { return "a list of numbers"; }

namespace {
[[noreturn]] void BadType(const YAML::Node& n, const std::string& file, const std::string& key, const char* what) {
  throw ConfigError(Where(file, n, key) + ": expected " + what + ", got " + Scalar(n));
}
template <class T>
T ConvertScalar(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) BadType(n, file, key, ExpectedName<T>());
  T v{};
  if (!YAML::convert<T>::decode(n, v)) BadType(n, file, key, ExpectedName<T>());
  return v;
}
}  // namespace

template <>
double ConvertNode<double>(const YAML::Node& n, const std::string& file, const std::string& key) {
  const double v = ConvertScalar<double>(n, file, key);
  if (!std::isfinite(v)) BadType(n, file, key, "a finite number");
  return v;
}
template <>
float ConvertNode<float>(const YAML::Node& n, const std::string& file, const std::string& key) {
  return static_cast<float>(ConvertNode<double>(n, file, key));
}
template <>
int ConvertNode<int>(const YAML::Node& n, const std::string& file, const std::string& key) {
  return ConvertScalar<int>(n, file, key);
}
template <>
unsigned ConvertNode<unsigned>(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (n.IsScalar() && !n.Scalar().empty() && n.Scalar()[0] == '-') BadType(n, file, key, ExpectedName<unsigned>());
  return ConvertScalar<unsigned>(n, file, key);
}
template <>
std::uint64_t ConvertNode<std::uint64_t>(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (n.IsScalar() && !n.Scalar().empty() && n.Scalar()[0] == '-') BadType(n, file, key, ExpectedName<std::uint64_t>());
  return ConvertScalar<std::uint64_t>(n, file, key);
}
template <>
bool ConvertNode<bool>(const YAML::Node& n, const std::string& file, const std::string& key) {
  return ConvertScalar<bool>(n, file, key);
}
template <>
std::string ConvertNode<std::string>(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) BadType(n, file, key, "a string");
  return n.Scalar();
}
template <>
std::vector<double> ConvertNode<std::vector<double>>(const YAML::Node& n, const std::string& file,
                                                     const std::string& key) {
  if (!n.IsSequence()) BadType(n, file, key, "a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(ConvertNode<double>(n[i], file, key + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace mwf::config
