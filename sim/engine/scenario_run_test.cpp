// Short runs of the shipped scenarios: the scripted robot drives without hitting anything, people
// show up in the scans with their labels, and two runs with the same seed are bit-identical.
#include <gtest/gtest.h>

#include <string>

#include "sim/engine/output_hash.hpp"
#include "sim/engine/scripted_driver.hpp"
#include "sim/engine/simulation.hpp"
#include "sim/scenario/scenario.hpp"

namespace mwf::sim {
namespace {

const std::string kScenarios = MWF_SOURCE_DIR "/worlds/scenarios/";

struct Summary {
  std::uint64_t hash = 0;
  long scans = 0;
  long person_beams = 0;
  double robot_progress_m = 0.0;
  ContactCounts contacts;
};

struct PersonBeams : SimObserver {
  long count = 0;
  void OnScan(const ScanFrame& f) override {
    for (const auto& l : f.labels) count += l.kind == HitKind::kPerson;
  }
};

Summary RunScenario(const std::string& file, double seconds, std::uint64_t seed) {
  const auto sc = scenario::LoadScenario(kScenarios + file);
  const auto config = SimConfigFor(sc);
  Simulation sim(sc, config, seed);
  ScriptedDriver driver(sc.robot.route, sc.robot.start, config.robot, config.driver);
  driver.Attach(&sim);
  OutputHash hash;
  PersonBeams people;
  sim.AddObserver(&driver);
  sim.AddObserver(&hash);
  sim.AddObserver(&people);
  sim.RunUntil(seconds);
  return {hash.value(), hash.scans(), people.count, driver.robot_arc_length_m(), sim.world().contacts()};
}

TEST(ScenarioRun, Corridor2PeopleDrivesSeesPeopleAndIsDeterministic) {
  const Summary a = RunScenario("corridor_2_people.yaml", 30.0, 1);
  EXPECT_EQ(a.scans, 1200);
  EXPECT_GT(a.robot_progress_m, 5.0);  // slow route: ~0.4 m/s minus waits for the leader
  EXPECT_GT(a.person_beams, 1000);     // the leader walks ahead in view
  EXPECT_EQ(a.contacts.static_begun, 0);
  const Summary b = RunScenario("corridor_2_people.yaml", 30.0, 1);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_NE(a.hash, RunScenario("corridor_2_people.yaml", 30.0, 2).hash);
}

TEST(ScenarioRun, MeetingRoomNoPeopleDrivesWithoutContact) {
  const Summary a = RunScenario("meeting_room_no_people.yaml", 30.0, 1);
  EXPECT_GT(a.robot_progress_m, 3.0);
  EXPECT_EQ(a.person_beams, 0);
  EXPECT_EQ(a.contacts.static_begun, 0);
}

}  // namespace
}  // namespace mwf::sim
