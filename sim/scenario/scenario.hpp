// A simulation scenario (format: worlds/README.md): the world, the robot (type, start, scripted
// route), the people and their scripts, duration, seed and module parameter overrides.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "agents/crowd.hpp"
#include "agents/route.hpp"
#include "core/types/pose2.hpp"
#include "sim/scenario/geometry.hpp"

namespace mwf::scenario {

enum class RobotType { kDingoD, kDingoO };  // Clearpath Dingo differential / omnidirectional

// Footprint of a robot type (rectangle centred on the base frame, length along x).
struct Footprint {
  double length_m = 0.552;
  double width_m = 0.520;
};
Footprint RobotFootprint(RobotType type);
// "dingo-d" / "dingo-o".
const char* RobotTypeName(RobotType type);

// The robot's scripted drive (used until the follower drives it): waypoints after the start pose
// with an acceleration-limited, smooth speed profile (agents::RouteFollower semantics).
struct RobotRoute {
  std::vector<agents::Waypoint> waypoints;
  double cruise_speed_mps = 0.3;   // speed where a waypoint gives none
  double accel_mps2 = 0.3;
  double turn_radius_m = 0.6;
  double lateral_accel_mps2 = 0.3;
};

struct RobotSpec {
  RobotType type = RobotType::kDingoD;
  Pose2 start;
  RobotRoute route;
  Footprint footprint;
};

struct Scenario {
  std::string name;        // file stem unless given
  std::string file;        // path of the scenario file
  std::string world_file;  // resolved path of the geometry file
  world::Geometry geometry;
  RobotSpec robot;
  std::vector<agents::PersonSpec> people;
  double duration_s = 60.0;
  std::uint64_t seed = 1;
  // Module parameter overrides, a mapping of module name -> mapping (e.g. laser:, odometry:),
  // validated by the modules that read them; `parameters_file` is for their messages.
  YAML::Node parameters;
  std::string parameters_file;
};

// Loads and validates a scenario file and its world; throws config::ConfigError with
// "file:line:col: key '...': expected ..." on any problem.
Scenario LoadScenario(const std::string& path);

}  // namespace mwf::scenario
