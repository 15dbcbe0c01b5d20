// YAML loading, validation and writing of FollowerConfig.
#include "core/follow/follower_config.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace mwf::follow {
namespace {

using config::AtLeast;
using config::Greater;
using config::InRange;
using config::NumberNode;

void LoadPid(config::MapReader r, PidGains& g, bool signed_output) {
  r.Read("kp", &g.kp, AtLeast(0.0));
  r.Read("ki", &g.ki, AtLeast(0.0));
  r.Read("kd", &g.kd, AtLeast(0.0));
  r.Read("output_max", &g.output_max, Greater(0.0));
  r.Read("integral_limit", &g.integral_limit, AtLeast(0.0));
  g.output_min = signed_output ? -g.output_max : 0.0;
  r.Finish();
}

const char* SelectionName(SelectionMode m) {
  switch (m) {
    case SelectionMode::kClosest: return "closest";
    case SelectionMode::kGivenPosition: return "given_position";
    case SelectionMode::kClosestInFront: break;
  }
  return "closest_in_front";
}

void LoadTarget(config::MapReader t, TargetSelectorConfig& c) {
  std::string mode = SelectionName(c.mode);
  t.Read("selection", &mode);
  if (mode == "closest") c.mode = SelectionMode::kClosest;
  else if (mode == "closest_in_front") c.mode = SelectionMode::kClosestInFront;
  else if (mode == "given_position") c.mode = SelectionMode::kGivenPosition;
  else t.Expect(false, "selection", "one of closest, closest_in_front, given_position");
  std::vector<double> given;
  if (t.Read("given_position", &given)) {
    t.Expect(given.size() == 2, "given_position", "[x, y] in metres (odometry frame)");
    c.given_position = {given[0], given[1]};
  }
  t.Read("max_select_range", &c.max_select_range_m, Greater(0.0));
  t.Read("start_standing", &c.start_standing);
  t.Read("start_standing_after", &c.start_standing_after_s, AtLeast(0.0));
  t.Read("select_settle", &c.select_settle_s, AtLeast(0.0));
  t.Read("reacquire_gate", &c.reacquire_gate_m, Greater(0.0));
  t.Read("reacquire_gate_growth", &c.reacquire_gate_growth_mps, AtLeast(0.0));
  t.Read("reach_speed", &c.reach_speed_mps, AtLeast(0.0));
  t.Read("reacquire_timeout", &c.reacquire_timeout_s, Greater(0.0));
  t.Finish();
}

void LoadSafety(config::MapReader s, SafetyConfig& c) {
  s.Read("stop_distance", &c.stop_distance_m, AtLeast(0.0));
  s.Read("slow_distance", &c.slow_distance_m);
  s.Read("lateral_margin", &c.lateral_margin_m, AtLeast(0.0));
  s.Expect(c.slow_distance_m > c.stop_distance_m, "slow_distance", "a distance above stop_distance");
  s.Finish();
}

}  // namespace

void LoadFollowerConfig(config::MapReader& r, FollowerConfig& c) {
  r.Read("follow_distance", &c.follow_distance_m, Greater(0.0));
  r.Read("min_clearance_to_target", &c.min_clearance_to_target_m, Greater(0.0));
  r.Read("max_linear_speed", &c.max_linear_mps, Greater(0.0));
  r.Read("max_linear_accel", &c.max_linear_accel_mps2, Greater(0.0));
  r.Read("max_angular_speed", &c.max_angular_rps, Greater(0.0));
  r.Read("max_angular_accel", &c.max_angular_accel_rps2, Greater(0.0));
  r.Read("turn_slowdown", &c.turn_slowdown_rad, Greater(0.0));
  r.Read("stale_timeout", &c.stale_timeout_s, Greater(0.0));
  r.Read("search_speed", &c.search_speed_mps, Greater(0.0));
  r.Read("feedforward_fade", &c.feedforward_fade_m, Greater(0.0));
  r.Read("velocity_feedforward", &c.velocity_feedforward, InRange(0.0, 1.5));
  r.Expect(c.min_clearance_to_target_m < c.follow_distance_m, "min_clearance_to_target",
           "a clearance below follow_distance");
  LoadPid(r.Child("linear_pid"), c.linear, false);
  LoadPid(r.Child("angular_pid"), c.angular, true);
  c.linear.output_max = std::min(c.linear.output_max, c.max_linear_mps);
  LoadTarget(r.Child("target"), c.target);
  LoadSafety(r.Child("safety"), c.safety);
  r.Finish();
}

YAML::Node ToYaml(const PidGains& g) {
  YAML::Node n;
  n["kp"] = NumberNode(g.kp);
  n["ki"] = NumberNode(g.ki);
  n["kd"] = NumberNode(g.kd);
  n["output_max"] = NumberNode(g.output_max);
  n["integral_limit"] = NumberNode(g.integral_limit);
  return n;
}

YAML::Node ToYaml(const TargetSelectorConfig& c) {
  YAML::Node n;
  n["selection"] = SelectionName(c.mode);
  YAML::Node given(YAML::NodeType::Sequence);
  given.push_back(NumberNode(c.given_position.x()));
  given.push_back(NumberNode(c.given_position.y()));
  given.SetStyle(YAML::EmitterStyle::Flow);
  n["given_position"] = given;
  n["max_select_range"] = NumberNode(c.max_select_range_m);
  n["start_standing"] = c.start_standing;
  n["start_standing_after"] = NumberNode(c.start_standing_after_s);
  n["select_settle"] = NumberNode(c.select_settle_s);
  n["reacquire_gate"] = NumberNode(c.reacquire_gate_m);
  n["reacquire_gate_growth"] = NumberNode(c.reacquire_gate_growth_mps);
  n["reach_speed"] = NumberNode(c.reach_speed_mps);
  n["reacquire_timeout"] = NumberNode(c.reacquire_timeout_s);
  return n;
}

YAML::Node ToYaml(const SafetyConfig& c) {
  YAML::Node n;
  n["stop_distance"] = NumberNode(c.stop_distance_m);
  n["slow_distance"] = NumberNode(c.slow_distance_m);
  n["lateral_margin"] = NumberNode(c.lateral_margin_m);
  return n;
}

YAML::Node ToYaml(const FollowerConfig& c) {
  YAML::Node n;
  n["follow_distance"] = NumberNode(c.follow_distance_m);
  n["min_clearance_to_target"] = NumberNode(c.min_clearance_to_target_m);
  n["max_linear_speed"] = NumberNode(c.max_linear_mps);
  n["max_linear_accel"] = NumberNode(c.max_linear_accel_mps2);
  n["max_angular_speed"] = NumberNode(c.max_angular_rps);
  n["max_angular_accel"] = NumberNode(c.max_angular_accel_rps2);
  n["turn_slowdown"] = NumberNode(c.turn_slowdown_rad);
  n["stale_timeout"] = NumberNode(c.stale_timeout_s);
  n["search_speed"] = NumberNode(c.search_speed_mps);
  n["feedforward_fade"] = NumberNode(c.feedforward_fade_m);
  n["velocity_feedforward"] = NumberNode(c.velocity_feedforward);
  n["linear_pid"] = ToYaml(c.linear);
  n["angular_pid"] = ToYaml(c.angular);
  n["target"] = ToYaml(c.target);
  n["safety"] = ToYaml(c.safety);
  return n;
}

}  // namespace mwf::follow
