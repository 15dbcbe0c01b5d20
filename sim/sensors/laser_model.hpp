// The simulated 2D laser scanner: casts one ray per beam through the physics world, adds range
// noise, quantises and reports ROS-convention scans with a ground-truth label per beam.
//
// No-return convention (ROS REP 117): a beam that hits nothing within range_max, or whose measured
// range exceeds range_max, reports +Inf; a measured range below range_min reports -Inf. Either way
// its label is HitKind::kNothing (the label describes the point the scan reports).
// All beams of a scan are cast at the scan's stamp (time_increment_s = 0: no motion skew), by
// PhysicsWorld::CastScan (exact beam sweep; the same hits as Box2D ray casts).
//
// Edge effects (LaserConfig; each drawn from the laser's stream, so deterministic per seed), applied
// to the true ranges before the range noise:
// - Grazing incidence: a beam meeting its surface at incidence θ (from the surface normal, estimated
//   from the true ranges of the neighbouring beams on the same surface (same label, step below
//   mixed_pixel_min_jump_m + 10 % of the range): tan θ = |dr/dφ| / r) returns
//   nothing with probability grazing_dropout_max · (θ − start) / (90° − start) for θ > start.
//   Hokuyo scanners lose returns at high incidence and on dark surfaces (Kneip et al. 2009,
//   "Characterization of the compact Hokuyo URG-04LX 2D laser range scanner", ICRA); the real leg
//   scans of leg_tracker (../shared/data) show no-returns beside most legs.
// - Mixed pixels: where the true ranges of neighbouring beams jump by more than
//   mixed_pixel_min_jump_m, the beam on the near side of the edge, whose footprint also covers the
//   far surface, reports with mixed_pixel_probability a range uniformly between the two (a veiling
//   point; Tang et al. 2007 for phase-shift scanners, and the "mixed pixels" that dominate the
//   error of the Hokuyo UST-20LX, Cooper et al. 2018, Photonics 5(2):12). Such a point keeps the
//   label of the nearer surface when it lies in the nearer half of the gap, else the farther one's.
#pragma once

#include <vector>

#include "core/types/laser_scan.hpp"
#include "core/types/rng.hpp"
#include "sim/physics/physics_world.hpp"
#include "sim/sensors/laser_config.hpp"

namespace mwf::sim {

class LaserModel {
 public:
  // `rng` draws the range noise (one stream per laser).
  LaserModel(const LaserConfig& config, Rng rng);

  // A scan with every header field set and no ranges yet.
  LaserScan EmptyScan(double stamp_s) const;
  // Fills `scan` (header and ranges) and `labels` (one per beam) as seen from the laser frame at
  // `laser_in_world` at time stamp_s.
  void Scan(const PhysicsWorld& world, const Pose2& laser_in_world, double stamp_s, LaserScan* scan,
            std::vector<BeamLabel>* labels);
  // The measured range for true range true_m (noise, quantisation, limits applied).
  float Measure(double true_m);
  const LaserConfig& config() const { return config_; }

 private:
  LaserConfig config_;
  Rng rng_;
  BeamFan fan_;
  // Applies the edge effects to true_ranges_ and `labels` (kNothing = no return).
  void ApplyEdgeEffects(std::vector<BeamLabel>* labels);
  std::vector<double> true_ranges_;  // scratch
  std::vector<BeamLabel> true_labels_;  // scratch
};

// Every `factor`-th beam of `scan` (and of `labels` when given), starting at beam 0: 1081 beams at
// 0.25° with factor 2 → 541 beams at 0.5° over the same field of view.
LaserScan DecimateScan(const LaserScan& scan, int factor);
std::vector<BeamLabel> DecimateLabels(const std::vector<BeamLabel>& labels, int factor);

}  // namespace mwf::sim
