#include "sim/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include "sim/scenario/test_util.hpp"

namespace mwf::scenario {
namespace {
using testing_util::ErrorOf;
using testing_util::WriteTemp;

// A 10 x 4 m room with a cabinet and a post; scenario text is appended to a valid header.
const char* kWorld =
    "walls:\n  - name: room\n    closed: true\n    points: [[0, 0], [10, 0], [10, 4], [0, 4], [0, 0]]\n"
    "solids:\n  - {name: cabinet, box: {center: [5, 3.5], size_m: [1, 1]}}\n"
    "posts:\n  - {name: pole, center: [8, 1], radius_m: 0.1}\n";

std::string Load(const std::string& scenario_text, Scenario* out = nullptr) {
  WriteTemp("room.yaml", kWorld);
  const std::string path = WriteTemp("s.yaml", scenario_text);
  return ErrorOf([&] {
    Scenario s = LoadScenario(path);
    if (out) *out = s;
  });
}

const std::string kHead = "world: room.yaml\nduration_s: 20\nseed: 3\n";
const std::string kRobot = "robot:\n  type: dingo-d\n  start: [1, 1, 0]\n";

TEST(ScenarioLoader, ReadsAValidScenario) {
  Scenario s;
  const std::string e = Load(kHead + kRobot +
                             "  route:\n    cruise_speed_mps: 0.5\n    waypoints:\n      - [4, 1]\n"
                             "      - {at: [6, 1.5], speed_mps: 0.2, pause_s: 1.5}\n"
                             "people:\n  - name: lead\n    role: leader\n    start: [2.8, 1]\n    route: [[9, 2]]\n"
                             "  - name: by\n    role: bystander\n    start: [9, 3, 3.14]\n    hip_width_m: 0.25\n"
                             "    trigger: {time_s: 4, robot_near: [4, 1], robot_within_m: 0.5}\n"
                             "parameters:\n  laser:\n    range_noise_m: 0.01\n",
                             &s);
  ASSERT_EQ(e, "");
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.duration_s, 20.0);
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.geometry.solids.size(), 1u);
  EXPECT_EQ(s.robot.type, RobotType::kDingoD);
  EXPECT_EQ(s.robot.footprint.length_m, 0.552);
  EXPECT_EQ(s.robot.route.cruise_speed_mps, 0.5);
  ASSERT_EQ(s.robot.route.waypoints.size(), 2u);
  EXPECT_EQ(s.robot.route.waypoints[1].speed_mps, 0.2);
  EXPECT_EQ(s.robot.route.waypoints[1].pause_s, 1.5);
  ASSERT_EQ(s.people.size(), 2u);
  EXPECT_EQ(s.people[0].role, agents::Role::kLeader);
  EXPECT_NEAR(s.people[0].start.theta, std::atan2(1.0, 6.2), 1e-12);  // towards its first waypoint
  EXPECT_EQ(s.people[1].hip_width_m, 0.25);
  EXPECT_TRUE(s.people[1].trigger.use_robot_point);
  EXPECT_EQ(s.people[1].trigger.time_s, 4.0);
  EXPECT_EQ(s.parameters["laser"]["range_noise_m"].as<double>(), 0.01);
}

TEST(ScenarioLoader, SyntaxTypeUnknownAndDuplicate) {
  EXPECT_HAS(Load(kHead + "robot: [unclosed\n"), "s.yaml:5:");
  EXPECT_HAS(Load(kHead + "robot: [unclosed\n"), "YAML syntax error");
  EXPECT_HAS(Load("world: room.yaml\nduration_s: long\n" + kRobot), "s.yaml:2:13: key 'duration_s': expected a number, got 'long'");
  EXPECT_HAS(Load(kHead + kRobot + "  colour: red\n"), "s.yaml:7:3: key 'robot.colour': unknown key");
  EXPECT_HAS(Load(kHead + kRobot + "  type: dingo-o\n"), "s.yaml:7:3: duplicate key 'type'");
  EXPECT_HAS(Load(kHead + "robot:\n  type: dingo-x\n  start: [1, 1, 0]\n"),
             "s.yaml:5:9: key 'robot.type': expected one of 'dingo-d', 'dingo-o', got 'dingo-x'");
  EXPECT_HAS(Load(kHead + "robot:\n  type: dingo-d\n  start: [1, 1]\n"),
             "s.yaml:6:10: key 'robot.start': expected a pose [x, y, theta] (m, m, rad), got a list of 2");
  EXPECT_HAS(Load("duration_s: 5\n" + kRobot), "key 'world': missing required key");
  EXPECT_HAS(Load(kHead), "key 'robot': missing required key; expected a mapping");
  EXPECT_HAS(Load("world: nowhere.yaml\nduration_s: 5\n" + kRobot), "s.yaml:1:8: key 'world': world file '");
  EXPECT_HAS(Load(kHead + kRobot + "parameters: [1, 2]\n"), "s.yaml:7:13: key 'parameters': expected a mapping");
  EXPECT_HAS(Load(kHead + kRobot + "parameters:\n  laser: 3\n"), "s.yaml:8:10: key 'parameters.laser': expected a mapping of overrides");
}

