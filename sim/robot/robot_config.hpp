// Clearpath Dingo base models: footprint, mass and the velocity/acceleration limits of its
// controller (Dingo user manual: 1.3 m/s, 1.0 m/s², 4.0 rad/s, 2.0 rad/s²).
#pragma once

#include <string>

#include "core/config/yaml_reader.hpp"

namespace mwf::sim {

enum class BaseType { kDingoD, kDingoO };  // differential drive / holonomic (omni wheels)

struct RobotConfig {
  BaseType type = BaseType::kDingoD;
  double length_m = 0.552;             // footprint along the base x axis
  double width_m = 0.520;              // footprint along y
  double mass_kg = 13.0;
  double max_speed_mps = 1.3;          // limit on |(vx, vy)|
  double max_accel_mps2 = 1.0;         // limit on |d(vx, vy)/dt|
  double max_yaw_rate_rps = 4.0;
  double max_yaw_accel_rps2 = 2.0;
  double command_timeout_s = 0.25;     // no command for this long → decelerate to a stop

  bool holonomic() const { return type == BaseType::kDingoO; }
};

// Defaults of a base model (Dingo-D 0.552 × 0.520 m, Dingo-O 0.690 × 0.520 m).
RobotConfig DingoConfig(BaseType type);
// "dingo-d" / "dingo-o" → type; nullopt-like failure is reported through `reader` at `key`.
BaseType ParseBaseType(const std::string& name, config::MapReader& reader, const std::string& key);
std::string BaseTypeName(BaseType type);
// Reads overrides of `base` (keys: length_m, width_m, mass_kg, max_speed_mps, max_accel_mps2,
// max_yaw_rate_rps, max_yaw_accel_rps2, command_timeout_s), all > 0; rejects unknown keys.
RobotConfig LoadRobotConfig(config::MapReader& reader, RobotConfig base);

}  // namespace mwf::sim
