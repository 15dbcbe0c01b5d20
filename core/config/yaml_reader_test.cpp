#include "core/config/yaml_reader.hpp"

#include <gtest/gtest.h>

#include "core/config/testing/error_of.hpp"

namespace mwf::config {
namespace {

std::string ErrorOf(const std::function<void()>& f) { return testing::ErrorOf<ConfigError>(f); }

TEST(YamlReader, ReadsValuesAndKeepsDefaults) {
  const Document d = LoadString("a: 1.5\nn: 3\nname: x\nlist: [1, 2]\nsub:\n  b: true\n", "t.yaml");
  MapReader r(d.root, d.file);
  double a = 0, missing = 7;
  int n = 0;
  r.Optional("a", a);
  r.Optional("missing", missing);
  r.Optional("n", n);
  EXPECT_EQ(r.Required<std::string>("name"), "x");
  EXPECT_EQ(r.Required<std::vector<double>>("list"), (std::vector<double>{1, 2}));
  MapReader sub = r.Child("sub");
  EXPECT_TRUE(sub.Required<bool>("b"));
  sub.Finish();
  r.Finish();
  EXPECT_EQ(a, 1.5);
  EXPECT_EQ(missing, 7);
  EXPECT_EQ(n, 3);
}

TEST(YamlReader, DuplicateKeyNamesLine) {
  const std::string e = ErrorOf([] { LoadString("a: 1\nb:\n  c: 1\n  c: 2\n", "dup.yaml"); });
  EXPECT_NE(e.find("dup.yaml:4:3"), std::string::npos) << e;
  EXPECT_NE(e.find("duplicate key 'c'"), std::string::npos) << e;
}

TEST(YamlReader, SameKeyInSiblingMappingsIsFine) {
  EXPECT_NO_THROW(LoadString("p:\n  - {x: 1, y: 2}\n  - {x: 3, y: 4}\nq: {x: 1}\n", "ok.yaml"));
}

TEST(YamlReader, SyntaxErrorNamesLine) {
  const std::string e = ErrorOf([] { LoadString("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("syntax error"), std::string::npos) << e;
}

TEST(YamlReader, WrongTypeNamesKeyAndLine) {
  const Document d = LoadString("robot:\n  speed: fast\n", "w.yaml");
  MapReader r(d.root, d.file);
  MapReader robot = r.Child("robot");
  double v = 0;
  const std::string e = ErrorOf([&] { robot.Optional("speed", v); });
  EXPECT_EQ(e, "w.yaml:2:10: key 'robot.speed': expected a number, got 'fast'");
}

TEST(YamlReader, UnknownKeyRejected) {
  const Document d = LoadString("a: 1\nbogus: 2\n", "u.yaml");
  MapReader r(d.root, d.file);
  double a = 0;
  r.Optional("a", a);
  const std::string e = ErrorOf([&] { r.Finish(); });
  EXPECT_NE(e.find("u.yaml:2:1: key 'bogus': unknown key"), std::string::npos) << e;
}

// A key that is a list or a mapping (YAML's "? [a, b]") is named by line, not a yaml-cpp conversion error.
TEST(YamlReader, NonScalarKeyNamesLine) {
  const Document d = LoadString("a: 1\n? [x, y]\n: 2\n", "k.yaml");
  MapReader r(d.root, d.file);
  double a = 0;
  r.Optional("a", a);
  const std::string e = ErrorOf([&] { r.Finish(); });
  EXPECT_NE(e.find("k.yaml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a plain key (a name), got a list"), std::string::npos) << e;
}

TEST(YamlReader, ExpectAndMissingRequired) {
  const Document d = LoadString("size: -2\n", "e.yaml");
  MapReader r(d.root, d.file);
  const double s = r.Required<double>("size");
  EXPECT_EQ(ErrorOf([&] { r.Expect(s > 0, "size", "a positive size in metres"); }),
            "e.yaml:1:7: key 'size': expected a positive size in metres, got '-2'");
  EXPECT_NE(ErrorOf([&] { r.Required<int>("count"); }).find("key 'count': missing required key"), std::string::npos);
  unsigned u = 0;
  EXPECT_NE(ErrorOf([&] { r.Optional("size", u); }).find("non-negative whole number"), std::string::npos);
}

TEST(YamlReader, ReadChecksTheRange) {
  const Document d = LoadString("tracker:\n  gate_m: -1\n  n: 0\n  c: 1\n  ok: 0.5\n", "r.yaml");
  MapReader root(d.root, d.file);
  MapReader r = root.Child("tracker");
  double v = 0.3;
  EXPECT_EQ(ErrorOf([&] { r.Read("gate_m", &v, AtLeast(0.0)); }),
            "r.yaml:2:11: key 'tracker.gate_m': expected a number >= 0, got '-1'");
  int n = 3;
  EXPECT_EQ(ErrorOf([&] { r.Read("n", &n, InRange(1, 10)); }),
            "r.yaml:3:6: key 'tracker.n': expected a whole number in [1, 10], got '0'");
  double c = 0;
  EXPECT_EQ(ErrorOf([&] { r.Read("c", &c, AtLeast(0.0).Below(1.0)); }),
            "r.yaml:4:6: key 'tracker.c': expected a number in [0, 1), got '1'");
  double ok = 0;
  EXPECT_TRUE(r.Read("ok", &ok, Greater(0.0).AtMost(0.5)));
  EXPECT_EQ(ok, 0.5);
  // An absent key keeps its value, which is checked too (the error then names the mapping).
  double kept = 2.0;
  EXPECT_FALSE(r.Read("absent", &kept, AtMost(2.0)));
  EXPECT_NE(ErrorOf([&] { r.Read("absent", &kept, Below(2.0)); }).find("key 'tracker.absent': expected a number < 2"),
            std::string::npos);
}

TEST(YamlReader, RangeBounds) {
  EXPECT_TRUE(AtLeast(0.0).Contains(0.0));
  EXPECT_FALSE(Greater(0.0).Contains(0.0));
  EXPECT_FALSE(Greater(0.0).Below(1.0).Contains(1.0));
  EXPECT_TRUE(InRange(0.0, 1.0).Contains(1.0));
  EXPECT_FALSE(InRange(0.0, 1.0).Contains(std::nan("")));
  EXPECT_EQ(Greater(0.0).Below(1.0).Describe(), "in (0, 1)");
  EXPECT_EQ(InRange(0.001, 1e6).Describe(), "in [0.001, 1e+06]");
}

TEST(YamlReader, NumbersAreWrittenShortestAndReadBackExactly) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(1.0), "1.0");
  EXPECT_EQ(FormatNumber(-0.0), "-0.0");
  EXPECT_EQ(FormatNumber(1e6), "1e+06");
  EXPECT_EQ(FormatNumber(0.85f), "0.85");
  EXPECT_EQ(FormatNumber(-0.85f / 3.0f), "-0.28333333");
  for (const double v : {0.1, 1.0 / 3.0, 0.0174533, 1e-300, -2.5e17}) {
    YAML::Node n;
    n["v"] = NumberNode(v);
    const Document d = LoadString(YAML::Dump(n), "n.yaml");
    EXPECT_EQ(ConvertNode<double>(d.root["v"], d.file, "v"), v);
  }
  const float f = -0.85f / 3.0f;
  YAML::Node n;
  n["v"] = NumberNode(f);
  EXPECT_EQ(ConvertNode<float>(LoadString(YAML::Dump(n), "f.yaml").root["v"], "f.yaml", "v"), f);
}

TEST(YamlReader, MissingChildReadsAsEmptyMapping) {
  const Document d = LoadString("a: 1\n", "m.yaml");
  const YAML::Node& root = d.root;
  MapReader r(root["absent"], d.file, "absent");  // a zombie node
  double v = 3;
  EXPECT_FALSE(r.Optional("x", v));
  EXPECT_FALSE(r.Has("x"));
  r.Finish();
}

TEST(YamlReader, MissingFile) {
  EXPECT_EQ(ErrorOf([] { LoadFile("/nonexistent/x.yaml"); }), "/nonexistent/x.yaml: cannot open file");
}

}  // namespace
}  // namespace mwf::config
