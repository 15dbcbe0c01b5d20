// Helpers shared by the scenario loader tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/config/yaml_reader.hpp"

namespace mwf::testing_util {

// The message of the ConfigError thrown by f ("" if none).
inline std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

// Writes `text` to a fresh file `name` in a per-test temporary folder; returns its path.
inline std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "mwf_scenario" / (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace mwf::testing_util

// Asserts that `msg` contains `fragment`.
#define EXPECT_HAS(msg, fragment) EXPECT_NE((msg).find(fragment), std::string::npos) << "message: " << (msg)