TEST(ScenarioLoader, NegativeDurationsSpeedsAndSizes) {
  EXPECT_HAS(Load("world: room.yaml\nduration_s: -5\n" + kRobot), "s.yaml:2:13: key 'duration_s': expected a duration in (0, 3600] seconds, got '-5'");
  EXPECT_HAS(Load(kHead + kRobot + "  route:\n    cruise_speed_mps: -0.3\n"),
             "s.yaml:8:23: key 'robot.route.cruise_speed_mps': expected a number > 0, got '-0.3'");
  EXPECT_HAS(Load(kHead + kRobot + "  route:\n    waypoints:\n      - {at: [3, 1], pause_s: -1}\n"),
             "s.yaml:9:31: key 'robot.route.waypoints[0].pause_s': expected a number >= 0, got '-1'");
  EXPECT_HAS(Load(kHead + kRobot + "  route:\n    waypoints:\n      - {at: [3, 1], speed_mps: 2}\n"),
             "key 'robot.route.waypoints[0].speed_mps': expected a speed up to the Dingo's 1.3 m/s");
  const std::string person = "people:\n  - name: p\n    role: walker\n    start: [5, 1]\n";
  EXPECT_HAS(Load(kHead + kRobot + person + "    speed_mps: -1\n"), "s.yaml:11:16: key 'people[0].speed_mps': expected a number > 0");
  EXPECT_HAS(Load(kHead + kRobot + person + "    leg_radius_m: -0.05\n"), "key 'people[0].leg_radius_m': expected a number > 0");
  EXPECT_HAS(Load(kHead + kRobot + person + "    hip_width_m: 0.1\n"),
             "key 'people[0].hip_width_m': expected a hip width (between leg centres) above twice leg_radius_m (0.12 m)");
  EXPECT_HAS(Load(kHead + kRobot + person + "    resume_distance_m: 3\n"),
             "key 'people[0].resume_distance_m': expected a distance below wait_distance_m (2.5 m)");
  EXPECT_HAS(Load(kHead + kRobot + person + "    role: walker\n"), "s.yaml:11:5: duplicate key 'role'");
  EXPECT_HAS(Load(kHead + kRobot + "people:\n  - name: p\n    role: dancer\n    start: [5, 1]\n"),
             "key 'people[0].role': expected one of 'leader', 'walker', 'bystander', got 'dancer'");
  EXPECT_HAS(Load(kHead + kRobot + person + "    trigger: {robot_within_m: 2}\n"),
             "key 'people[0].trigger.robot_within_m': needs 'robot_near: [x, y]' beside it");
  EXPECT_HAS(Load(kHead + kRobot + person + "  - name: p\n    role: walker\n    start: [7, 2]\n"),
             "s.yaml:11:5: key 'people[1].name': person name 'p' is used twice");
}

