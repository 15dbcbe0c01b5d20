#include "sim/scenario/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <utility>

#include "core/config/yaml_reader.hpp"
#include "sim/scenario/geometry_loader.hpp"
#include "sim/scenario/geometry_query.hpp"
#include "sim/scenario/yaml_points.hpp"

namespace mwf::scenario {
namespace {
using config::ConfigError;
using config::MapReader;

std::string Pt(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "[" << p.x() << ", " << p.y() << "]";
  return s.str();
}
std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A route: a list of [x, y] or {at: [x, y], speed_mps: v, pause_s: t}.
std::vector<agents::Waypoint> ReadRoute(const YAML::Node& n, const std::string& file, const std::string& key) {
  std::vector<agents::Waypoint> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) throw ConfigError(config::Where(file, n, key) + ": expected a list of waypoints");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    agents::Waypoint w;
    if (n[i].IsMap()) {
      MapReader r(n[i], file, k);
      w.position = world::ReadPoint(r.Node("at"), file, r.KeyPath("at"));
      r.Read("speed_mps", &w.speed_mps, config::AtLeast(0.0));
      r.Read("pause_s", &w.pause_s, config::AtLeast(0.0));
      r.Finish();
    } else {
      w.position = world::ReadPoint(n[i], file, k);
    }
    out.push_back(w);
  }
  return out;
}

[[noreturn]] void FailAt(const std::string& file, const YAML::Node& n, const std::string& key, const std::string& msg) {
  throw ConfigError(config::Where(file, n, key) + ": " + msg);
}

// A point must be inside the world and `clearance_m` away from all static structure.
void CheckFree(const world::Geometry& g, const Eigen::Vector2d& p, double clearance_m, const std::string& what,
               const std::string& file, const YAML::Node& n, const std::string& key) {
  if (!world::InsideWorld(g, p)) FailAt(file, n, key, what + " at " + Pt(p) + " is outside the world '" + g.name + "'");
  const world::Obstacle o = world::NearestObstacle(g, p);
  if (o.distance_m <= 0.0)
    FailAt(file, n, key, what + " at " + Pt(p) + " is inside " + o.kind + " '" + o.name + "'");
  if (o.distance_m < clearance_m)
    FailAt(file, n, key, what + " at " + Pt(p) + " is " + Num(o.distance_m) + " m from " + o.kind + " '" + o.name +
                             "'; expected at least " + Num(clearance_m) + " m of clearance");
}

// Every waypoint free and every straight leg of the route clear by clearance_m.
void CheckRoute(const world::Geometry& g, const Eigen::Vector2d& start, const std::vector<agents::Waypoint>& route,
                double clearance_m, const std::string& who, const std::string& file, const YAML::Node& n,
                const std::string& key) {
  Eigen::Vector2d prev = start;
  for (std::size_t i = 0; i < route.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    CheckFree(g, route[i].position, clearance_m, who + " waypoint " + std::to_string(i), file, n[i], k);
    const world::Obstacle o = world::NearestObstacleToSegment(g, prev, route[i].position);
    if (o.distance_m < clearance_m)
      FailAt(file, n[i], k, who + " route from " + Pt(prev) + " to " + Pt(route[i].position) +
                                (o.distance_m <= 0.0 ? " goes through " : " passes " + Num(o.distance_m) + " m from ") +
                                o.kind + " '" + o.name + "'; expected at least " + Num(clearance_m) + " m of clearance");
    prev = route[i].position;
  }
}

