// Reading points and poses from YAML lists ([x, y], [x, y, theta]) with file:line:col messages.
// Internal to the scenario loaders.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/types/pose2.hpp"
#include "sim/scenario/geometry.hpp"

namespace mwf::world {

// [x, y] in metres with |x|, |y| <= kMaxCoordinateM (sim/scenario/geometry.hpp); throws
// config::ConfigError naming file:line:col and `key_path` otherwise.
Eigen::Vector2d ReadPoint(const YAML::Node& n, const std::string& file, const std::string& key_path);
// A list of [x, y] points (at least one).
std::vector<Eigen::Vector2d> ReadPoints(const YAML::Node& n, const std::string& file, const std::string& key_path);
// [x, y, theta] (theta in rad; x, y bounded as in ReadPoint); [x, y] allowed when theta_optional, leaving *has_theta false.
Pose2 ReadPose(const YAML::Node& n, const std::string& file, const std::string& key_path, bool theta_optional,
               bool* has_theta);

}  // namespace mwf::world
