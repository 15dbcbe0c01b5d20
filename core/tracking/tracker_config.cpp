// YAML loading and validation of TrackerConfig.
#include "core/tracking/tracker_config.hpp"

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
  Positive(r, "epsilon", c.epsilon);
  r.Optional("c_min", c.c_min);
  r.Expect(c.c_min >= 0.0 && c.c_min < 1.0, "c_min", "a number in [0, 1)");
  r.Optional("confidence_alpha", c.confidence_alpha);
  r.Expect(c.confidence_alpha > 0.0 && c.confidence_alpha < 1.0, "confidence_alpha", "a number in (0, 1)");
  Positive(r, "gate_m", c.gate_m);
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
