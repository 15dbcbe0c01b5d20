// The simulated 2D laser scanner: casts one ray per beam through the physics world, adds range
// noise, quantises and reports ROS-convention scans with a ground-truth label per beam.
//
// No-return convention (ROS REP 117): a beam that hits nothing within range_max, or whose measured
// range exceeds range_max, reports +Inf; a measured range below range_min reports -Inf. Either way
// its label is HitKind::kNothing (the label describes the point the scan reports).
// All beams of a scan are cast at the scan's stamp (time_increment_s = 0: no motion skew), by
// PhysicsWorld::CastScan (exact beam sweep; the same hits as Box2D ray casts).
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
  std::vector<double> true_ranges_;  // scratch
};

// Every `factor`-th beam of `scan` (and of `labels` when given), starting at beam 0: 1081 beams at
// 0.25° with factor 2 → 541 beams at 0.5° over the same field of view.
LaserScan DecimateScan(const LaserScan& scan, int factor);
std::vector<BeamLabel> DecimateLabels(const std::vector<BeamLabel>& labels, int factor);

}  // namespace mwf::sim
