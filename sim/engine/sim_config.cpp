#include "sim/engine/sim_config.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/scenario/scenario.hpp"

namespace mwf::sim {
namespace {

DriverConfig LoadDriverConfig(config::MapReader& r, DriverConfig c) {
  r.Read("lookahead_m", &c.lookahead_m, config::Greater(0.0));
  r.Read("gain_per_s", &c.gain_per_s, config::Greater(0.0));
  r.Read("stop_gap_m", &c.stop_gap_m, config::AtLeast(0.0).Below(c.lookahead_m));  // below lookahead_m
  r.Read("turn_in_place_rad", &c.turn_in_place_rad, config::Greater(0.0));
  r.Read("people_stop_distance_m", &c.people_stop_distance_m, config::AtLeast(0.0));
  r.Read("people_stop_half_width_m", &c.people_stop_half_width_m, config::AtLeast(0.0));
  r.Finish();
  return c;
}

}  // namespace

int TicksPerPeriod(double physics_rate_hz, double rate_hz, const std::string& what) {
  const double ticks = physics_rate_hz / rate_hz;
  const long rounded = std::lround(ticks);
  if (rounded < 1 || std::abs(ticks - static_cast<double>(rounded)) > 1e-9)
    throw config::ConfigError(what + " (" + std::to_string(rate_hz) + " Hz) must divide sim.physics_rate_hz (" +
                              std::to_string(physics_rate_hz) + " Hz) into a whole number of steps");
  return static_cast<int>(rounded);
}

SimConfig LoadSimConfig(const YAML::Node& parameters, const std::string& file, SimConfig c) {
  const YAML::Node root = parameters.IsDefined() && !parameters.IsNull() ? parameters : YAML::Node(YAML::NodeType::Map);
  config::MapReader params(root, file, "parameters");
  {
    auto r = params.Child("sim");
    r.Read("physics_rate_hz", &c.physics_rate_hz, config::InRange(20.0, 10000.0));
    r.Finish();
  }
  {
    auto r = params.Child("robot");
    c.robot = LoadRobotConfig(r, c.robot);
  }
  {
    auto r = params.Child("laser");
    c.laser = LoadLaserConfig(r, c.laser);
  }
  {
    auto r = params.Child("odometry");
    c.odometry = LoadOdometryConfig(r, c.odometry);
  }
  {
    auto r = params.Child("driver");
    c.driver = LoadDriverConfig(r, c.driver);
  }
  // Sensor periods must be whole physics steps; the message points at the sensor's rate key.
  const auto check_rate = [&](const char* section, double rate_hz) {
    const double ticks = c.physics_rate_hz / rate_hz;
    if (std::abs(ticks - std::round(ticks)) <= 1e-9 && std::round(ticks) >= 1.0) return;
    auto r = params.Child(section);
    r.Fail("rate_hz", "expected a rate dividing sim.physics_rate_hz (" + std::to_string(c.physics_rate_hz) +
                                                  " Hz) into whole steps, e.g. 10, 20, 25, 40, 50 Hz at 200 Hz; got " +
                                                  std::to_string(rate_hz) + " Hz");
  };
  check_rate("laser", c.laser.rate_hz);
  check_rate("odometry", c.odometry.rate_hz);
  return c;
}

SimConfig SimConfigFor(const scenario::Scenario& s) {
  SimConfig base;
  base.robot = DingoConfig(s.robot.type == scenario::RobotType::kDingoO ? BaseType::kDingoO : BaseType::kDingoD);
  base.robot.length_m = s.robot.footprint.length_m;
  base.robot.width_m = s.robot.footprint.width_m;
  return LoadSimConfig(s.parameters, s.parameters_file.empty() ? s.file : s.parameters_file, base);
}

YAML::Node SimConfigToYaml(const SimConfig& c) {
  YAML::Node n;
  n["sim"]["physics_rate_hz"] = c.physics_rate_hz;
  YAML::Node r = n["robot"];
  r["length_m"] = c.robot.length_m;
  r["width_m"] = c.robot.width_m;
  r["mass_kg"] = c.robot.mass_kg;
  r["max_speed_mps"] = c.robot.max_speed_mps;
  r["max_accel_mps2"] = c.robot.max_accel_mps2;
  r["max_yaw_rate_rps"] = c.robot.max_yaw_rate_rps;
  r["max_yaw_accel_rps2"] = c.robot.max_yaw_accel_rps2;
  r["command_timeout_s"] = c.robot.command_timeout_s;
  YAML::Node l = n["laser"];
  l["frame_id"] = c.laser.frame_id;
  l["fov_deg"] = c.laser.fov_deg;
  l["resolution_deg"] = c.laser.resolution_deg;
  l["rate_hz"] = c.laser.rate_hz;
  l["range_min_m"] = c.laser.range_min_m;
  l["range_max_m"] = c.laser.range_max_m;
  l["noise"] = RangeNoiseName(c.laser.noise);
  l["noise_near_bound_m"] = c.laser.noise_near_bound_m;
  l["noise_far_bound_m"] = c.laser.noise_far_bound_m;
  l["noise_near_limit_m"] = c.laser.noise_near_limit_m;
  l["quantum_m"] = c.laser.quantum_m;
  l["grazing_dropout_start_deg"] = c.laser.grazing_dropout_start_deg;
  l["grazing_dropout_max"] = c.laser.grazing_dropout_max;
  l["mixed_pixel_probability"] = c.laser.mixed_pixel_probability;
  l["mixed_pixel_min_jump_m"] = c.laser.mixed_pixel_min_jump_m;
  l["laser_in_base"]["x"] = c.laser.laser_in_base.x;
  l["laser_in_base"]["y"] = c.laser.laser_in_base.y;
  l["laser_in_base"]["theta"] = c.laser.laser_in_base.theta;
  YAML::Node o = n["odometry"];
  o["rate_hz"] = c.odometry.rate_hz;
  o["trans_scale_mean"] = c.odometry.trans_scale_mean;
  o["trans_scale_sigma"] = c.odometry.trans_scale_sigma;
  o["trans_noise_m_per_sqrt_m"] = c.odometry.trans_noise_m_per_sqrt_m;
  o["rot_scale_mean"] = c.odometry.rot_scale_mean;
  o["rot_scale_sigma"] = c.odometry.rot_scale_sigma;
  o["rot_noise_rad_per_sqrt_rad"] = c.odometry.rot_noise_rad_per_sqrt_rad;
  o["drift_mean_rad_per_m"] = c.odometry.drift_mean_rad_per_m;
  o["drift_sigma_rad_per_m"] = c.odometry.drift_sigma_rad_per_m;
  o["drift_noise_rad_per_sqrt_m"] = c.odometry.drift_noise_rad_per_sqrt_m;
  YAML::Node d = n["driver"];
  d["lookahead_m"] = c.driver.lookahead_m;
  d["gain_per_s"] = c.driver.gain_per_s;
  d["stop_gap_m"] = c.driver.stop_gap_m;
  d["turn_in_place_rad"] = c.driver.turn_in_place_rad;
  d["people_stop_distance_m"] = c.driver.people_stop_distance_m;
  d["people_stop_half_width_m"] = c.driver.people_stop_half_width_m;
  return n;
}

}  // namespace mwf::sim
