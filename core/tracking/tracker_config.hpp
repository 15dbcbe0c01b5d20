// Parameters of the leg/person tracker (paper Table II defaults; Leigh et al. 2015 for the rest).
#pragma once

#include "core/config/yaml_reader.hpp"
#include "core/tracking/kalman.hpp"
#include "core/tracking/local_grid.hpp"

namespace mwf::tracking {

struct TrackerConfig {
  KalmanConfig kalman;                  // q, r, p0 (Table II) and the rate q refers to (40 Hz)
  double delta_m = 0.5;                 // δ: distance both legs must move together to start a person
  double epsilon = 0.9;                 // ε: a leg track is deleted when P[0,0] exceeds this (m²)
  double c_min = 0.1;                   // c_min: minimum track confidence to start or keep a track
  double confidence_alpha = 0.95;       // c_k = α·c_{k-1} + (1-α)·d_c per reference period (Eq. 6);
                                        // over Δt the weight is α^(Δt / reference_period_s)
  double gate_m = 0.4;                  // association gate on the detection–prediction distance
  double max_pair_distance_m = 0.8;     // two leg tracks farther apart are never one person
  double person_coast_s = 0.8;          // a person with no leg track left is kept (predicted) this long
  double max_time_gap_s = 1.0;          // a larger gap between scans resets all tracks
  double expected_min_pair_s = 0.5;     // in the expected-person region (tracker.hpp), a standing
                                        // pair must have been a pair this long to start a person
  LocalGridConfig grid;                 // free-space grid of non-leg clusters
};

// Reads a tracker config mapping (keys as the field names; `q`, `r`, `p0`, `reference_period_s`
// and `grid: {resolution_m, decay_time_s, occupied_time_s, radius_m}`), keeping defaults for absent
// keys and rejecting unknown keys and out-of-range values with file:line and the key.
TrackerConfig LoadTrackerConfig(config::MapReader& reader);

}  // namespace mwf::tracking
