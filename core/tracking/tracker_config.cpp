// YAML loading, validation and writing of TrackerConfig.
#include "core/tracking/tracker_config.hpp"

#include <string>

namespace mwf::tracking {
namespace {

using config::AtLeast;
using config::Greater;
using config::InRange;

const char* MotionName(InitiationMotion m) { return m == InitiationMotion::kPathLength ? "path_length" : "displacement"; }

}  // namespace

TrackerConfig LoadTrackerConfig(config::MapReader& r) {
  TrackerConfig c;
  r.Read("q", &c.kalman.q, Greater(0.0));
  r.Read("r", &c.kalman.r, Greater(0.0));
  r.Read("p0", &c.kalman.p0, Greater(0.0));
  r.Read("reference_period_s", &c.kalman.reference_period_s, Greater(0.0));
  r.Read("delta_m", &c.delta_m, Greater(0.0));
  std::string motion = MotionName(c.motion);
  r.Read("motion", &motion);
  r.Expect(motion == "path_length" || motion == "displacement", "motion", "path_length or displacement");
  c.motion = motion == "path_length" ? InitiationMotion::kPathLength : InitiationMotion::kDisplacement;
  r.Read("motion_dead_band_m", &c.motion_dead_band_m, AtLeast(0.0));
  // The odometer never counts a step below the dead band, so with path_length it must be below δ.
  r.Expect(c.motion != InitiationMotion::kPathLength || c.motion_dead_band_m < c.delta_m, "motion_dead_band_m",
           "a number below delta_m (" + config::FormatNumber(c.delta_m) + ") with motion: path_length");
  r.Read("weak_detections_continue", &c.weak_detections_continue);
  r.Read("weak_only_static_s", &c.weak_only_static_s, AtLeast(0.0));
  r.Read("single_leg_min_confidence", &c.single_leg_min_confidence, InRange(0.0, 1.0));  // 0 = off
  r.Read("single_leg_path_m", &c.single_leg_path_m, Greater(0.0));
  r.Read("epsilon", &c.epsilon, Greater(0.0));
  r.Read("c_min", &c.c_min, AtLeast(0.0).Below(1.0));
  r.Read("confidence_alpha", &c.confidence_alpha, Greater(0.0).Below(1.0));
  r.Read("gate_m", &c.gate_m, Greater(0.0));
  r.Read("gate_speed_mps", &c.gate_speed_mps, AtLeast(0.0));
  r.Read("max_pair_distance_m", &c.max_pair_distance_m, Greater(0.0));
  r.Read("person_coast_s", &c.person_coast_s, AtLeast(0.0));
  r.Read("max_time_gap_s", &c.max_time_gap_s, Greater(0.0));
  r.Read("expected_min_pair_s", &c.expected_min_pair_s, AtLeast(0.0));
  config::MapReader g = r.Child("grid");
  g.Read("resolution_m", &c.grid.resolution_m, Greater(0.0));
  g.Read("decay_time_s", &c.grid.decay_time_s, Greater(0.0));
  g.Read("occupied_time_s", &c.grid.occupied_time_s, Greater(0.0));
  g.Read("radius_m", &c.grid.radius_m, Greater(0.0));
  g.Finish();
  r.Finish();
  return c;
}

YAML::Node ToYaml(const TrackerConfig& c) {
  using config::NumberNode;
  YAML::Node n;
  n["q"] = NumberNode(c.kalman.q);
  n["r"] = NumberNode(c.kalman.r);
  n["p0"] = NumberNode(c.kalman.p0);
  n["reference_period_s"] = NumberNode(c.kalman.reference_period_s);
  n["delta_m"] = NumberNode(c.delta_m);
  n["motion"] = MotionName(c.motion);
  n["motion_dead_band_m"] = NumberNode(c.motion_dead_band_m);
  n["weak_detections_continue"] = c.weak_detections_continue;
  n["weak_only_static_s"] = NumberNode(c.weak_only_static_s);
  n["single_leg_min_confidence"] = NumberNode(c.single_leg_min_confidence);
  n["single_leg_path_m"] = NumberNode(c.single_leg_path_m);
  n["epsilon"] = NumberNode(c.epsilon);
  n["c_min"] = NumberNode(c.c_min);
  n["confidence_alpha"] = NumberNode(c.confidence_alpha);
  n["gate_m"] = NumberNode(c.gate_m);
  n["gate_speed_mps"] = NumberNode(c.gate_speed_mps);
  n["max_pair_distance_m"] = NumberNode(c.max_pair_distance_m);
  n["person_coast_s"] = NumberNode(c.person_coast_s);
  n["max_time_gap_s"] = NumberNode(c.max_time_gap_s);
  n["expected_min_pair_s"] = NumberNode(c.expected_min_pair_s);
  YAML::Node g = n["grid"];
  g["resolution_m"] = NumberNode(c.grid.resolution_m);
  g["decay_time_s"] = NumberNode(c.grid.decay_time_s);
  g["occupied_time_s"] = NumberNode(c.grid.occupied_time_s);
  g["radius_m"] = NumberNode(c.grid.radius_m);
  return n;
}

}  // namespace mwf::tracking
