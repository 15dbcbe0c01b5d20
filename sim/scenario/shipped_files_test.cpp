// Every shipped world and scenario loads, has the promised shape, and its scripted run (robot on
// its route, people on theirs) keeps robot, people and structure apart.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "agents/crowd.hpp"
#include "agents/route_follower.hpp"
#include "sim/scenario/geometry_loader.hpp"
#include "sim/scenario/geometry_query.hpp"
#include "sim/scenario/scenario.hpp"

namespace mwf::scenario {
namespace {

const std::string kWorlds = MWF_SOURCE_DIR "/worlds/";

TEST(ShippedWorlds, CorridorShape) {
  const world::Geometry g = world::LoadGeometry(kWorlds + "corridor.yaml");
  EXPECT_EQ(g.name, "corridor");
  // At least 30 m long, 2.2 m wide, with a wider lobby.
  EXPECT_TRUE(world::InsideWorld(g, {0.5, 0.0}));
  EXPECT_TRUE(world::InsideWorld(g, {35.5, 0.0}));
  EXPECT_TRUE(world::InsideWorld(g, {17.0, 3.0}));
  EXPECT_FALSE(world::InsideWorld(g, {10.0, 1.5}));
  EXPECT_NEAR(world::NearestObstacle(g, {7.0, 0.0}).distance_m, 1.1, 1e-12);
  EXPECT_GE(g.solids.size(), 4u);
  EXPECT_GE(g.posts.size(), 8u);
}

TEST(ShippedWorlds, MeetingRoomShape) {
  const world::Geometry g = world::LoadGeometry(kWorlds + "meeting_room.yaml");
  int chair_legs = 0, table_legs = 0;
  for (const auto& p : g.posts) {
    if (p.name.rfind("chair_", 0) == 0) {
      ++chair_legs;
      EXPECT_GE(p.radius_m, 0.012);
      EXPECT_LE(p.radius_m, 0.015);
    }
    if (p.name.rfind("meeting_table/", 0) == 0) ++table_legs;
  }
  EXPECT_EQ(chair_legs, 40);
  EXPECT_EQ(table_legs, 6);
  EXPECT_EQ(g.solids.size(), 3u);
  EXPECT_TRUE(world::InsideWorld(g, {1.5, -1.0}));  // the door's entrance
  EXPECT_FALSE(world::InsideWorld(g, {8.5, 3.0}));
}

struct RunStats {
  double min_robot_leg_m = 1e9;    // robot footprint to any leg surface
  double min_person_person_m = 1e9;  // between leg surfaces of different people
  double min_leg_structure_m = 1e9;  // leg surface to walls/solids/posts
  bool robot_finished = false;
  double leader_gap_min_m = 1e9, leader_gap_max_m = 0.0;
  bool bystander_in_front = false;  // within 4 m ahead of the robot, inside its corridor of +-1.5 m
};

// Drives the robot along its route (kinematically, like the sim's route driver) with the crowd.
RunStats DryRun(const Scenario& s) {
  agents::FollowerLimits lim;
  lim.default_speed_mps = s.robot.route.cruise_speed_mps;
  lim.accel_mps2 = s.robot.route.accel_mps2;
  lim.turn_radius_m = s.robot.route.turn_radius_m;
  lim.lateral_accel_mps2 = s.robot.route.lateral_accel_mps2;
  agents::RouteFollower robot(s.robot.start.Translation(), s.robot.start.theta, s.robot.route.waypoints, lim);
  agents::Crowd crowd(s.people, Rng(s.seed, "crowd"));
  RunStats st;
  const double dt = 0.025;
  for (double t = 0.0; t < s.duration_s; t += dt) {
    const Pose2 rp{robot.Position().x(), robot.Position().y(), robot.Heading()};
    crowd.Step(t, dt, rp);
    robot.Step(dt, false);
    const Pose2 now{robot.Position().x(), robot.Position().y(), robot.Heading()};
    world::Geometry robot_only;
    robot_only.solids.push_back({"robot", world::FootprintCorners(now, s.robot.footprint.length_m, s.robot.footprint.width_m)});
    const auto& people = crowd.States();
    for (std::size_t i = 0; i < people.size(); ++i) {
      for (const auto& leg : people[i].legs) {
        st.min_robot_leg_m = std::min(st.min_robot_leg_m, world::NearestObstacle(robot_only, leg.center).distance_m - leg.radius_m);
        st.min_leg_structure_m = std::min(st.min_leg_structure_m, world::NearestObstacle(s.geometry, leg.center).distance_m - leg.radius_m);
        for (std::size_t j = 0; j < i; ++j)
          for (const auto& other : people[j].legs)
            st.min_person_person_m = std::min(st.min_person_person_m, (leg.center - other.center).norm() - leg.radius_m - other.radius_m);
      }
      const Eigen::Vector2d rel = now.Inverse().Transform(people[i].position);
      if (people[i].role == agents::Role::kLeader && robot.Speed() > 0.0 && t > 5.0) {
        st.leader_gap_min_m = std::min(st.leader_gap_min_m, rel.norm());
        st.leader_gap_max_m = std::max(st.leader_gap_max_m, rel.norm());
      }
      if (people[i].role == agents::Role::kBystander && rel.x() > 0.0 && rel.x() < 4.0 && std::abs(rel.y()) < 1.5)
        st.bystander_in_front = true;
    }
  }
  st.robot_finished = robot.Finished();
  return st;
}

class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, LoadsAndRunsCleanly) {
  const std::string name = GetParam();
  const Scenario s = LoadScenario(kWorlds + "scenarios/" + name + ".yaml");
  EXPECT_EQ(s.name, name);
  const bool one = name.find("1_person") != std::string::npos, two = name.find("2_people") != std::string::npos;
  ASSERT_EQ(s.people.size(), two ? 2u : one ? 1u : 0u);
  if (one || two) {
    EXPECT_EQ(s.people[0].role, agents::Role::kLeader);
  }
  if (two) {
    EXPECT_EQ(s.people[1].role, agents::Role::kBystander);
  }
  EXPECT_LE(s.robot.route.cruise_speed_mps, 0.5);  // the slow ground-truth drive
  const RunStats st = DryRun(s);
  EXPECT_TRUE(st.robot_finished) << "route longer than duration_s";
  if (one || two) {
    EXPECT_GT(st.min_robot_leg_m, 0.1);
    EXPECT_GT(st.leader_gap_min_m, 1.0);
    EXPECT_LT(st.leader_gap_max_m, 3.3);
    EXPECT_GT(st.min_leg_structure_m, 0.0);
  }
  if (two) {
    EXPECT_GT(st.min_person_person_m, 0.05);
    EXPECT_TRUE(st.bystander_in_front);
  }
  if (s.people.empty()) return;
  std::printf("%s: robot-leg %.3f m, person-person %.3f m, leg-structure %.3f m, leader gap %.2f..%.2f m\n",
              name.c_str(), st.min_robot_leg_m, st.min_person_person_m, st.min_leg_structure_m, st.leader_gap_min_m,
              st.leader_gap_max_m);
}

INSTANTIATE_TEST_SUITE_P(All, ShippedScenario,
                         ::testing::Values("corridor_no_people", "corridor_1_person", "corridor_2_people",
                                           "meeting_room_no_people", "meeting_room_1_person",
                                           "meeting_room_2_people"));

// Bit-exact hash of every leg position over a scripted run of the crowd.
std::uint64_t CrowdHash(const Scenario& s, std::uint64_t seed) {
  agents::Crowd crowd(s.people, Rng(seed, "crowd"));
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (double t = 0.0; t < s.duration_s; t += 0.025) {
    crowd.Step(t, 0.025, s.robot.start);
    for (const auto& p : crowd.States())
      for (const auto& leg : p.legs)
        for (double v : {leg.center.x(), leg.center.y()}) {
          std::uint64_t bits = 0;
          std::memcpy(&bits, &v, sizeof bits);
          h = (h ^ bits) * 0x100000001b3ull;
        }
  }
  return h;
}

TEST(ShippedScenarios, CrowdIsDeterministicPerSeed) {
  const Scenario s = LoadScenario(kWorlds + "scenarios/corridor_2_people.yaml");
  const std::uint64_t a = CrowdHash(s, s.seed);
  EXPECT_EQ(a, CrowdHash(s, s.seed));
  EXPECT_NE(a, CrowdHash(s, s.seed + 1));
}

TEST(ShippedScenarios, EveryFileInTheFolderLoads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kWorlds + "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadScenario(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 6);
}

}  // namespace
}  // namespace mwf::scenario
