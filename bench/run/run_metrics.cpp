#include "bench/run/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "bench/export/json_io.hpp"
#include "sim/scenario/geometry_query.hpp"

namespace mwf::run {

void Stat::Add(double v) {
  if (!std::isfinite(v)) return;
  if (n == 0) min = max = v;
  min = std::min(min, v);
  max = std::max(max, v);
  ++n;
  sum += v;
  sum_sq += v * v;
}

double Stat::Std() const {
  if (n < 2) return 0.0;
  const double m = Mean();
  return std::sqrt(std::max(0.0, sum_sq / static_cast<double>(n) - m * m));
}

nlohmann::ordered_json Stat::ToJson() const {
  using exporter::NumberG;
  return {{"mean", NumberG(Mean())},
          {"std", NumberG(Std())},
          {"min", NumberG(min)},
          {"max", NumberG(max)},
          {"n", n}};
}

RunMetrics::RunMetrics(const world::Geometry& geometry, double length_m, double width_m)
    : geometry_(geometry), length_m_(length_m), width_m_(width_m) {}

namespace {

// Distance from a point to a rectangle footprint (0 inside).
double FootprintDistance(const Pose2& pose, double length, double width, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = pose.Inverse().Transform(p);
  const double dx = std::max(0.0, std::abs(local.x()) - length / 2.0);
  const double dy = std::max(0.0, std::abs(local.y()) - width / 2.0);
  return std::hypot(dx, dy);
}

const agents::PersonState* Leader(const sim::GroundTruth& t) {
  for (const auto& p : t.people)
    if (p.role == agents::Role::kLeader) return &p;
  return nullptr;
}

}  // namespace

void RunMetrics::OnScan(const sim::ScanFrame& frame, const pipeline::ScanResult& result) {
  if (!result.used) return;
  // Filter precision/recall against per-beam labels.
  std::vector<bool> is_person(frame.labels.size());
  std::vector<bool> person_seen(frame.truth.people.size() + 1, false);
  for (std::size_t i = 0; i < frame.labels.size(); ++i) {
    is_person[i] = frame.labels[i].kind == sim::HitKind::kPerson;
    const int id = frame.labels[i].person_id;
    if (is_person[i] && id >= 1 && static_cast<std::size_t>(id) < person_seen.size()) person_seen[id] = true;
  }
  filter_ += filter::ScoreFilter(frame.scan, result.filtered.removed, is_person);
  // Per range band: the scan with the other bands' beams made no-returns (ScoreFilter skips them).
  LaserScan banded = frame.scan;
  for (std::size_t b = 0; b < kFilterRangeBandsM.size(); ++b) {
    const double lo = kFilterRangeBandsM[b];
    const double hi = b + 1 < kFilterRangeBandsM.size() ? kFilterRangeBandsM[b + 1] : HUGE_VAL;
    for (std::size_t i = 0; i < banded.ranges.size(); ++i) {
      const float r = frame.scan.ranges[i];
      banded.ranges[i] = r >= lo && r < hi ? r : std::numeric_limits<float>::quiet_NaN();
    }
    filter_by_range_[b] += filter::ScoreFilter(banded, result.filtered.removed, is_person);
  }
  if (const agents::PersonState* leader = Leader(frame.truth)) {
    const bool seen = leader->id >= 1 && static_cast<std::size_t>(leader->id) < person_seen.size() && person_seen[leader->id];
    if (seen) {
      leader_unseen_since_s_.reset();
    } else {
      if (!leader_unseen_since_s_) leader_unseen_since_s_ = frame.scan.stamp_s;
      follow_.longest_leader_occlusion_s =
          std::max(follow_.longest_leader_occlusion_s, frame.scan.stamp_s - *leader_unseen_since_s_);
    }
  }

  // CLEAR-MOT in the world frame at this scan; a person counts as ground truth when at least one
  // beam hit them (visible), tracks are moved from the odometry frame by the true robot pose.
  const Pose2 world_from_odom = frame.truth.robot_pose * result.odom.pose.Inverse();
  std::vector<eval_tracking::MotObject> truth, hyp;
  for (const auto& p : frame.truth.people)
    if (p.id >= 1 && static_cast<std::size_t>(p.id) < person_seen.size() && person_seen[p.id])
      truth.push_back({p.id, p.position});
  for (const auto& t : result.people) hyp.push_back({t.id, world_from_odom.Transform(t.position)});
  mot_.AddFrame(truth, hyp);

  // Motion smoothness and clearances from the truth at scan rate.
  const sim::GroundTruth& tr = frame.truth;
  if (prev_truth_) {
    const double dt = tr.stamp_s - prev_truth_->stamp_s;
    if (dt > 0) {
      follow_.path_length_m += (tr.robot_pose.Translation() - prev_truth_->robot_pose.Translation()).norm();
      const double v = std::hypot(tr.robot_velocity.vx, tr.robot_velocity.vy);
      follow_.speed_mps.Add(v);
      follow_.yaw_rate_rps.Add(std::abs(tr.robot_velocity.wz));
      if (prev_speed_) {
        const double a = (v - *prev_speed_) / dt;
        follow_.accel_mps2.Add(std::abs(a));
        if (prev_accel_) follow_.jerk_mps3.Add(std::abs((a - *prev_accel_) / dt));
        prev_accel_ = a;
      }
      prev_speed_ = v;
    }
  }
  prev_truth_ = tr;
  for (const auto& p : tr.people) {
    if (p.gone) continue;  // left the world
    for (const auto& leg : p.legs)
      follow_.min_clearance_people_m = std::min(
          follow_.min_clearance_people_m, FootprintDistance(tr.robot_pose, length_m_, width_m_, leg.center) - leg.radius_m);
  }
  follow_.min_clearance_walls_m =
      std::min(follow_.min_clearance_walls_m, world::FootprintCollision(geometry_, tr.robot_pose, length_m_, width_m_).distance_m);
}

void RunMetrics::OnFollow(double now_s, const follow::FollowerOutput& out, const pipeline::ScanResult* last_scan,
                          const sim::GroundTruth& truth) {
  const double dt = last_follow_s_ ? now_s - *last_follow_s_ : 0.0;
  last_follow_s_ = now_s;
  if (!out.event.empty()) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f s: ", now_s);
    follow_.events.push_back(b + out.event);
  }
  const agents::PersonState* leader = Leader(truth);
  if (out.state == follow::FollowState::kFollowing) {
    follow_.time_following_s += dt;
    if (leader) follow_.target_distance_m.Add((leader->position - truth.robot_pose.Translation()).norm());
  } else if (out.target_id) {
    follow_.time_target_lost_s += dt;
  }
  // Which person is the followed track? The truth person nearest to it (within 0.75 m).
  if (out.target_id && last_scan && last_scan->used && leader) {
    const Pose2 world_from_odom = truth.robot_pose * last_scan->odom.pose.Inverse();
    for (const auto& t : last_scan->people) {
      if (t.id != *out.target_id) continue;
      const Eigen::Vector2d p = world_from_odom.Transform(t.position);
      const agents::PersonState* nearest = nullptr;
      double best = 0.75;
      for (const auto& q : truth.people) {
        if (q.gone) continue;
        const double d = (q.position - p).norm();
        if (d < best) {
          best = d;
          nearest = &q;
        }
      }
      if (nearest) {
        const bool is_leader = nearest->role == agents::Role::kLeader;
        if (!is_leader && followed_is_leader_) ++follow_.wrong_person_switches;
        followed_is_leader_ = is_leader;
      }
    }
  }
}