RobotSpec ReadRobot(MapReader& root, const world::Geometry& g) {
  MapReader r = root.Child("robot", true);
  RobotSpec spec;
  const std::string type = r.Required<std::string>("type");
  if (type == "dingo-d") spec.type = RobotType::kDingoD;
  else if (type == "dingo-o") spec.type = RobotType::kDingoO;
  else r.Expect(false, "type", "one of 'dingo-d', 'dingo-o'");
  spec.footprint = RobotFootprint(spec.type);
  const YAML::Node start = r.Node("start");
  spec.start = world::ReadPose(start, r.file(), r.KeyPath("start"), false, nullptr);
  MapReader route = r.Child("route");
  RobotRoute& rr = spec.route;
  route.Read("cruise_speed_mps", &rr.cruise_speed_mps, config::Greater(0.0));
  route.Expect(rr.cruise_speed_mps <= 1.3, "cruise_speed_mps", "a speed up to the Dingo's 1.3 m/s");
  route.Read("accel_mps2", &rr.accel_mps2, config::Greater(0.0));
  route.Expect(rr.accel_mps2 <= 1.0, "accel_mps2", "an acceleration up to the Dingo's 1.0 m/s^2");
  route.Read("turn_radius_m", &rr.turn_radius_m, config::AtLeast(0.0));
  route.Read("lateral_accel_mps2", &rr.lateral_accel_mps2, config::Greater(0.0));
  const YAML::Node wps = route.Node("waypoints", false);
  rr.waypoints = ReadRoute(wps, route.file(), route.KeyPath("waypoints"));
  for (std::size_t i = 0; i < rr.waypoints.size(); ++i)
    if (rr.waypoints[i].speed_mps > 1.3)
      FailAt(r.file(), wps[i], route.KeyPath("waypoints") + "[" + std::to_string(i) + "].speed_mps",
             "expected a speed up to the Dingo's 1.3 m/s");
  route.Finish();
  r.Finish();
  // The footprint at the start must be free; the route clear by half the robot's width.
  if (!world::InsideWorld(g, spec.start.Translation()))
    FailAt(r.file(), start, r.KeyPath("start"), "robot start " + Pt(spec.start.Translation()) + " is outside the world '" + g.name + "'");
  for (const auto& c : world::FootprintCorners(spec.start, spec.footprint.length_m, spec.footprint.width_m))
    if (!world::InsideWorld(g, c))
      FailAt(r.file(), start, r.KeyPath("start"), std::string("robot footprint (") + RobotTypeName(spec.type) + ") at start reaches outside the world");
  const world::Obstacle o = world::FootprintCollision(g, spec.start, spec.footprint.length_m, spec.footprint.width_m);
  if (o.distance_m <= 0.0)
    FailAt(r.file(), start, r.KeyPath("start"),
           std::string("robot footprint (") + RobotTypeName(spec.type) + ", " + Num(spec.footprint.length_m) + " x " +
               Num(spec.footprint.width_m) + " m) at start overlaps " + o.kind + " '" + o.name + "'");
  CheckRoute(g, spec.start.Translation(), rr.waypoints, spec.footprint.width_m / 2.0, "robot", r.file(), wps,
             route.KeyPath("waypoints"));
  return spec;
}

agents::PersonSpec ReadPerson(const YAML::Node& n, const std::string& file, const std::string& key,
                              const world::Geometry& g) {
  MapReader r(n, file, key);
  agents::PersonSpec p;
  p.name = r.Required<std::string>("name");
  const std::string role = r.Required<std::string>("role");
  if (role == "leader") p.role = agents::Role::kLeader;
  else if (role == "walker") p.role = agents::Role::kWalker;
  else if (role == "bystander") p.role = agents::Role::kBystander;
  else r.Expect(false, "role", "one of 'leader', 'walker', 'bystander'");
  const YAML::Node start = r.Node("start");
  bool has_theta = false;
  p.start = world::ReadPose(start, file, r.KeyPath("start"), true, &has_theta);
  r.Read("speed_mps", &p.speed_mps, config::Greater(0.0));
  r.Expect(p.speed_mps <= 2.5, "speed_mps", "a walking speed up to 2.5 m/s");
  r.Read("accel_mps2", &p.accel_mps2, config::Greater(0.0));
  r.Read("turn_radius_m", &p.turn_radius_m, config::AtLeast(0.0));
  r.Read("leg_radius_m", &p.leg_radius_m, config::Greater(0.0));
  r.Expect(p.leg_radius_m >= 0.03 && p.leg_radius_m <= 0.12, "leg_radius_m", "a leg radius from 0.03 to 0.12 m");
  r.Read("hip_width_m", &p.hip_width_m, config::Greater(0.0));
  r.Expect(p.hip_width_m > 2.0 * p.leg_radius_m && p.hip_width_m <= 0.5, "hip_width_m",
           "a hip width (between leg centres) above twice leg_radius_m (" + Num(2.0 * p.leg_radius_m) + " m) and up to 0.5 m");
  r.Read("cadence_jitter", &p.cadence_jitter, config::AtLeast(0.0));
  r.Read("wait_distance_m", &p.wait_distance_m, config::Greater(0.0));
  r.Read("resume_distance_m", &p.resume_distance_m, config::Greater(0.0));
  r.Expect(p.resume_distance_m < p.wait_distance_m, "resume_distance_m",
           "a distance below wait_distance_m (" + Num(p.wait_distance_m) + " m)");
  r.Read("yield_distance_m", &p.yield_distance_m, config::AtLeast(0.0));
  r.Read("yield_half_width_m", &p.yield_half_width_m, config::AtLeast(0.0));
  r.Optional("leaves_at_end", p.leaves_at_end);
  MapReader t = r.Child("trigger");
  t.Read("time_s", &p.trigger.time_s, config::AtLeast(0.0));
  const YAML::Node near = t.Node("robot_near", false);
  if (near.IsDefined() && !near.IsNull()) {
    p.trigger.use_robot_point = true;
    p.trigger.robot_point = world::ReadPoint(near, file, t.KeyPath("robot_near"));
    p.trigger.robot_within_m = t.Required<double>("robot_within_m");
    t.Expect(p.trigger.robot_within_m > 0.0, "robot_within_m", "a positive distance (m)");
  } else if (t.Has("robot_within_m")) {
    t.Fail("robot_within_m", "needs 'robot_near: [x, y]' beside it");
  }
  t.Finish();
  const YAML::Node route = r.Node("route", false);
  p.route = ReadRoute(route, file, r.KeyPath("route"));
  r.Finish();
  if (!has_theta && !p.route.empty()) {
    const Eigen::Vector2d d = p.route[0].position - p.start.Translation();
    if (d.norm() > 1e-9) p.start.theta = std::atan2(d.y(), d.x());
  }
  const double body_r = p.hip_width_m / 2.0 + p.leg_radius_m;
  CheckFree(g, p.start.Translation(), body_r, "person '" + p.name + "' start", file, start, r.KeyPath("start"));
  CheckRoute(g, p.start.Translation(), p.route, body_r, "person '" + p.name + "'", file, route, r.KeyPath("route"));
  return p;
}

}  // namespace

