// Parameters of the leg/person tracker (paper Table II defaults; Leigh et al. 2015 for the rest).
#pragma once

#include "core/config/yaml_reader.hpp"
#include "core/tracking/kalman.hpp"
#include "core/tracking/local_grid.hpp"

namespace mwf::tracking {

// How "both legs moved δ together" (paper II-A, criterion 1) is measured.
enum class InitiationMotion {
  // Each leg's distance travelled since the pair formed, by a dead-band odometer: a leg's track
  // counts its motion once it is motion_dead_band_m from where it last counted. This is the
  // rule of Leigh et al.'s leg_tracker (distance travelled together), made independent of the scan
  // rate: a followed person, who stays put in the laser frame while the legs swing, starts as
  // well as one who walks past, with or without odometry; jitter below the dead band never counts.
  kPathLength,
  // Straight-line displacement of each leg from where the pair formed (the paper's wording).
  kDisplacement,
};

struct TrackerConfig {
  KalmanConfig kalman;                  // q, r, p0 (Table II) and the rate q refers to (40 Hz)
  double delta_m = 0.5;                 // δ: distance both legs must move together to start a person
  InitiationMotion motion = InitiationMotion::kPathLength;  // how that distance is measured
  double motion_dead_band_m = 0.1;      // kPathLength: motion smaller than this is never counted
  // A classified cluster below γ continues the leg track it is associated with (its confidence
  // enters Eq. 6 as d_c) instead of counting as static, if that track has moved (its odometer
  // counted), belongs to a person, or had a detection ≥ γ within weak_only_static_s; it never
  // starts a track. Real classifiers flicker around γ on
  // a walking leg (leg_tracker tracks every cluster for this reason); a track on a static object
  // still dies on weak votes, and its points stay in the free-space grid.
  bool weak_detections_continue = true;
  double weak_only_static_s = 1.0;
  // A free leg track with no other free leg track within max_pair_distance_m, whose own path
  // reached single_leg_path_m and whose confidence is at least single_leg_min_confidence, starts a
  // person alone (confidence 0 = never): a person seen as one cluster (legs merged, or one behind
  // the other, as from straight ahead or behind) is then tracked too.
  double single_leg_min_confidence = 0.3;
  double single_leg_path_m = 0.5;
  double epsilon = 0.9;                 // ε: a leg track is deleted when P[0,0] exceeds this (m²)
  double c_min = 0.1;                   // c_min: minimum track confidence to start or keep a track
  double confidence_alpha = 0.95;       // c_k = α·c_{k-1} + (1-α)·d_c per reference period (Eq. 6);
                                        // over Δt the weight is α^(Δt / reference_period_s)
  // Association gate on the detection–prediction distance: gate_m + gate_speed_mps · Δt (m), the
  // measurement error plus how far a swinging leg gets off its constant-velocity prediction in one
  // scan period: 0.39 m at the paper's 40 Hz, 0.50 m at 10 Hz, 0.55 m at 7.5 Hz (core/tracking/README.md).
  double gate_m = 0.35;
  double gate_speed_mps = 1.5;
  double max_pair_distance_m = 0.8;     // two leg tracks farther apart are never one person
  double person_coast_s = 0.8;          // a person with no leg track left is kept (predicted) this long
  double max_time_gap_s = 1.0;          // a larger gap between scans resets all tracks
  double expected_min_pair_s = 0.5;     // in the expected-person region (tracker.hpp), a standing
                                        // pair must have been a pair this long to start a person
  LocalGridConfig grid;                 // free-space grid of non-leg clusters
  bool operator==(const TrackerConfig&) const = default;
};

// Reads a tracker config mapping (keys as the field names, `motion: path_length | displacement`; `q`, `r`, `p0`, `reference_period_s`
// and `grid: {resolution_m, decay_time_s, occupied_time_s, radius_m}`), keeping defaults for absent
// keys and rejecting unknown keys and out-of-range values with file:line and the key.
TrackerConfig LoadTrackerConfig(config::MapReader& reader);
// The mapping LoadTrackerConfig reads, every key written: LoadTrackerConfig(ToYaml(c)) == c.
YAML::Node ToYaml(const TrackerConfig& c);

}  // namespace mwf::tracking
