#include "core/config/yaml_override.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/config/testing/error_of.hpp"

#include "core/config/yaml_reader.hpp"

namespace mwf::config {
namespace {

std::string ErrorOf(const std::function<void()>& f) { return testing::ErrorOf<ConfigError>(f); }

TEST(YamlOverride, SetsNewAndExistingKeysAndCreatesMappings) {
  Document d = LoadString("filter:\n  zeta_m: 0.35\n  mode: people\nrbpf:\n", "s.yaml");
  ApplyOverride(d.root, ParseOverride("filter.zeta_m=0.5"));
  ApplyOverride(d.root, ParseOverride("rbpf.matcher.coarse_levels=3"));
  ApplyOverride(d.root, ParseOverride("faults.scan_dropouts=[[1, 2.5]]"));
  ApplyOverride(d.root, ParseOverride("follow.enabled=true"));
  EXPECT_EQ(d.root["filter"]["zeta_m"].as<double>(), 0.5);
  EXPECT_EQ(d.root["filter"]["mode"].as<std::string>(), "people");  // untouched sibling
  EXPECT_EQ(d.root["rbpf"]["matcher"]["coarse_levels"].as<int>(), 3);
  EXPECT_EQ(d.root["faults"]["scan_dropouts"][0][1].as<double>(), 2.5);
  EXPECT_TRUE(d.root["follow"]["enabled"].as<bool>());
  // The value read back through a MapReader, as a module would.
  MapReader r(d.root, d.file);
  MapReader f = r.Child("filter");
  double zeta = 0;
  f.Optional("zeta_m", zeta);
  EXPECT_EQ(zeta, 0.5);
}

TEST(YamlOverride, ValueErrorsNameTheArgumentAndTheKey) {
  Document d = LoadString("filter:\n  zeta_m: 0.35\n", "s.yaml");
  const std::vector<Override> o = {ParseOverride("filter.zeta_m=wide")};
  ApplyOverride(d.root, o[0], "parameters");
  MapReader r(d.root, d.file, "parameters");
  MapReader f = r.Child("filter");
  double zeta = 0;
  const std::string e = ErrorOf([&] { f.Optional("zeta_m", zeta); });
  // No file position: the value did not come from the file.
  EXPECT_EQ(NameOverrides(e, o, "parameters"),
            "--set filter.zeta_m=wide: key 'parameters.filter.zeta_m': expected a number, got 'wide'");
  // An unrelated message is left as it is.
  EXPECT_EQ(NameOverrides("s.yaml:3:4: key 'parameters.tracker.q': expected a number", o, "parameters"),
            "s.yaml:3:4: key 'parameters.tracker.q': expected a number");
}

TEST(YamlOverride, UnknownKeysAndSectionsAreNamed) {
  const std::vector<Override> o = {ParseOverride("filtr.zeta_m=0.3"), ParseOverride("filter.zeta=0.3")};
  EXPECT_EQ(NameOverrides("s.yaml:1:1: key 'parameters.filtr': unknown key", o, "parameters"),
            "--set filtr.zeta_m=0.3: key 'parameters.filtr': unknown key");
  EXPECT_EQ(NameOverrides("s.yaml:2:3: key 'parameters.filter.zeta': unknown key", o, "parameters"),
            "--set filter.zeta=0.3: key 'parameters.filter.zeta': unknown key");
}

TEST(YamlOverride, WithOverrideNamesKeepsTheExceptionTypeAndRenamesTheMessage) {
  const std::vector<Override> o = {ParseOverride("rbpf.particles=x")};
  const std::vector<Override> keys_only = {ParseOverride("particles=x")};
  EXPECT_EQ(ErrorOf([&] {
              WithOverrideNames(o, "parameters", [] { throw ConfigError("s.yaml:1:1: key 'parameters.rbpf.particles': bad"); });
            }),
            "--set rbpf.particles=x: key 'parameters.rbpf.particles': bad");
  try {
    WithOverrideNames(keys_only, "", [] { throw std::invalid_argument("c.yaml: key 'particles': must be > 0"); });
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--set particles=x: key 'particles': must be > 0");
  }
  // Without overrides, or about another key, the message stays as it was.
  EXPECT_EQ(ErrorOf([] { WithOverrideNames({}, "", [] { throw ConfigError("c.yaml:2:3: key 'particles': bad"); }); }),
            "c.yaml:2:3: key 'particles': bad");
  EXPECT_EQ(ErrorOf([&] { WithOverrideNames(o, "parameters", [] { throw ConfigError("s.yaml:2:3: key 'parameters.tracker.q': bad"); }); }),
            "s.yaml:2:3: key 'parameters.tracker.q': bad");
  EXPECT_NO_THROW(WithOverrideNames(o, "parameters", [] {}));
}

TEST(YamlOverride, MalformedArgumentsAreClearErrors) {
  EXPECT_EQ(ErrorOf([] { ParseOverride("filter.zeta_m"); }),
            "--set filter.zeta_m: expected KEY.PATH=VALUE, e.g. filter.zeta_m=0.3");
  EXPECT_EQ(ErrorOf([] { ParseOverride("filter..zeta_m=1"); }),
            "--set filter..zeta_m=1: empty key in 'filter..zeta_m'; expected KEY.PATH=VALUE, e.g. filter.zeta_m=0.3");
  EXPECT_EQ(ErrorOf([] { ParseOverride("=1"); }), "--set =1: empty key in ''; expected KEY.PATH=VALUE, e.g. filter.zeta_m=0.3");
  EXPECT_EQ(ErrorOf([] { ParseOverride("filter.zeta_m="); }), "--set filter.zeta_m=: no value after '='");
  EXPECT_NE(ErrorOf([] { ParseOverride("faults.scan_dropouts=[[1, 2"); }).find("the value is not valid YAML"),
            std::string::npos);
  Document d = LoadString("filter:\n  zeta_m: 0.35\n", "s.yaml");
  EXPECT_EQ(ErrorOf([&] { ApplyOverride(d.root, ParseOverride("filter.zeta_m.x=1"), "parameters"); }),
            "--set filter.zeta_m.x=1: key 'parameters.filter.zeta_m' holds a value, not a mapping of keys");
}

// A config file on top of another: one override per value, below the prefix, named by file position.
TEST(YamlOverride, FileValuesBecomeOverridesNamedByTheirPosition) {
  const std::string path = ::testing::TempDir() + "/mwf_yaml_override_test.yaml";
  std::ofstream(path) << "particles: 10\nmatcher: {sigma: 0.1}\nfaults:\n  scan_dropouts: [[1, 2]]\nempty: {}\n";
  const std::vector<Override> o = OverridesFromFile(path, {"rbpf"});
  ASSERT_EQ(o.size(), 3u);  // an empty mapping sets nothing; a list is one value
  EXPECT_EQ(o[0].keys, (std::vector<std::string>{"rbpf", "particles"}));
  EXPECT_EQ(o[0].source, path + ":1:12");
  EXPECT_EQ(o[1].keys, (std::vector<std::string>{"rbpf", "matcher", "sigma"}));
  EXPECT_EQ(o[2].value[0][1].as<double>(), 2.0);
  // Applied over a scenario's parameters, a value keeps its siblings; its errors name the file.
  Document d = LoadString("rbpf:\n  matcher: {kernel_size: 2}\n", "s.yaml");
  for (const Override& x : o) ApplyOverride(d.root, x, "parameters");
  EXPECT_EQ(d.root["rbpf"]["matcher"]["kernel_size"].as<int>(), 2);
  EXPECT_EQ(d.root["rbpf"]["matcher"]["sigma"].as<double>(), 0.1);
  EXPECT_EQ(NameOverrides("s.yaml:1:1: key 'parameters.rbpf.particles': expected a number", o, "parameters"),
            path + ":1:12: key 'parameters.rbpf.particles': expected a number");
  std::ofstream(path) << "";
  EXPECT_TRUE(OverridesFromFile(path).empty());
  std::ofstream(path) << "3\n";
  EXPECT_EQ(ErrorOf([&] { OverridesFromFile(path); }), path + ":1:1: expected a mapping of keys at the top");
  std::ofstream(path) << "a: 1\na: 2\n";
  EXPECT_NE(ErrorOf([&] { OverridesFromFile(path); }).find("duplicate"), std::string::npos);
}

}  // namespace
}  // namespace mwf::config
