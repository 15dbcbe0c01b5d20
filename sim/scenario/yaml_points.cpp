#include "sim/scenario/yaml_points.hpp"

#include <cmath>

#include "core/config/yaml_reader.hpp"

namespace mwf::world {
namespace {
[[noreturn]] void Bad(const YAML::Node& n, const std::string& file, const std::string& key, const std::string& what) {
  std::string got = n.IsScalar() ? "'" + n.Scalar() + "'" : n.IsSequence() ? "a list of " + std::to_string(n.size())
                                                            : n.IsMap()    ? "a mapping"
                                                                           : "nothing";
  throw config::ConfigError(config::Where(file, n, key) + ": expected " + what + ", got " + got);
}

// One coordinate of a point or pose, within ±kMaxCoordinateM.
double Coordinate(const YAML::Node& n, const std::string& file, const std::string& key) {
  const double v = config::ConvertNode<double>(n, file, key);
  if (std::abs(v) > kMaxCoordinateM) Bad(n, file, key, "a coordinate in [-1e5, 1e5] m");
  return v;
}
}  // namespace

Eigen::Vector2d ReadPoint(const YAML::Node& n, const std::string& file, const std::string& key_path) {
  if (!n.IsSequence() || n.size() != 2) Bad(n, file, key_path, "a point [x, y] in metres");
  return {Coordinate(n[0], file, key_path + "[0]"), Coordinate(n[1], file, key_path + "[1]")};
}

std::vector<Eigen::Vector2d> ReadPoints(const YAML::Node& n, const std::string& file, const std::string& key_path) {
  if (!n.IsSequence() || n.size() == 0) Bad(n, file, key_path, "a list of points [[x, y], ...]");
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(ReadPoint(n[i], file, key_path + "[" + std::to_string(i) + "]"));
  return out;
}

Pose2 ReadPose(const YAML::Node& n, const std::string& file, const std::string& key_path, bool theta_optional,
               bool* has_theta) {
  const bool ok = n.IsSequence() && (n.size() == 3 || (theta_optional && n.size() == 2));
  if (!ok) Bad(n, file, key_path, theta_optional ? "a pose [x, y] or [x, y, theta] (m, m, rad)" : "a pose [x, y, theta] (m, m, rad)");
  Pose2 p;
  p.x = Coordinate(n[0], file, key_path + "[0]");
  p.y = Coordinate(n[1], file, key_path + "[1]");
  if (has_theta) *has_theta = n.size() == 3;
  if (n.size() == 3) p.theta = WrapAngle(config::ConvertNode<double>(n[2], file, key_path + "[2]"));
  return p;
}

}  // namespace mwf::world
