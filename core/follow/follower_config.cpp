#include "core/follow/follower_config.hpp"

#include <cmath>

namespace mwf::follow {
namespace {

void LoadPid(config::MapReader r, PidGains& g, bool signed_output) {
  r.Optional("kp", g.kp);
  r.Optional("ki", g.ki);
  r.Optional("kd", g.kd);
  r.Optional("output_max", g.output_max);
  r.Optional("integral_limit", g.integral_limit);
  r.Expect(g.kp >= 0 && g.ki >= 0 && g.kd >= 0, "kp", "non-negative gains kp, ki, kd");
  r.Expect(g.output_max > 0, "output_max", "a positive velocity limit");
  r.Expect(g.integral_limit >= 0, "integral_limit", "a non-negative bound");
  g.output_min = signed_output ? -g.output_max : 0.0;
  r.Finish();
}

}  // namespace

void LoadFollowerConfig(config::MapReader& r, FollowerConfig& c) {
  auto positive = [&](const char* key, double& v, const char* what) {
    r.Optional(key, v);
    r.Expect(v > 0.0, key, what);
  };
  positive("follow_distance", c.follow_distance_m, "a positive distance in metres");
  positive("min_clearance_to_target", c.min_clearance_to_target_m, "a positive distance in metres");
  positive("max_linear_speed", c.max_linear_mps, "a positive speed in m/s");
  positive("max_linear_accel", c.max_linear_accel_mps2, "a positive acceleration in m/s²");
  positive("max_angular_speed", c.max_angular_rps, "a positive rate in rad/s");
  positive("max_angular_accel", c.max_angular_accel_rps2, "a positive acceleration in rad/s²");
  positive("turn_slowdown", c.turn_slowdown_rad, "a positive angle in radians");
  positive("stale_timeout", c.stale_timeout_s, "a positive time in seconds");
  positive("search_speed", c.search_speed_mps, "a positive speed in m/s");
  positive("feedforward_fade", c.feedforward_fade_m, "a positive distance in metres");
  r.Optional("velocity_feedforward", c.velocity_feedforward);
  r.Expect(c.velocity_feedforward >= 0.0 && c.velocity_feedforward <= 1.5, "velocity_feedforward",
           "a fraction in [0, 1.5]");
  r.Expect(c.min_clearance_to_target_m < c.follow_distance_m, "min_clearance_to_target",
           "a clearance below follow_distance");
  LoadPid(r.Child("linear_pid"), c.linear, false);
  LoadPid(r.Child("angular_pid"), c.angular, true);
  c.linear.output_max = std::min(c.linear.output_max, c.max_linear_mps);

  config::MapReader t = r.Child("target");
  std::string mode = c.target.mode == SelectionMode::kClosest ? "closest"
                     : c.target.mode == SelectionMode::kGivenPosition ? "given_position"
                                                                       : "closest_in_front";
  t.Optional("selection", mode);
  if (mode == "closest") c.target.mode = SelectionMode::kClosest;
  else if (mode == "closest_in_front") c.target.mode = SelectionMode::kClosestInFront;
  else if (mode == "given_position") c.target.mode = SelectionMode::kGivenPosition;
  else t.Expect(false, "selection", "one of closest, closest_in_front, given_position");
  std::vector<double> given;
  if (t.Optional("given_position", given)) {
    t.Expect(given.size() == 2, "given_position", "[x, y] in metres (odometry frame)");
    c.target.given_position = {given[0], given[1]};
  }
  t.Optional("max_select_range", c.target.max_select_range_m);
  t.Expect(c.target.max_select_range_m > 0, "max_select_range", "a positive distance in metres");
  t.Optional("start_standing", c.target.start_standing);
  t.Optional("start_standing_after", c.target.start_standing_after_s);
  t.Expect(c.target.start_standing_after_s >= 0, "start_standing_after", "a non-negative time in seconds");
  t.Optional("select_settle", c.target.select_settle_s);
  t.Expect(c.target.select_settle_s >= 0, "select_settle", "a non-negative time in seconds");
  t.Optional("reacquire_gate", c.target.reacquire_gate_m);
  t.Expect(c.target.reacquire_gate_m > 0, "reacquire_gate", "a positive distance in metres");
  t.Optional("reacquire_gate_growth", c.target.reacquire_gate_growth_mps);
  t.Expect(c.target.reacquire_gate_growth_mps >= 0, "reacquire_gate_growth", "a non-negative speed in m/s");
  t.Optional("reach_speed", c.target.reach_speed_mps);
  t.Expect(c.target.reach_speed_mps >= 0, "reach_speed", "a non-negative speed in m/s");
  t.Optional("reacquire_timeout", c.target.reacquire_timeout_s);
  t.Expect(c.target.reacquire_timeout_s > 0, "reacquire_timeout", "a positive time in seconds");
  t.Finish();

  config::MapReader s = r.Child("safety");
  s.Optional("stop_distance", c.safety.stop_distance_m);
  s.Optional("slow_distance", c.safety.slow_distance_m);
  s.Optional("lateral_margin", c.safety.lateral_margin_m);
  s.Expect(c.safety.stop_distance_m >= 0, "stop_distance", "a non-negative distance in metres");
  s.Expect(c.safety.slow_distance_m > c.safety.stop_distance_m, "slow_distance", "a distance above stop_distance");
  s.Expect(c.safety.lateral_margin_m >= 0, "lateral_margin", "a non-negative distance in metres");
  s.Finish();
  r.Finish();
}

}  // namespace mwf::follow
