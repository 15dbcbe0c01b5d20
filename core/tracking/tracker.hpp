// Leg and person tracker of the paper's Section II-A (after Leigh et al. 2015, "Person tracking and
// following with 2D laser scanners"): one constant-velocity Kalman filter per leg, GNN association
// by Munkres on a gated distance cost, person initiation from pairs of leg tracks, deletion by
// covariance and confidence. Tracks live in the odometry frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "core/tracking/kalman.hpp"
#include "core/tracking/local_grid.hpp"
#include "core/tracking/tracker_config.hpp"
#include "core/types/people.hpp"
#include "core/types/pose2.hpp"

namespace mwf::tracking {

// A classified cluster below γ: it may continue a leg track (TrackerConfig::weak_detections_continue),
// and its points count as static where it does not.
struct WeakDetection {
  LegDetection detection;               // centre and forest confidence (< γ)
  std::vector<Eigen::Vector2d> points;  // its valid scan points
};

// One scan's worth of tracker input. Positions are in the scan (sensor) frame.
struct TrackerInput {
  double stamp_s = 0.0;
  Pose2 scan_in_odom;                          // pose of the sensor frame in the odometry frame
                                               // (identity when there is no odometry)
  std::vector<LegDetection> legs;              // clusters classified as legs (confidence ≥ γ)
  std::vector<WeakDetection> weak;             // classified clusters below γ
  std::vector<Eigen::Vector2d> static_points;  // points of the clusters that were not classified
};

struct LegTrack {
  std::uint32_t id = 0;
  LegKalman filter;
  double confidence = 0.0;
  bool matched = false;          // had a detection at the last accepted scan
  std::uint32_t person_id = 0;   // 0 = not part of a person
  double path_m = 0.0;           // distance travelled (dead-band odometer, TrackerConfig::motion)
  double free_since_path_m = 0.0;  // path_m when it last left a person (one-legged starts count from here)
  double last_strong_s = 0.0;      // stamp of its last detection at or above γ
  Eigen::Vector2d odometer_anchor = Eigen::Vector2d::Zero();  // where the odometer last counted
};

struct TrackerStats {
  std::uint64_t scans_accepted = 0;
  std::uint64_t scans_skipped_time = 0;     // stamp not after the previous one, or non-finite
  std::uint64_t scans_skipped_pose = 0;     // non-finite scan pose
  std::uint64_t resets = 0;                 // gaps larger than max_time_gap_s
  std::uint64_t detections_dropped = 0;     // non-finite detection positions or confidences
  std::uint64_t people_started = 0;
  std::uint64_t people_started_in_region = 0;  // of those, started without δ in the expected region
  std::uint64_t people_started_single = 0;     // of those, started from one leg track
};

class Tracker {
 public:
  explicit Tracker(const TrackerConfig& config = {});

  // Processes one scan. Returns false (and changes nothing but the counters) when the scan is
  // skipped: stamp non-finite or not later than the last accepted one, or a non-finite pose.
  // A gap above max_time_gap_s first drops every track (ids keep counting), then runs the scan.
  bool Update(const TrackerInput& input);

  // Confirmed people in the odometry frame, sorted by id: position = midpoint of the two legs'
  // estimates (the one leg's when the other is lost), covariance = mean position covariance / 4 for
  // two legs, confidence = mean leg confidence.
  std::vector<PersonTrack> People() const;
  const std::vector<LegTrack>& Legs() const { return legs_; }
  const TrackerStats& Stats() const { return stats_; }
  const TrackerConfig& Config() const { return config_; }
  // Sets (or clears, with nullopt) the expected-person region used from the next Update on: a pair
  // of free leg tracks inside it starts a person without the δ motion test once it has been a pair
  // for expected_min_pair_s, because a followed person who waits out of sight around a corner never
  // walks δ before the robot sees it again. The confidence and free-space tests still apply.
  void SetExpectedPerson(const std::optional<ExpectedPersonRegion>& region) { expected_ = region; }
  // True when the local grid marks the cell of p (odometry frame) free of static objects.
  bool IsFree(const Eigen::Vector2d& p_in_odom) const { return grid_.IsFree(p_in_odom, last_stamp_); }

 private:
  struct Person {
    std::uint32_t id = 0;
    std::uint32_t legs[2] = {0, 0};   // leg track ids, 0 = none
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
    double confidence = 0.0;
    double last_leg_stamp_s = 0.0;  // last time it had at least one leg track
  };
  struct Candidate {
    Eigen::Vector2d anchor_a, anchor_b;  // positions of the two legs when they became a pair
    double path_a_m = 0.0, path_b_m = 0.0;  // their odometers then
    double paired_since_s = 0.0;
  };

  void Reset();
  // Associates strong (≥ γ) and weak detections with the predicted tracks; unmatched strong ones
  // start tracks. Returns, per weak detection, whether it continued a track.
  std::vector<bool> AssociateAndUpdate(const std::vector<LegDetection>& dets_odom, std::size_t num_strong, double dt_s);
  bool MovedTogether(const LegTrack& a, const LegTrack& b, const Candidate& c) const;
  void DeleteLegs();
  void UpdatePeople(double dt_s);
  void StartPeople();
  // Makes a person of leg a and, when given, leg b (both free), and counts the start.
  void StartPerson(LegTrack& a, LegTrack* b);
  LegTrack* FindLeg(std::uint32_t id);
  const LegTrack* FindLeg(std::uint32_t id) const;
  std::uint32_t NearestFreeLeg(const Eigen::Vector2d& p, double max_dist) const;
  void RefreshPerson(Person& p) const;

  TrackerConfig config_;
  LocalGrid grid_;
  std::vector<LegTrack> legs_;
  std::vector<Person> people_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, Candidate> candidates_;
  std::uint32_t next_leg_id_ = 1;
  std::uint32_t next_person_id_ = 1;
  bool has_stamp_ = false;
  double last_stamp_ = 0.0;
  std::uint64_t scans_since_prune_ = 0;
  std::optional<ExpectedPersonRegion> expected_;
  TrackerStats stats_;
};

// Expresses odometry-frame people in another frame whose pose in the odometry frame is
// frame_in_odom (e.g. the scan frame, for the people filter): positions, velocities, covariances.
std::vector<PersonTrack> PeopleInFrame(const std::vector<PersonTrack>& people_in_odom, const Pose2& frame_in_odom);

}  // namespace mwf::tracking