Footprint RobotFootprint(RobotType type) {
  return type == RobotType::kDingoO ? Footprint{0.690, 0.520} : Footprint{0.552, 0.520};
}

const char* RobotTypeName(RobotType type) { return type == RobotType::kDingoO ? "dingo-o" : "dingo-d"; }

Scenario LoadScenario(const std::string& path) {
  const config::Document doc = config::LoadFile(path);
  MapReader r(doc.root, doc.file);
  Scenario s;
  s.file = doc.file;
  s.name = std::filesystem::path(doc.file).stem().string();
  r.Optional("name", s.name);
  const std::string world = r.Required<std::string>("world");
  const std::filesystem::path wp = std::filesystem::path(world).is_absolute()
                                       ? std::filesystem::path(world)
                                       : std::filesystem::path(doc.file).parent_path() / world;
  s.world_file = wp.lexically_normal().string();
  if (!std::filesystem::is_regular_file(s.world_file))
    r.Fail("world", "world file '" + s.world_file + "' not found (paths are relative to the scenario file)");
  s.geometry = world::LoadGeometry(s.world_file);
  s.duration_s = r.Required<double>("duration_s");
  r.Expect(s.duration_s > 0.0 && s.duration_s <= 3600.0, "duration_s", "a duration in (0, 3600] seconds");
  r.Optional("seed", s.seed);
  s.robot = ReadRobot(r, s.geometry);
  const YAML::Node people = r.Node("people", false);
  if (people.IsDefined() && !people.IsNull()) {
    if (!people.IsSequence()) r.Expect(false, "people", "a list of people");
    std::set<std::string> names;
    for (std::size_t i = 0; i < people.size(); ++i) {
      const std::string k = "people[" + std::to_string(i) + "]";
      s.people.push_back(ReadPerson(people[i], doc.file, k, s.geometry));
      if (!names.insert(s.people.back().name).second)
        FailAt(doc.file, people[i], k + ".name", "person name '" + s.people.back().name + "' is used twice");
      // Nobody starts inside the robot or another person.
      const Eigen::Vector2d pos = s.people.back().start.Translation();
      const double body_r = s.people.back().hip_width_m / 2.0 + s.people.back().leg_radius_m;
      world::Geometry robot_only;
      robot_only.solids.push_back({"robot", world::FootprintCorners(s.robot.start, s.robot.footprint.length_m,
                                                                    s.robot.footprint.width_m)});
      if (world::NearestObstacle(robot_only, pos).distance_m < body_r)
        FailAt(doc.file, std::as_const(people)[i]["start"], k + ".start",
               "person '" + s.people.back().name + "' starts on the robot's footprint");
      for (std::size_t j = 0; j + 1 < s.people.size(); ++j) {
        const auto& o = s.people[j];
        if ((o.start.Translation() - pos).norm() < body_r + o.hip_width_m / 2.0 + o.leg_radius_m)
          FailAt(doc.file, std::as_const(people)[i]["start"], k + ".start",
                 "person '" + s.people.back().name + "' starts on person '" + o.name + "'");
      }
    }
  }
  const YAML::Node params = r.Node("parameters", false);
  if (params.IsDefined() && !params.IsNull()) {
    r.Expect(params.IsMap(), "parameters", "a mapping of module name -> mapping of overrides");
    for (const auto& kv : params) {
      if (!kv.first.IsScalar()) FailAt(doc.file, kv.first, "parameters", "expected a module name as key");
      if (!kv.second.IsMap() && !kv.second.IsNull())
        FailAt(doc.file, kv.second, "parameters." + kv.first.as<std::string>(), "expected a mapping of overrides");
    }
    s.parameters = params;
  } else {
    s.parameters = YAML::Node(YAML::NodeType::Map);
  }
  s.parameters_file = doc.file;
  r.Finish();
  return s;
}

}  // namespace mwf::scenario
