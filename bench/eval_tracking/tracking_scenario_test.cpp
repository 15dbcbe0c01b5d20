// Scenario test (issue 3): two people cross in front of a stationary robot in simulation — seen from
// the robot their tracks cross in bearing and the nearer one occludes the farther — and the tracker
// keeps their ids (no ID switch, CLEAR-MOT against the simulator's ground truth).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "bench/eval_tracking/clear_mot.hpp"
#include "core/perception/leg_training.hpp"
#include "core/tracking/detector_input.hpp"
#include "sim/engine/simulation.hpp"

namespace mwf::eval_tracking {
namespace {

// A 14 m × 8 m room [-2, 12] × [-4, 4] with two posts (clutter).
world::Geometry Room() {
  world::Geometry g;
  g.name = "room";
  g.walls.push_back({{{-2, -4}, {12, -4}, {12, 4}, {-2, 4}}, true, "outer"});
  g.posts.push_back({"post_a", {7.0, 2.5}, 0.05});
  g.posts.push_back({"post_b", {2.0, -2.5}, 0.03});
  return g;
}

agents::PersonSpec Walker(const std::string& name, Eigen::Vector2d from, Eigen::Vector2d to, double speed) {
  agents::PersonSpec p;
  p.name = name;
  const Eigen::Vector2d d = to - from;
  p.start = {from.x(), from.y(), std::atan2(d.y(), d.x())};
  p.route = {{to, 0.0, 0.0}};
  p.speed_mps = speed;
  p.yield_distance_m = 0.0;
  return p;
}

struct Collect : sim::SimObserver {
  std::vector<sim::ScanFrame> frames;
  void OnScan(const sim::ScanFrame& f) override { frames.push_back(f); }
};

std::vector<sim::ScanFrame> Simulate(const std::vector<agents::PersonSpec>& people, double seconds,
                                     std::uint64_t seed) {
  sim::Simulation s(Room(), people, {0, 0, 0}, sim::SimConfig{}, seed);
  Collect c;
  s.AddObserver(&c);
  s.RunUntil(seconds);
  return c.frames;
}

// The shipped default model when present, else a forest trained on other simulated walks.
perception::LegForest Forest(const perception::PerceptionConfig& cfg) {
  perception::LegForest f;
  const std::string path = perception::DefaultModelPath();
  if (std::filesystem::exists(path)) {
    f.Load(path);
    return f;
  }
  std::vector<perception::FeatureVector> x;
  std::vector<bool> y;
  const auto frames = Simulate({Walker("a", {1.5, -3}, {9, 3}, 1.0), Walker("b", {9, -3}, {1.5, 2.5}, 1.2),
                                Walker("c", {3, 3}, {3, -3}, 0.8)},
                               7.0, 99);
  for (std::size_t k = 0; k < frames.size(); k += 4) {
    std::vector<bool> is_leg;
    for (const auto& l : frames[k].labels) is_leg.push_back(l.kind == sim::HitKind::kPerson);
    for (const auto& smp : perception::BeamLabelledSamples(frames[k].scan, is_leg, cfg)) {
      x.push_back(smp.features);
      y.push_back(smp.is_leg);
    }
  }
  perception::ForestTrainOptions o;
  o.num_trees = 20;
  f.Train(x, y, o);
  return f;
}

TEST(TrackingScenario, TwoPeopleCrossingKeepTheirIds) {
  const perception::PerceptionConfig cfg;
  const perception::LegDetector detector(cfg, Forest(cfg));
  // A walks left→right 3.5 m ahead, B right→left 5 m ahead: they cross in bearing at t ≈ 3 s.
  const auto frames = Simulate({Walker("A", {3.5, -3.2}, {3.5, 3.2}, 1.0), Walker("B", {5.0, 3.2}, {5.0, -3.2}, 1.0)},
                               6.2, 7);
  tracking::Tracker tracker;
  ClearMot mot;
  std::map<int, std::uint32_t> id_of;  // true person → the track id it had first
  std::size_t switches_by_hand = 0;
  for (const sim::ScanFrame& f : frames) {
    // No odometry: the robot stands still, so the tracker runs in the scan frame.
    ASSERT_TRUE(tracking::TrackScan(detector, tracker, f.scan));
    const auto people = tracker.People();
    std::vector<MotObject> truth, hyps;
    const Pose2 world_to_laser = f.truth.laser_pose.Inverse();
    for (const auto& p : f.truth.people) truth.push_back({p.id, world_to_laser.Transform(p.position)});
    for (const auto& p : people) {
      ASSERT_TRUE(p.position.allFinite() && p.covariance.allFinite());
      hyps.push_back({p.id, p.position});
    }
    if (f.scan.stamp_s >= 1.5) mot.AddFrame(truth, hyps);  // after the δ needed to start tracks
    for (const MotObject& t : truth)
      for (const MotObject& h : hyps)
        if ((t.position - h.position).norm() < 0.3) {
          const auto [it, fresh] = id_of.emplace(static_cast<int>(t.id), static_cast<std::uint32_t>(h.id));
          if (!fresh && it->second != h.id) ++switches_by_hand;
          it->second = static_cast<std::uint32_t>(h.id);
        }
  }
  const ClearMotResult& r = mot.Result();
  EXPECT_EQ(r.id_switches, 0u) << r.ToJson();
  EXPECT_EQ(switches_by_hand, 0u);
  EXPECT_EQ(id_of.size(), 2u);
  EXPECT_NE(id_of[1], id_of[2]);
  EXPECT_GT(r.Mota(), 0.7) << r.ToJson();
  EXPECT_LT(r.Motp(), 0.2) << r.ToJson();
  std::printf("crossing: %s\n", r.ToJson().dump().c_str());
}

}  // namespace
}  // namespace mwf::eval_tracking
