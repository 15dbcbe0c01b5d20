// YAML loading and validation of TrackerConfig.
#include "core/tracking/tracker_config.hpp"

#include <string>

namespace mwf::tracking {
namespace {

void Positive(config::MapReader& r, const std::string& key, double& v) {
  r.Optional(key, v);
  r.Expect(v > 0.0, key, "a positive number");
}

}  // namespace

TrackerConfig LoadTrackerConfig(config::MapReader& r) {
  TrackerConfig c;
  Positive(r, "q", c.kalman.q);
  Positive(r, "r", c.kalman.r);
  Positive(r, "p0", c.kalman.p0);
  Positive(r, "reference_period_s", c.kalman.reference_period_s);
  Positive(r, "delta_m", c.delta_m);
  std::string motion = c.motion == InitiationMotion::kPathLength ? "path_length" : "displacement";
  r.Optional("motion", motion);
  r.Expect(motion == "path_length" || motion == "displacement", "motion", "path_length or displacement");
  c.motion = motion == "path_length" ? InitiationMotion::kPathLength : InitiationMotion::kDisplacement;
  r.Optional("motion_dead_band_m", c.motion_dead_band_m);
  r.Expect(c.motion_dead_band_m >= 0.0, "motion_dead_band_m", "a number >= 0");
  // The odometer never counts a step below the dead band, so with path_length it must be below δ.
  r.Expect(c.motion != InitiationMotion::kPathLength || c.motion_dead_band_m < c.delta_m, "motion_dead_band_m",
           "a number below delta_m (" + std::to_string(c.delta_m) + ") with motion: path_length");
  r.Optional("weak_detections_continue", c.weak_detections_continue);
  r.Optional("weak_only_static_s", c.weak_only_static_s);
  r.Expect(c.weak_only_static_s >= 0.0, "weak_only_static_s", "a time >= 0 (s)");
  r.Optional("single_leg_min_confidence", c.single_leg_min_confidence);
  r.Expect(c.single_leg_min_confidence >= 0.0 && c.single_leg_min_confidence <= 1.0, "single_leg_min_confidence",
           "a number in [0, 1] (0 = off)");
  Positive(r, "single_leg_path_m", c.single_leg_path_m);
  Positive(r, "epsilon", c.epsilon);
  r.Optional("c_min", c.c_min);
  r.Expect(c.c_min >= 0.0 && c.c_min < 1.0, "c_min", "a number in [0, 1)");
  r.Optional("confidence_alpha", c.confidence_alpha);
  r.Expect(c.confidence_alpha > 0.0 && c.confidence_alpha < 1.0, "confidence_alpha", "a number in (0, 1)");
  Positive(r, "gate_m", c.gate_m);
  r.Optional("gate_speed_mps", c.gate_speed_mps);
  r.Expect(c.gate_speed_mps >= 0.0, "gate_speed_mps", "a number >= 0");
  Positive(r, "max_pair_distance_m", c.max_pair_distance_m);
  r.Optional("person_coast_s", c.person_coast_s);
  r.Expect(c.person_coast_s >= 0.0, "person_coast_s", "a number >= 0");
  Positive(r, "max_time_gap_s", c.max_time_gap_s);
  r.Optional("expected_min_pair_s", c.expected_min_pair_s);
  r.Expect(c.expected_min_pair_s >= 0.0, "expected_min_pair_s", "a number >= 0");
  config::MapReader g = r.Child("grid");
  Positive(g, "resolution_m", c.grid.resolution_m);
  Positive(g, "decay_time_s", c.grid.decay_time_s);
  Positive(g, "occupied_time_s", c.grid.occupied_time_s);
  Positive(g, "radius_m", c.grid.radius_m);
  g.Finish();
  r.Finish();
  return c;
}

}  // namespace mwf::tracking
