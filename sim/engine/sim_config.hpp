// The resolved configuration of one simulation: physics step, robot, laser, odometry and scripted
// driver, read from a scenario's `parameters` (sections sim, robot, laser, odometry, driver).
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <string>

#include "sim/robot/robot_config.hpp"
#include "sim/sensors/laser_config.hpp"
#include "sim/sensors/wheel_odometry.hpp"

namespace mwf::scenario {
struct Scenario;
}

namespace mwf::sim {

// The scripted drive of the robot along its scenario route (sim/engine/scripted_driver.hpp).
struct DriverConfig {
  double lookahead_m = 0.6;               // the reference point leads the robot by at most this (arc length)
  double gain_per_s = 1.0;                // forward speed = gain · (distance to reference − stop_gap_m)
  double stop_gap_m = 0.05;
  double turn_in_place_rad = 1.0;         // reference bearing beyond which the robot turns on the spot
  double people_stop_distance_m = 0.8;    // stop while a person is this close ahead of the front...
  double people_stop_half_width_m = 0.5;  // ...and within this distance of the centre line
};

struct SimConfig {
  double physics_rate_hz = 200.0;  // fixed Box2D step; laser and odometry rates must divide it
  RobotConfig robot;
  LaserConfig laser;
  OdometryConfig odometry;
  DriverConfig driver;

  double step_s() const { return 1.0 / physics_rate_hz; }
};

// The sections of a scenario's `parameters` that LoadSimConfig reads.
inline constexpr std::array<const char*, 5> kSimParameterSections = {"sim", "robot", "laser", "odometry", "driver"};

// Reads `parameters` (a mapping or null) from file `file` over `base`; keys of other modules are
// left alone. Validates that laser and odometry rates divide the physics rate.
SimConfig LoadSimConfig(const YAML::Node& parameters, const std::string& file, SimConfig base);
// The scenario's configuration: robot type and footprint from its robot spec, then its parameters.
SimConfig SimConfigFor(const scenario::Scenario& scenario);
// Every field of `config` as a YAML mapping (sim, robot, laser, odometry, driver) that
// LoadSimConfig reads back to the same values.
YAML::Node SimConfigToYaml(const SimConfig& config);
// Ticks of the physics step per period of a sensor at rate_hz (throws unless whole).
int TicksPerPeriod(double physics_rate_hz, double rate_hz, const std::string& what);

}  // namespace mwf::sim
