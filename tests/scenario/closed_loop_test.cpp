// Closed-loop scenario tests (paper Fig. 2 end to end): simulator → detector → tracker → people filter
// → SLAM, with the follower driving. Asserted outcomes, not timings.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>

#include "bench/eval/adnn.hpp"
#include "bench/eval/geometry_map.hpp"
#include "bench/eval/trajectory_error.hpp"
#include "bench/run/run_scenario.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/tracking/tracker_config.hpp"

namespace mwf::run {
namespace {

double Clock() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// `set`: --set overrides, e.g. "rbpf.linear_update_m=0.25"; `slam_config`: a file of worlds/params/.
ResolvedRun Resolve(const std::string& scenario, const std::string& slam = "rbpf", bool filter = true,
                    const std::vector<std::string>& set = {}, const std::string& slam_config = "") {
  RunOptions o;
  o.scenario_path = std::string(MWF_SOURCE_DIR) + "/worlds/scenarios/" + scenario;
  o.slam = slam;
  o.filter = filter;
  o.write_bag = false;
  o.write_images = false;
  o.set = set;
  if (!slam_config.empty()) o.slam_config = std::string(MWF_SOURCE_DIR) + "/worlds/params/" + slam_config;
  return ResolveRun(o);
}

// ADNN (ground truth → estimate, m) of the run's final map against the world's exact geometry.
double AdnnAgainstGeometry(const ResolvedRun& run, const RunResult& r) {
  const OccupancyGrid est = r.pipeline->slam()->Map();
  eval::AdnnConfig ac;
  ac.extra_starts = {r.start_in_world};
  const auto exact = eval::VisibleSurfaces(eval::RasterizeGeometry(run.scenario.geometry, est.resolution_m),
                                           r.start_in_world.Translation());
  return eval::ComputeAdnn(exact, est, ac).gt_to_est_m;
}

// ATE (RMSE, m) of a trajectory of the run against its ground truth.
double Ate(const RunResult& r, const std::vector<slam::StampedPose>& est) {
  eval::TrajectoryErrorConfig tc;
  tc.max_dt_s = 1e-3;
  return eval::ComputeTrajectoryError(r.truth_in_map, est, tc).ate_rmse_m;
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
  EXPECT_NEAR(f.target_distance_m.Mean(), run.modules.follow.follow_distance_m, 0.2);
  EXPECT_GT(f.min_clearance_people_m, 0.1);
  // People filter point precision and recall (issue acceptance: >= 0.95 each).
  EXPECT_GE(r.metrics->filter_score().Precision(), 0.95);
  EXPECT_GE(r.metrics->filter_score().Recall(), 0.95);
  // The range bands of metrics.json partition the scored beams; most person points are near.
  std::size_t tp = 0, fn = 0, fp = 0, tn = 0;
  for (const filter::FilterScore& b : r.metrics->filter_by_range())
    tp += b.true_positives, fn += b.false_negatives, fp += b.false_positives, tn += b.true_negatives;
  EXPECT_EQ(tp, r.metrics->filter_score().true_positives);
  EXPECT_EQ(fn, r.metrics->filter_score().false_negatives);
  EXPECT_EQ(fp, r.metrics->filter_score().false_positives);
  EXPECT_EQ(tn, r.metrics->filter_score().true_negatives);
  EXPECT_GE(r.metrics->filter_by_range()[0].Recall(), 0.95);
  // The map matches the world geometry to a few centimetres.
  EXPECT_LT(AdnnAgainstGeometry(run, r), 0.05);
}

bool HasEvent(const FollowMetrics& f, const std::string& text) {
  for (const auto& e : f.events)
    if (e.find(text) != std::string::npos) return true;
  return false;
}

// Runs a scenario without SLAM for each seed and hands the run and its result to `check`, with
// "seed N" for messages.
void ForSeeds(const std::string& scenario, const std::vector<std::uint64_t>& seeds,
              const std::function<void(const ResolvedRun&, const RunResult&, const std::string&)>& check,
              const std::function<void(ResolvedRun&)>& adjust = {}) {
  for (const std::uint64_t seed : seeds) {
    ResolvedRun run = Resolve(scenario, "none");
    run.seed = seed;
    if (adjust) adjust(run);
    check(run, RunScenario(run, {}, Clock), "seed " + std::to_string(seed));
  }
}

// True robot positions (world frame) at the scans nearest to the given times.
std::vector<Eigen::Vector2d> RobotAt(const ResolvedRun& run, const std::vector<double>& times_s, RunResult* out) {
  std::vector<Eigen::Vector2d> at(times_s.size(), Eigen::Vector2d::Constant(NAN));
  struct Truth : sim::SimObserver {
    const std::vector<double>& times_s;
    std::vector<Eigen::Vector2d>& at;
    Truth(const std::vector<double>& t, std::vector<Eigen::Vector2d>& a) : times_s(t), at(a) {}
    void OnScan(const sim::ScanFrame& f) override {
      for (std::size_t i = 0; i < times_s.size(); ++i)
        if (std::abs(f.truth.stamp_s - times_s[i]) < 0.0125) at[i] = f.truth.robot_pose.Translation();
    }
  } truth(times_s, at);
  RunHooks hooks;
  hooks.observers.push_back(&truth);
  *out = RunScenario(run, hooks, Clock);
  return at;
}

// Scan or odometry dropouts of 0.1-2 s in the middle of following: one longer than the follower's
// stale timeout (0.25 s) stops the robot and is reported; a shorter one is ridden through. Either way
// the run completes without collision.
TEST(ClosedLoop, ScanDropoutStopsThenResumes) {
  // The range of dropouts, 0.1-2 s, of scans and of odometry, in the middle of following.
  for (const double length_s : {0.1, 1.5, 2.0}) {
    for (const bool odometry : {false, true}) {
      ResolvedRun run = Resolve("corridor_1_person.yaml", "none");
      (odometry ? run.faults.odom_dropouts : run.faults.scan_dropouts) = {{30.0, 30.0 + length_s}};
      const RunResult r = RunScenario(run, {}, Clock);
      const FollowMetrics& f = r.metrics->follow();
      const std::string what = std::string(odometry ? "odometry" : "scan") + " dropout " + std::to_string(length_s) + " s";
      EXPECT_EQ(HasEvent(f, "stale"), length_s > run.modules.follow.stale_timeout_s) << what;
      EXPECT_EQ(f.collisions_static + f.collisions_people, 0) << what;
      EXPECT_EQ(f.wrong_person_switches, 0) << what;
      EXPECT_TRUE(r.route_completed) << what << ": " << r.termination;
    }
  }
}

// The paper's 2-people start: leader and colleague set off together. Both stand paired in the
// selection zone when the start region opens (start_standing_after_s), and the closer leader is
// chosen at once; the robot follows it for the whole route.
TEST(ClosedLoop, TwoPeopleSettingOffTogetherTheCloserIsFollowed) {
  ForSeeds("corridor_2_people_abreast.yaml", {1, 2, 3},
           [](const ResolvedRun& run, const RunResult& r, const std::string& what) {
    const FollowMetrics& f = r.metrics->follow();
    EXPECT_EQ(f.wrong_person_switches, 0) << what;
    EXPECT_NEAR(f.target_distance_m.Mean(), run.modules.follow.follow_distance_m, 0.2) << what;
    EXPECT_EQ(f.collisions_static + f.collisions_people, 0) << what;
    EXPECT_TRUE(r.route_completed) << what << ": " << r.termination;
  });
}

// The same start chosen by δ alone (no start region), with the paper's tracker rules
// (worlds/params/tracker_paper.yaml): the farther colleague is confirmed first, and the selector's
// settling (select_settle_s) moves the choice to the closer leader within a fraction of a second.
// (At mwf's tracker defaults the closer leader is confirmed first, and settling has nothing to do.)
TEST(ClosedLoop, TwoPeopleSettingOffTogetherSettlingCorrectsTheFirstChoice) {
  ForSeeds("corridor_2_people_abreast.yaml", {1, 2, 3},
           [](const ResolvedRun& run, const RunResult& r, const std::string& what) {
    const FollowMetrics& f = r.metrics->follow();
    EXPECT_TRUE(HasEvent(f, "instead of")) << what;
    EXPECT_EQ(f.wrong_person_switches, 1) << what;  // the first choice, corrected
    EXPECT_NEAR(f.target_distance_m.Mean(), run.modules.follow.follow_distance_m, 0.2) << what;
    EXPECT_TRUE(r.route_completed) << what << ": " << r.termination;
  }, [](ResolvedRun& run) {
    run.modules.follow.target.start_standing = false;
    const config::Document d = config::LoadFile(std::string(MWF_SOURCE_DIR) + "/worlds/params/tracker_paper.yaml");
    config::MapReader root(d.root, d.file);
    config::MapReader t = root.Child("tracker");
    run.modules.pipeline.tracker = tracking::LoadTrackerConfig(t);
  });
}

// Scanners other than the UTM-30LX (any resolution and rate): a 5 Hz scan, a 1°/beam one (which
// gets legs_combined, as every resolution outside 0.3–0.45°) and a 360°, 0.5°/beam, 10 Hz one. The leader walks under a
// metre before it waits for the robot; at 5 Hz its legs are paired too late to have walked δ, so it
// is started standing in the selection zone after 2 s (TargetSelectorConfig::start_standing).
TEST(ClosedLoop, FollowsAndFiltersWithOtherScanners) {
  const std::vector<std::vector<std::string>> scanners = {
      {"laser.rate_hz=5"}, {"laser.resolution_deg=1.0"}, {"laser.fov_deg=360", "laser.resolution_deg=0.5", "laser.rate_hz=10"}};
  for (const auto& set : scanners) {
    RunOptions o;
    o.scenario_path = std::string(MWF_SOURCE_DIR) + "/worlds/scenarios/corridor_1_person.yaml";
    o.slam = "none";
    o.write_bag = o.write_images = false;
    o.set = set;
    const ResolvedRun run = ResolveRun(o);
    const RunResult r = RunScenario(run, {}, Clock);
    const FollowMetrics& f = r.metrics->follow();
    const std::string what = set.front() + (set.size() > 1 ? " ..." : "");
    EXPECT_TRUE(r.route_completed) << what << ": " << r.termination;
    EXPECT_EQ(f.collisions_static + f.collisions_people, 0) << what;
    EXPECT_EQ(f.wrong_person_switches, 0) << what;
    EXPECT_NEAR(f.target_distance_m.Mean(), run.modules.follow.follow_distance_m, 0.2) << what;
    EXPECT_GE(r.metrics->filter_score().Precision(), 0.95) << what;
    EXPECT_GE(r.metrics->filter_score().Recall(), 0.95) << what;
  }
}

// No person in view: the follower waits where it is, and the run ends with an honest metrics file.
TEST(ClosedLoop, NoPersonInViewRobotWaitsInPlace) {
  // The leader stands round the corner of the L corridor, out of sight, and never walks.
  ResolvedRun run = Resolve("l_corridor_target_leaves.yaml", "none");
  run.scenario.people[0].start = {10.9, 9.0, -M_PI / 2};
  run.scenario.people[0].trigger.time_s = 1e6;
  run.scenario.duration_s = 20.0;
  RunResult r;
  const auto at = RobotAt(run, {0.0, 19.9}, &r);
  const FollowMetrics& f = r.metrics->follow();
  EXPECT_LT((at[0] - at[1]).norm(), 0.01);
  EXPECT_EQ(f.time_following_s, 0.0);
  EXPECT_TRUE(f.events.empty());  // no target was ever selected
  EXPECT_EQ(f.collisions_static + f.collisions_people, 0);
  EXPECT_FALSE(r.route_completed);
}

// Issue acceptance: the leader turns a blind corner and is out of sight for about 2 s while a
// bystander comes round it towards the robot; the robot re-acquires the leader, never the bystander.
TEST(ClosedLoop, CornerOcclusionReacquiresTheLeaderNotTheBystander) {
  ForSeeds("l_corridor_corner_occlusion.yaml", {1, 2, 3},
           [](const ResolvedRun&, const RunResult& r, const std::string& what) {
    const FollowMetrics& f = r.metrics->follow();
    EXPECT_GE(f.longest_leader_occlusion_s, 1.5) << what;
    EXPECT_GE(f.reacquisitions, 1) << what;
    EXPECT_TRUE(HasEvent(f, "re-acquired")) << what;
    EXPECT_EQ(f.wrong_person_switches, 0) << what;
    EXPECT_EQ(f.collisions_static + f.collisions_people, 0) << what;
    EXPECT_TRUE(r.route_completed) << what << ": " << r.termination;
  });
}

// The leader stands still 1 m in front of the robot for 30 s: the robot stops at the following
// distance, does not creep closer, keeps the target and resumes when it walks on.
TEST(ClosedLoop, PersonStandingInFrontForALongTimeRobotWaitsThenResumes) {
  const ResolvedRun run = Resolve("l_corridor_person_stands_in_front.yaml", "none");
  RunResult r;
  const auto at = RobotAt(run, {15.0, 35.0}, &r);  // the leader stands from about 9 s to 38 s
  const FollowMetrics& f = r.metrics->follow();
  EXPECT_LT((at[0] - at[1]).norm(), 0.01) << "the robot moved while the leader stood";
  EXPECT_GE(f.target_distance_m.min, run.modules.follow.min_clearance_to_target_m);
  EXPECT_EQ(f.time_target_lost_s, 0.0);
  EXPECT_EQ(f.wrong_person_switches, 0);
  EXPECT_EQ(f.collisions_static + f.collisions_people, 0);
  EXPECT_TRUE(r.route_completed) << r.termination;
}

// The leader leaves the map through a door: the robot searches, then stops and waits, says so, and
// the metrics count the time lost.
TEST(ClosedLoop, TargetLeavingTheMapRobotStopsAndWaits) {
  const ResolvedRun run = Resolve("l_corridor_target_leaves.yaml", "none");
  RunResult r;
  const auto at = RobotAt(run, {45.0, 69.9}, &r);  // the leader is gone at about 35 s
  const FollowMetrics& f = r.metrics->follow();
  EXPECT_TRUE(HasEvent(f, "lost"));
  EXPECT_TRUE(HasEvent(f, "stopped, waiting"));
  EXPECT_LT((at[0] - at[1]).norm(), 0.01) << "the robot moved while waiting";
  EXPECT_GT(f.time_target_lost_s, 30.0);
  EXPECT_EQ(f.reacquisitions, 0);
  EXPECT_EQ(f.collisions_static + f.collisions_people, 0);
}

double StatValue(const slam::SlamStats& s, const std::string& name) {
  for (const auto& [k, v] : s.values)
    if (k == name) return v;
  return -1.0;
}

// Issue acceptance (graph back end): 1.25 laps of the shipped ring corridor with odometry drifting by
// about 0.015 rad/m; the loop closes and the trajectory error is a small fraction of dead reckoning's.
TEST(ClosedLoop, RingCorridorLoopClosesUnderLargeOdometryDrift) {
  const ResolvedRun run = Resolve("ring_corridor_loop.yaml", "graph");
  const RunResult r = RunScenario(run, {}, Clock);
  ASSERT_TRUE(r.route_completed) << r.termination;
  const double odom_ate = Ate(r, r.odom_in_map);
  const double slam_ate = Ate(r, r.pipeline->slam()->Trajectory());
  ::testing::Test::RecordProperty("odom_ate_m", std::to_string(odom_ate));
  ::testing::Test::RecordProperty("slam_ate_m", std::to_string(slam_ate));
  EXPECT_GT(odom_ate, 1.0);
  EXPECT_LT(slam_ate, 0.05 * odom_ate);
  EXPECT_GT(StatValue(r.pipeline->slam()->Stats(), "loop_closures_accepted"), 0.0);
}

// The estimate's last pose and the true pose at its time (map frame).
std::pair<Pose2, Pose2> EndAndTruth(const RunResult& r) {
  const auto est = r.pipeline->slam()->Trajectory();
  if (est.empty() || r.truth_in_map.empty()) return {};
  const slam::StampedPose& end = est.back();
  const slam::StampedPose* truth = &r.truth_in_map.front();
  for (const slam::StampedPose& t : r.truth_in_map)
    if (std::abs(t.stamp_s - end.stamp_s) < std::abs(truth->stamp_s - end.stamp_s)) truth = &t;
  return {end.pose, truth->pose};
}

// Degenerate corridor (worlds/plain_corridor.yaml): along most of the 64 m drive the scanner sees
// neither end, so only odometry constrains the pose along the corridor. The rbpf must not drift back
// along it (with OctoMap's stronger miss update it ended 0.72 m short, ATE 0.31 m, against
// dead reckoning's 0.066 m): its end point stays within 0.25 m of the truth and its ATE within
// 0.05 m of dead reckoning's.
// `set`: --set overrides (e.g. map updates every 0.25 m with the motion prior).
void ExpectCorridorNotShortened(const std::vector<std::string>& set) {
  const ResolvedRun run = Resolve("plain_corridor_no_people.yaml", "rbpf", true, set);
  const RunResult r = RunScenario(run, {}, Clock);
  ASSERT_TRUE(r.route_completed) << r.termination;
  const auto est = r.pipeline->slam()->Trajectory();
  ASSERT_FALSE(est.empty());
  ASSERT_FALSE(r.truth_in_map.empty());
  const auto [end, truth] = EndAndTruth(r);
  EXPECT_GT(truth.x, 60.0);
  EXPECT_LT(std::hypot(end.x - truth.x, end.y - truth.y), 0.25);
  const double odom_ate = Ate(r, r.odom_in_map);
  const double slam_ate = Ate(r, est);
  ::testing::Test::RecordProperty("odom_ate_m", std::to_string(odom_ate));
  ::testing::Test::RecordProperty("slam_ate_m", std::to_string(slam_ate));
  EXPECT_LT(slam_ate, odom_ate + 0.05);
}

TEST(ClosedLoop, FeaturelessCorridorIsNotShortened) { ExpectCorridorNotShortened({}); }

// With map updates every 0.25 m each climb moves the pose along the corridor by the score's noise
// (without the prior: ATE 0.79 m, the end 2.5 m long at seed 1); the motion prior holds it there.
TEST(ClosedLoop, FeaturelessCorridorWithFrequentUpdatesIsHeldByTheMotionPrior) {
  ExpectCorridorNotShortened({"rbpf.linear_update_m=0.25", "rbpf.motion_prior_weight=5"});
}

// One scenario run with the people filter on ([0]) and off ([1]), rbpf: how far the estimate ends
// short of the truth along x, the ADNN against the geometry, and the ATE (all m), also recorded as
// test properties. Fails fatally when a route is not completed or the truth ends before min_truth_x_m.
struct FilterComparison {
  double shortfall_m[2] = {0.0, 0.0}, adnn_m[2] = {0.0, 0.0}, ate_m[2] = {0.0, 0.0};
};
void CompareFilterOnAndOff(const std::string& scenario, const std::vector<std::string>& set,
                           const std::string& slam_config, double min_truth_x_m, FilterComparison& c) {
  for (const bool filter : {true, false}) {
    const ResolvedRun run = Resolve(scenario, "rbpf", filter, set, slam_config);
    const RunResult r = RunScenario(run, {}, Clock);
    ASSERT_TRUE(r.route_completed) << r.termination;
    const auto [end, truth] = EndAndTruth(r);
    ASSERT_GT(truth.x, min_truth_x_m);
    const int k = filter ? 0 : 1;
    c.shortfall_m[k] = truth.x - end.x;
    c.adnn_m[k] = AdnnAgainstGeometry(run, r);
    c.ate_m[k] = Ate(r, r.pipeline->slam()->Trajectory());
  }
  ::testing::Test::RecordProperty("adnn_filtered_cm", std::to_string(100.0 * c.adnn_m[0]));
  ::testing::Test::RecordProperty("adnn_raw_cm", std::to_string(100.0 * c.adnn_m[1]));
  ::testing::Test::RecordProperty("ate_filtered_m", std::to_string(c.ate_m[0]));
  ::testing::Test::RecordProperty("ate_raw_m", std::to_string(c.ate_m[1]));
}

// The paper's main result (Sec. III, 2 people in a corridor: mapping error 80 cm raw, 6 cm filtered),
// where our simulation shows it: two people walking ahead of the robot down the plain corridor, map
// updates every 0.25 m (with the motion prior). Raw, the people's ghosts of the last update lie
// 0.25 m behind their legs and pull each match back: the map ends metres short. Filtered, it does not.
TEST(ClosedLoop, PeopleFilterKeepsAPlainCorridorFromShortening) {
  FilterComparison c;
  CompareFilterOnAndOff("plain_corridor_2_people_abreast.yaml",
                        {"rbpf.linear_update_m=0.25", "rbpf.motion_prior_weight=5"}, "", 60.0, c);
  if (HasFatalFailure()) return;
  EXPECT_LT(std::abs(c.shortfall_m[0]), 1.0);  // seed 1: 0.68 m long
  EXPECT_GT(c.shortfall_m[1], 1.5);            // seed 1: 2.06 m short
  EXPECT_GT(c.adnn_m[1], 2.0 * c.adnn_m[0]);   // seed 1: 7.6 against 2.8 cm
}

// The people filter's effect in the shipped corridor (the paper's Sec. III comparison, smaller than its
// 80 -> 6 cm), with the rbpf settings of Clearpath's stock GMapping launch (worlds/params/
// rbpf_clearpath.yaml: updates every 0.1 m, beams used to 5 m). Raw, the leader's and the bystander's
// legs, a large share of the beams within 5 m, pull the matches back: the map ends short and the
// trajectory error is about three times the filtered run's (seeds 1-5: ATE 0.135-0.204 against
// 0.037-0.093 m, ADNN against the geometry 3.9-5.4 against 2.7-3.1 cm).
TEST(ClosedLoop, PeopleFilterKeepsTheCorridorMapWithClearpathSettings) {
  FilterComparison c;
  CompareFilterOnAndOff("corridor_2_people.yaml", {}, "rbpf_clearpath.yaml", 30.0, c);
  if (HasFatalFailure()) return;
  EXPECT_LT(c.ate_m[0], 0.5 * c.ate_m[1]);                  // seed 1: 0.047 against 0.142 m
  EXPECT_GT(c.shortfall_m[1], 0.3);                         // seed 1: 0.44 m short
  EXPECT_LT(c.shortfall_m[0], c.shortfall_m[1] - 0.2);      // seed 1: 0.17 m short
  EXPECT_GT(c.adnn_m[1], 1.25 * c.adnn_m[0]);               // seed 1: 3.99 against 2.72 cm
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
