#include "bench/export/json_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

namespace mwf::exporter {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("mwf_json_io_test_" + name)).string();
}

TEST(JsonIo, WritesOrderedIndentedEscapedAndReadsBack) {
  Json j;
  j["zeta"] = 1;
  j["alpha"] = "a \"quoted\" \\ path\n";
  j["nested"] = {{"b", true}, {"a", nullptr}};
  const std::string path = TempPath("roundtrip.json");
  WriteJsonFile(path, j);
  std::ifstream f(path);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "{\n  \"zeta\": 1,\n  \"alpha\": \"a \\\"quoted\\\" \\\\ path\\n\",\n  \"nested\": {\n    \"b\": true,\n"
                  "    \"a\": null\n  }\n}\n");
  EXPECT_EQ(ReadJsonFile(path), j);
  std::filesystem::remove(path);
}

TEST(JsonIo, NonFiniteNumbersBecomeNull) {
  Json j;
  j["nan"] = std::numeric_limits<double>::quiet_NaN();
  j["inf"] = NumberG(HUGE_VAL);
  EXPECT_EQ(j.dump(), "{\"nan\":null,\"inf\":null}");
}

TEST(JsonIo, ErrorsNameTheFile) {
  EXPECT_EQ(ErrorOf([] { WriteJsonFile("/nonexistent-dir/x.json", Json::object()); }),
            "/nonexistent-dir/x.json: cannot open for writing");
  EXPECT_EQ(ErrorOf([] { ReadJsonFile("/nonexistent-dir/x.json"); }), "/nonexistent-dir/x.json: cannot open for reading");
  const std::string path = TempPath("bad.json");
  std::ofstream(path) << "{\"a\": 1,\n \"b\": }";
  const std::string e = ErrorOf([&] { ReadJsonFile(path); });
  EXPECT_EQ(e.rfind(path + ": not valid JSON: ", 0), 0u) << e;
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  std::filesystem::remove(path);
  EXPECT_EQ(ErrorOf([] { ParseJson("", "metrics.json"); }).rfind("metrics.json: not valid JSON: ", 0), 0u);
}

TEST(JsonIo, NumbersAreWhatPrintfPrinted) {
  EXPECT_EQ(NumberG(2.38174123).dump(), "2.38174");
  EXPECT_EQ(NumberG(1.2000123e-7), 1.20001e-07);
  EXPECT_EQ(NumberG(296203.0).dump(), "296203");  // printed "296203": an integer
  EXPECT_TRUE(NumberG(-3.0).is_number_integer());
  EXPECT_EQ(NumberG(1234567.0).dump(), "1234570.0");  // printed "1.23457e+06": a double
  EXPECT_TRUE(NumberG(1e9).is_number_float());
  EXPECT_EQ(NumberF(6.12000049, 4), 6.12);
  EXPECT_TRUE(NumberF(1.0, 6).is_number_float());  // printed "1.000000"
  EXPECT_EQ(NumberF(-0.0007271, 6), -0.000727);
  EXPECT_TRUE(NumberF(std::nan(""), 4).is_null());
  EXPECT_THROW(NumberG(1.0, 18), std::invalid_argument);
}

}  // namespace
}  // namespace mwf::exporter
