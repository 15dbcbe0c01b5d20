#include "sim/robot/robot_config.hpp"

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
  const auto positive = [&r](const char* key, double& v) {
    r.Optional(key, v);
    r.Expect(v > 0.0, key, "a number > 0");
  };
  positive("length_m", c.length_m);
  positive("width_m", c.width_m);
  positive("mass_kg", c.mass_kg);
  positive("max_speed_mps", c.max_speed_mps);
  positive("max_accel_mps2", c.max_accel_mps2);
  positive("max_yaw_rate_rps", c.max_yaw_rate_rps);
  positive("max_yaw_accel_rps2", c.max_yaw_accel_rps2);
  positive("command_timeout_s", c.command_timeout_s);
  r.Finish();
  return c;
}

}  // namespace mwf::sim
