// Per-run measurements against the simulator's ground truth (bench only; never fed to core):
// people-filter point precision/recall (paper II-B), CLEAR-MOT of the tracker, following quality
// (paper II-C; Leigh et al. 2015 report 1.33 ± 0.57 m mean following distance), smoothness,
// clearances and collisions.
#pragma once

#include <cstdint>
#include <array>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/eval_tracking/clear_mot.hpp"
#include "core/filter/people_filter.hpp"
#include "core/follow/follower.hpp"
#include "core/pipeline/pipeline.hpp"
#include "sim/engine/ground_truth.hpp"
#include "sim/scenario/geometry.hpp"

namespace mwf::run {

// Running mean, standard deviation, minimum and maximum.
struct Stat {
  std::size_t n = 0;
  double sum = 0.0, sum_sq = 0.0;
  double min = 0.0, max = 0.0;
  void Add(double v);
  double Mean() const { return n ? sum / static_cast<double>(n) : 0.0; }
  double Std() const;
  nlohmann::ordered_json ToJson() const;  // {"mean":…, "std":…, "min":…, "max":…, "n":…}, 6 significant digits
};

struct FollowMetrics {
  Stat target_distance_m;          // true distance robot centre → leader centre while following
  double time_following_s = 0.0;
  double time_target_lost_s = 0.0; // follower not tracking its target
  int reacquisitions = 0;
  double longest_leader_occlusion_s = 0.0;  // longest run of scans with no beam on the leader
  int wrong_person_switches = 0;   // the followed track became another person than the leader
  double path_length_m = 0.0;
  Stat speed_mps, accel_mps2, jerk_mps3, yaw_rate_rps;
  double min_clearance_people_m = 1e9;  // robot footprint to the nearest leg surface
  double min_clearance_walls_m = 1e9;   // robot footprint to static structure
  int collisions_static = 0;
  int collisions_people = 0;
  bool route_completed = false;
  std::vector<std::string> events;      // follower state changes with their times
};

class RunMetrics {
 public:
  RunMetrics(const world::Geometry& geometry, double footprint_length_m, double footprint_width_m);

  // One processed scan: what the pipeline made of it and the truth at that instant.
  void OnScan(const sim::ScanFrame& frame, const pipeline::ScanResult& result);
  // One follower step at `now_s` (closed loop only).
  void OnFollow(double now_s, const follow::FollowerOutput& out, const pipeline::ScanResult* last_scan,
                const sim::GroundTruth& truth);
  // Final contacts, completion and the follower's re-acquisition count.
  void Finish(const sim::GroundTruth& truth, bool route_completed, int reacquisitions);

  const filter::FilterScore& filter_score() const { return filter_; }
  // The filter score of the beams whose range falls in each of kFilterRangeBandsM ([lo, next lo); the
  // last band is open), so a low recall can be traced to near or far people.
  static constexpr std::array<double, 4> kFilterRangeBandsM = {0.0, 3.0, 6.0, 10.0};
  const std::array<filter::FilterScore, 4>& filter_by_range() const { return filter_by_range_; }
  const eval_tracking::ClearMotResult& mot() const { return mot_.Result(); }
  const FollowMetrics& follow() const { return follow_; }
  // The JSON objects of metrics.json: "filter", "tracking", "following" (doubles with 6 significant
  // digits, as std::ostream printed them; bench/export/json_io.hpp).
  nlohmann::ordered_json FilterJson() const;
  nlohmann::ordered_json TrackingJson() const;
  nlohmann::ordered_json FollowJson(bool follow_enabled) const;

 private:
  const world::Geometry& geometry_;
  double length_m_, width_m_;
  filter::FilterScore filter_;
  std::array<filter::FilterScore, 4> filter_by_range_;
  eval_tracking::ClearMot mot_;
  FollowMetrics follow_;
  std::optional<sim::GroundTruth> prev_truth_;
  std::optional<double> prev_speed_, prev_accel_;
  std::optional<double> last_follow_s_;
  std::optional<double> leader_unseen_since_s_;
  bool followed_is_leader_ = true;
};

}  // namespace mwf::run
