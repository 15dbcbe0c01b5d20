// MD5 after RFC 1321 (Rivest 1992) and the ROS 1 message md5sum after genmsg's compute_md5_text
// (http://wiki.ros.org/ROS/Technical%20Overview#Message_serialization_and_msg_MD5_sums).
#include "hw/ros_msgs/ros_md5.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mwf::ros_msgs {
namespace {

std::uint32_t Rotl(std::uint32_t x, int c) { return (x << c) | (x >> (32 - c)); }

// Sine-derived round constants of RFC 1321 section 3.4: floor(|sin(i + 1)| * 2^32).
const std::array<std::uint32_t, 64>& RoundConstants() {
  static const std::array<std::uint32_t, 64> k = [] {
    std::array<std::uint32_t, 64> t{};
    for (int i = 0; i < 64; ++i) t[i] = static_cast<std::uint32_t>(std::floor(std::fabs(std::sin(i + 1.0)) * 4294967296.0));
    return t;
  }();
  return k;
}

const std::set<std::string>& Builtins() {
  static const std::set<std::string> b{"bool",   "int8",   "uint8",   "int16",   "uint16", "int32",  "uint32", "int64",
                                       "uint64", "float32", "float64", "string", "time",   "duration", "byte", "char"};
  return b;
}

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

// Splits a full definition into type name -> own text; the first section belongs to `main_type`.
std::map<std::string, std::string> SplitDefinition(const std::string& main_type, const std::string& full) {
  std::map<std::string, std::string> sections;
  std::string current = main_type, text, line;
  std::istringstream in(full);
  bool expect_msg = false;
  while (std::getline(in, line)) {
    const std::string t = Trim(line);
    if (t.size() >= 10 && t.find_first_not_of('=') == std::string::npos) {
      sections[current] = text;
      text.clear();
      expect_msg = true;
      continue;
    }
    if (expect_msg && t.rfind("MSG:", 0) == 0) {
      current = Trim(t.substr(4));
      expect_msg = false;
      continue;
    }
    text += line + "\n";
  }
  sections[current] = text;
  return sections;
}

std::string Resolve(const std::string& type, const std::string& package) {
  if (type.find('/') != std::string::npos) return type;
  if (type == "Header") return "std_msgs/Header";
  return package + "/" + type;
}

std::string Md5Of(const std::string& type, const std::map<std::string, std::string>& sections,
                  std::map<std::string, std::string>& memo, int depth) {
  if (auto it = memo.find(type); it != memo.end()) return it->second;
  auto sec = sections.find(type);
  if (sec == sections.end()) throw std::invalid_argument("message definition lacks the section 'MSG: " + type + "'");
  if (depth > 64) throw std::invalid_argument("message definition nests too deeply at " + type);
  const std::string package = type.substr(0, type.find('/'));
  std::string constants, fields, raw;
  std::istringstream in(sec->second);
  while (std::getline(in, raw)) {
    std::string line = raw;
    std::istringstream words(Trim(line));
    std::string ftype;
    words >> ftype;
    if (ftype.empty() || ftype[0] == '#') continue;
    std::string rest;
    std::getline(words, rest);
    const auto eq = rest.find('=');
    if (eq != std::string::npos) {  // constant: "type NAME=value"
      const std::string name = Trim(rest.substr(0, eq));
      std::string value = rest.substr(eq + 1);
      if (ftype != "string") value = Trim(value.substr(0, value.find('#')));
      else value = Trim(value);
      constants += ftype + " " + name + "=" + value + "\n";
      continue;
    }
    const std::string name = Trim(rest.substr(0, rest.find('#')));
    if (name.empty() || name.find_first_of(" \t") != std::string::npos) {
      throw std::invalid_argument(type + ": cannot parse the definition line '" + Trim(raw) + "'");
    }
    const std::string bare = ftype.substr(0, ftype.find('['));
    if (Builtins().count(bare) != 0) {
      fields += ftype + " " + name + "\n";
    } else {
      fields += Md5Of(Resolve(bare, package), sections, memo, depth + 1) + " " + name + "\n";
    }
  }
  std::string text = constants + fields;
  while (!text.empty() && text.back() == '\n') text.pop_back();
  const std::string md5 = Md5Hex(text);
  memo[type] = md5;
  return md5;
}

}  // namespace

std::string Md5Hex(std::string_view data) {
  static constexpr int kShift[64] = {7, 12, 17, 22, 7, 12, 17, 22, 7, 12, 17, 22, 7, 12, 17, 22,
                                     5, 9,  14, 20, 5, 9,  14, 20, 5, 9,  14, 20, 5, 9,  14, 20,
                                     4, 11, 16, 23, 4, 11, 16, 23, 4, 11, 16, 23, 4, 11, 16, 23,
                                     6, 10, 15, 21, 6, 10, 15, 21, 6, 10, 15, 21, 6, 10, 15, 21};
  const auto& k = RoundConstants();
  std::uint32_t h[4] = {0x67452301u, 0xefcdab89u, 0x98badcfeu, 0x10325476u};
  std::vector<std::uint8_t> msg(data.begin(), data.end());
  const std::uint64_t bits = static_cast<std::uint64_t>(data.size()) * 8u;
  msg.push_back(0x80);
  while (msg.size() % 64 != 56) msg.push_back(0);
  for (int i = 0; i < 8; ++i) msg.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
  for (std::size_t block = 0; block < msg.size(); block += 64) {
    std::uint32_t m[16];
    for (int i = 0; i < 16; ++i) {
      const std::uint8_t* p = &msg[block + 4 * static_cast<std::size_t>(i)];
      m[i] = p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
    }
    std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3];
    for (int i = 0; i < 64; ++i) {
      std::uint32_t f = 0;
      int g = 0;
      if (i < 16) {
        f = (b & c) | (~b & d);
        g = i;
      } else if (i < 32) {
        f = (d & b) | (~d & c);
        g = (5 * i + 1) % 16;
      } else if (i < 48) {
        f = b ^ c ^ d;
        g = (3 * i + 5) % 16;
      } else {
        f = c ^ (b | ~d);
        g = (7 * i) % 16;
      }
      f = f + a + k[i] + m[g];
      a = d;
      d = c;
      c = b;
      b = b + Rotl(f, kShift[i]);
    }
    h[0] += a;
    h[1] += b;
    h[2] += c;
    h[3] += d;
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (std::uint32_t w : h) {
    for (int i = 0; i < 4; ++i) {
      const auto byte = static_cast<std::uint8_t>(w >> (8 * i));
      out += kHex[byte >> 4];
      out += kHex[byte & 15];
    }
  }
  return out;
}

std::string RosMd5(const std::string& type_name, const std::string& full_definition) {
  const auto sections = SplitDefinition(type_name, full_definition);
  std::map<std::string, std::string> memo;
  return Md5Of(type_name, sections, memo, 0);
}

}  // namespace mwf::ros_msgs
