#include "sim/robot/robot_config.hpp"

#include <utility>

namespace mwf::sim {

RobotConfig DingoConfig(BaseType type) {
  RobotConfig c;
  c.type = type;
  if (type == BaseType::kDingoO) c.length_m = 0.690;
  return c;
}

BaseType ParseBaseType(const std::string& name, config::MapReader& reader, const std::string& key) {
  if (name == "dingo-d") return BaseType::kDingoD;
  if (name == "dingo-o") return BaseType::kDingoO;
  reader.Fail(key, "expected 'dingo-d' or 'dingo-o', got '" + name + "'");
}

std::string BaseTypeName(BaseType type) { return type == BaseType::kDingoO ? "dingo-o" : "dingo-d"; }

RobotConfig LoadRobotConfig(config::MapReader& r, RobotConfig c) {
  for (auto [key, value] : {std::pair{"length_m", &c.length_m}, {"width_m", &c.width_m}, {"mass_kg", &c.mass_kg},
                            {"max_speed_mps", &c.max_speed_mps}, {"max_accel_mps2", &c.max_accel_mps2},
                            {"max_yaw_rate_rps", &c.max_yaw_rate_rps}, {"max_yaw_accel_rps2", &c.max_yaw_accel_rps2},
                            {"command_timeout_s", &c.command_timeout_s}})
    r.Read(key, value, config::Greater(0.0));
  r.Finish();
  return c;
}

}  // namespace mwf::sim