TEST(ScenarioLoader, RobotStartMustBeFree) {
  // Footprint 0.552 long: at x = 0.25 its back reaches through the west wall.
  EXPECT_HAS(Load(kHead + "robot:\n  type: dingo-d\n  start: [0.25, 1, 0]\n"),
             "s.yaml:6:10: key 'robot.start': robot footprint (dingo-d) at start reaches outside the world");
  EXPECT_HAS(Load(kHead + "robot:\n  type: dingo-d\n  start: [5, 3.2, 0]\n"),
             "s.yaml:6:10: key 'robot.start': robot footprint (dingo-d, 0.552 x 0.52 m) at start overlaps solid 'cabinet'");
  EXPECT_HAS(Load(kHead + "robot:\n  type: dingo-d\n  start: [12, 1, 0]\n"),
             "key 'robot.start': robot start [12, 1] is outside the world 'room'");
  // The pole at (8, 1) r 0.1: a Dingo-D centred at 7.57 clears it (front at 7.846); a Dingo-O does not.
  EXPECT_EQ(Load(kHead + "robot:\n  type: dingo-d\n  start: [7.57, 1, 0]\n"), "");
  EXPECT_HAS(Load(kHead + "robot:\n  type: dingo-o\n  start: [7.57, 1, 0]\n"),
             "robot footprint (dingo-o, 0.69 x 0.52 m) at start overlaps post 'pole'");
}

TEST(ScenarioLoader, PositionsAreBounded) {
  EXPECT_HAS(Load(kHead + "robot:\n  type: dingo-d\n  start: [1e9, 1, 0]\n"),
             "s.yaml:6:11: key 'robot.start[0]': expected a coordinate in [-1e5, 1e5] m, got '1e9'");
}

TEST(ScenarioLoader, PeopleStartsMustBeFree) {
  const std::string p = "people:\n  - name: ann\n    role: walker\n";
  EXPECT_HAS(Load(kHead + kRobot + p + "    start: [5, 3.5]\n"),
             "s.yaml:10:12: key 'people[0].start': person 'ann' start at [5, 3.5] is inside solid 'cabinet'");
  EXPECT_HAS(Load(kHead + kRobot + p + "    start: [8.05, 1]\n"), "person 'ann' start at [8.05, 1] is inside post 'pole'");
  EXPECT_HAS(Load(kHead + kRobot + p + "    start: [5, 0.1]\n"),
             "person 'ann' start at [5, 0.1] is 0.1 m from wall 'room'; expected at least 0.16 m of clearance");
  EXPECT_HAS(Load(kHead + kRobot + p + "    start: [5, -1]\n"), "person 'ann' start at [5, -1] is outside the world 'room'");
  EXPECT_HAS(Load(kHead + kRobot + p + "    start: [1.2, 1.1]\n"), "s.yaml:10:12: key 'people[0].start': person 'ann' starts on the robot's footprint");
  EXPECT_HAS(Load(kHead + kRobot + p + "    start: [5, 1]\n  - name: bob\n    role: walker\n    start: [5.2, 1]\n"),
             "person 'bob' starts on person 'ann'");
}

TEST(ScenarioLoader, WaypointsMustBeFreeAndRoutesClear) {
  EXPECT_HAS(Load(kHead + kRobot + "  route:\n    waypoints: [[3, 1], [5, 3.4]]\n"),
             "s.yaml:8:25: key 'robot.route.waypoints[1]': robot waypoint 1 at [5, 3.4] is inside solid 'cabinet'");
  EXPECT_HAS(Load(kHead + kRobot + "  route:\n    waypoints: [[3, 1], [9, 1]]\n"),
             "key 'robot.route.waypoints[1]': robot route from [3, 1] to [9, 1] goes through post 'pole'; expected at least 0.26 m of clearance");
  EXPECT_HAS(Load(kHead + kRobot + "  route:\n    waypoints: [[3, 1], [3, 3.9]]\n"),
             "robot waypoint 1 at [3, 3.9] is 0.1 m from wall 'room'; expected at least 0.26 m of clearance");
  EXPECT_HAS(Load(kHead + kRobot + "  route:\n    waypoints: [[3, 1], [11, 1]]\n"), "robot waypoint 1 at [11, 1] is outside the world");
  EXPECT_HAS(Load(kHead + kRobot + "people:\n  - name: ann\n    role: walker\n    start: [3, 2]\n    route: [[4, 2], {at: [5, 3.3], pause_s: 2}]\n"),
             "s.yaml:11:21: key 'people[0].route[1]': person 'ann' waypoint 1 at [5, 3.3] is inside solid 'cabinet'");
  EXPECT_HAS(Load(kHead + kRobot + "people:\n  - name: ann\n    role: walker\n    start: [3, 2.9]\n    route: [[7, 2.9]]\n"),
             "person 'ann' route from [3, 2.9] to [7, 2.9] passes 0.1 m from solid 'cabinet'; expected at least 0.16 m");
}

}  // namespace
}  // namespace mwf::scenario
