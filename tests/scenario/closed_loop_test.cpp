// Closed-loop scenario tests (paper Fig. 2 end to end): simulator → detector → tracker → people filter
// → SLAM, with the follower driving. Asserted outcomes, not timings.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>

#include "bench/eval/adnn.hpp"
#include "bench/eval/geometry_map.hpp"
#include "bench/run/run_scenario.hpp"

namespace mwf::run {
namespace {

double Clock() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

ResolvedRun Resolve(const std::string& scenario, const std::string& slam = "rbpf", bool filter = true) {
  RunOptions o;
  o.scenario_path = std::string(MWF_SOURCE_DIR) + "/worlds/scenarios/" + scenario;
  o.slam = slam;
  o.filter = filter;
  o.write_bag = false;
  o.write_images = false;
  return ResolveRun(o);
}

// The README's main job in miniature: following the leader through the corridor while a bystander
// walks past, mapping with the filter on.
TEST(ClosedLoop, CorridorTwoPeopleFollowingCompletesSafely) {
  const ResolvedRun run = Resolve("corridor_2_people.yaml");
  ASSERT_TRUE(run.follow_enabled);
  const RunResult r = RunScenario(run, {}, Clock);
  const FollowMetrics& f = r.metrics->follow();
  EXPECT_TRUE(r.route_completed) << r.termination;
  EXPECT_EQ(f.collisions_static, 0);
  EXPECT_EQ(f.collisions_people, 0);
  EXPECT_EQ(f.wrong_person_switches, 0);
  EXPECT_NEAR(f.target_distance_m.Mean(), run.follow.follow_distance_m, 0.2);
  EXPECT_GT(f.min_clearance_people_m, 0.1);
  // People filter point precision and recall (issue acceptance: >= 0.95 each).
  EXPECT_GE(r.metrics->filter_score().Precision(), 0.95);
  EXPECT_GE(r.metrics->filter_score().Recall(), 0.95);
  // The map matches the world geometry to a few centimetres.
  const OccupancyGrid est = r.pipeline->slam()->Map();
  eval::AdnnConfig ac;
  ac.extra_starts = {r.start_in_world};
  const auto exact = eval::VisibleSurfaces(eval::RasterizeGeometry(run.scenario.geometry, est.resolution_m),
                                           r.start_in_world.Translation());
  const auto a = eval::ComputeAdnn(exact, est, ac);
  EXPECT_LT(a.gt_to_est_m, 0.05);
}

// A scan dropout of 1.5 s in the middle of following: the follower stops (stale input), then
// resumes; the run still completes without collision and reports the stop.
TEST(ClosedLoop, ScanDropoutStopsThenResumes) {
  ResolvedRun run = Resolve("corridor_1_person.yaml", "none");
  run.faults.scan_dropouts = {{30.0, 31.5}};
  const RunResult r = RunScenario(run, {}, Clock);
  const FollowMetrics& f = r.metrics->follow();
  bool stale_reported = false;
  for (const auto& e : f.events) stale_reported |= e.find("stale") != std::string::npos;
  EXPECT_TRUE(stale_reported);
  EXPECT_EQ(f.collisions_static + f.collisions_people, 0);
  EXPECT_TRUE(r.route_completed) << r.termination;
}

// Same scenario and seed → bit-identical trajectory and map (DESIGN.md "Randomness and determinism").
TEST(ClosedLoop, DeterministicForSameSeed) {
  ResolvedRun run = Resolve("meeting_room_2_people.yaml");
  run.scenario.duration_s = 20.0;
  const RunResult a = RunScenario(run, {}, Clock);
  const RunResult b = RunScenario(run, {}, Clock);
  const auto ta = a.pipeline->slam()->Trajectory(), tb = b.pipeline->slam()->Trajectory();
  ASSERT_EQ(ta.size(), tb.size());
  ASSERT_GT(ta.size(), 100u);
  for (std::size_t i = 0; i < ta.size(); ++i) {
    EXPECT_EQ(std::memcmp(&ta[i].pose, &tb[i].pose, sizeof(Pose2)), 0) << i;
  }
  const OccupancyGrid ma = a.pipeline->slam()->Map(), mb = b.pipeline->slam()->Map();
  EXPECT_EQ(ma.cells, mb.cells);
  EXPECT_EQ(a.metrics->filter_score().true_positives, b.metrics->filter_score().true_positives);
}

}  // namespace
}  // namespace mwf::run
