// Speed of the simulator's hot paths (issue 2 targets): one 1081-beam UTM-30LX scan in the
// corridor (target <= 0.5 ms) and the whole 2-people corridor scenario with bag + CARMEN logging
// (target >= 100x real time on one core).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "sim/engine/scripted_driver.hpp"
#include "sim/engine/simulation.hpp"
#include "sim/record/recorders.hpp"
#include "sim/scenario/geometry_loader.hpp"
#include "sim/scenario/scenario.hpp"

namespace {

const std::string kWorlds = MWF_SOURCE_DIR "/worlds";

// One scan from the corridor start, the robot at (1, 0) looking along the corridor.
void BM_Scan1081Corridor(benchmark::State& state) {
  const auto scenario = mwf::scenario::LoadScenario(kWorlds + "/scenarios/corridor_2_people.yaml");
  mwf::sim::PhysicsWorld world(scenario.geometry);
  mwf::sim::LaserModel laser(mwf::sim::LaserConfig{}, mwf::Rng(1, "laser"));
  mwf::LaserScan scan;
  std::vector<mwf::sim::BeamLabel> labels;
  const mwf::Pose2 pose = scenario.robot.start * laser.config().laser_in_base;
  for (auto _ : state) {
    laser.Scan(world, pose, 0.0, &scan, &labels);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  state.counters["beams"] = static_cast<double>(scan.size());
  state.counters["static_fixtures"] = world.static_fixture_count();
}
BENCHMARK(BM_Scan1081Corridor)->Unit(benchmark::kMicrosecond);

// Only the ray casts of a scan (no noise), from several poses along the corridor.
void BM_RayCast1081AlongCorridor(benchmark::State& state) {
  const auto scenario = mwf::scenario::LoadScenario(kWorlds + "/scenarios/corridor_2_people.yaml");
  mwf::sim::PhysicsWorld world(scenario.geometry);
  mwf::sim::LaserConfig config;
  config.noise = mwf::sim::RangeNoise::kNone;
  mwf::sim::LaserModel laser(config, mwf::Rng(1, "laser"));
  mwf::LaserScan scan;
  std::vector<mwf::sim::BeamLabel> labels;
  int i = 0;
  for (auto _ : state) {
    const mwf::Pose2 pose{1.0 + (i++ % 30), 0.0, 0.0};
    laser.Scan(world, pose, 0.0, &scan, &labels);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
}
BENCHMARK(BM_RayCast1081AlongCorridor)->Unit(benchmark::kMicrosecond);

// The whole corridor_2_people scenario driven by the scripted driver, with bag and CARMEN logs.
void BM_WholeRunCorridor2People(benchmark::State& state) {
  const auto scenario = mwf::scenario::LoadScenario(kWorlds + "/scenarios/corridor_2_people.yaml");
  const auto config = mwf::sim::SimConfigFor(scenario);
  const auto dir = std::filesystem::temp_directory_path() / "mwf_sim_bench";
  std::filesystem::create_directories(dir);
  for (auto _ : state) {
    mwf::sim::Simulation sim(scenario, config, scenario.seed);
    mwf::sim::ScriptedDriver driver(scenario.robot.route, scenario.robot.start, config.robot, config.driver);
    driver.Attach(&sim);
    mwf::sim::BagRecorder bag((dir / "log.bag").string(), config.laser.laser_in_base);
    mwf::sim::CarmenRecorder carmen((dir / "log.carmen").string(), (dir / "log_541.carmen").string(), 2,
                                    config.laser.laser_in_base);
    sim.AddObserver(&driver);
    sim.AddObserver(&bag);
    sim.AddObserver(&carmen);
    sim.RunUntil(scenario.duration_s);
    bag.Close();
    carmen.Close();
  }
  state.counters["sim_s"] = scenario.duration_s;
  state.counters["x_realtime"] = benchmark::Counter(scenario.duration_s * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_WholeRunCorridor2People)->Unit(benchmark::kMillisecond)->Iterations(2);

// The same without logging (physics, people, laser, odometry, driver).
void BM_WholeRunCorridor2PeopleNoLog(benchmark::State& state) {
  const auto scenario = mwf::scenario::LoadScenario(kWorlds + "/scenarios/corridor_2_people.yaml");
  const auto config = mwf::sim::SimConfigFor(scenario);
  for (auto _ : state) {
    mwf::sim::Simulation sim(scenario, config, scenario.seed);
    mwf::sim::ScriptedDriver driver(scenario.robot.route, scenario.robot.start, config.robot, config.driver);
    driver.Attach(&sim);
    sim.AddObserver(&driver);
    sim.RunUntil(scenario.duration_s);
  }
  state.counters["x_realtime"] = benchmark::Counter(scenario.duration_s * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WholeRunCorridor2PeopleNoLog)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