void RunMetrics::Finish(const sim::GroundTruth& truth, bool route_completed, int reacquisitions) {
  follow_.reacquisitions = reacquisitions;
  follow_.collisions_static = truth.contacts.static_begun;
  follow_.collisions_people = truth.contacts.person_begun;
  follow_.route_completed = route_completed;
}

nlohmann::ordered_json RunMetrics::FilterJson() const {
  using exporter::NumberG;
  nlohmann::ordered_json j;
  j["precision"] = NumberG(filter_.Precision());
  j["recall"] = NumberG(filter_.Recall());
  j["true_positives"] = filter_.true_positives;
  j["false_positives"] = filter_.false_positives;
  j["false_negatives"] = filter_.false_negatives;
  j["true_negatives"] = filter_.true_negatives;
  nlohmann::ordered_json bands = nlohmann::ordered_json::array();
  for (std::size_t b = 0; b < kFilterRangeBandsM.size(); ++b) {
    const filter::FilterScore& f = filter_by_range_[b];
    nlohmann::ordered_json band;
    band["from_m"] = NumberG(kFilterRangeBandsM[b]);
    band["to_m"] = b + 1 < kFilterRangeBandsM.size() ? NumberG(kFilterRangeBandsM[b + 1]) : nullptr;  // last: open
    band["person_points"] = f.true_positives + f.false_negatives;
    band["precision"] = NumberG(f.Precision());
    band["recall"] = NumberG(f.Recall());
    bands.push_back(std::move(band));
  }
  j["by_range"] = std::move(bands);
  return j;
}

nlohmann::ordered_json RunMetrics::TrackingJson() const { return mot_.Result().ToJson(); }

nlohmann::ordered_json RunMetrics::FollowJson(bool follow_enabled) const {
  using exporter::NumberG;
  const FollowMetrics& f = follow_;
  nlohmann::ordered_json j;
  j["follower"] = follow_enabled;
  j["target_distance_m"] = f.target_distance_m.ToJson();
  j["time_following_s"] = NumberG(f.time_following_s);
  j["time_target_lost_s"] = NumberG(f.time_target_lost_s);
  j["reacquisitions"] = f.reacquisitions;
  j["longest_leader_occlusion_s"] = NumberG(f.longest_leader_occlusion_s);
  j["wrong_person_switches"] = f.wrong_person_switches;
  j["path_length_m"] = NumberG(f.path_length_m);
  j["speed_mps"] = f.speed_mps.ToJson();
  j["accel_mps2"] = f.accel_mps2.ToJson();
  j["jerk_mps3"] = f.jerk_mps3.ToJson();
  j["yaw_rate_rps"] = f.yaw_rate_rps.ToJson();
  j["min_clearance_people_m"] = NumberG(f.min_clearance_people_m);
  j["min_clearance_walls_m"] = NumberG(f.min_clearance_walls_m);
  j["collisions_static"] = f.collisions_static;
  j["collisions_people"] = f.collisions_people;
  j["route_completed"] = f.route_completed;
  j["events"] = f.events;
  return j;
}

}  // namespace mwf::run
