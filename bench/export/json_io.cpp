#include "bench/export/json_io.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mwf::exporter {

void WriteJsonFile(const std::string& path, const Json& json) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << json.dump(2) << '\n';
  f.close();
  if (!f) throw std::runtime_error(path + ": write failed");
}

Json ParseJson(const std::string& text, const std::string& what) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw std::runtime_error(what + ": not valid JSON: " + e.what());
  }
}

Json ReadJsonFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open for reading");
  std::ostringstream text;
  text << f.rdbuf();
  if (f.bad()) throw std::runtime_error(path + ": read failed");
  return ParseJson(text.str(), path);
}

namespace {

Json Printed(double v, const char* format, int digits) {
  if (digits < 0 || digits > 17) throw std::invalid_argument("JSON number: precision must be in [0, 17]");
  if (!std::isfinite(v)) return nullptr;
  char b[400];  // "%.{d}f" of the largest double with d <= 17 fits (309 digits + point + 17)
  std::snprintf(b, sizeof b, format, digits, v);
  const std::string text = b;
  // An integer in JSON's grammar: digits after an optional minus sign, and in int64's range.
  if (text.find_first_not_of("-0123456789") == std::string::npos && text.size() < 19) return std::stoll(text);
  return std::strtod(b, nullptr);
}

}  // namespace

Json NumberG(double v, int significant) { return Printed(v, "%.*g", significant); }
Json NumberF(double v, int decimals) { return Printed(v, "%.*f", decimals); }

}  // namespace mwf::exporter
