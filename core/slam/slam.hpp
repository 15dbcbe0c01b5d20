// The interface every grid-SLAM back end implements (paper II-B: GMapping-class "rbpf" and
// Cartographer-class "graph"). Pure computation: scans and odometry come in as values.
#pragma once

#include <string>
#include <vector>

#include "core/types/laser_scan.hpp"
#include "core/types/motion.hpp"
#include "core/types/occupancy_grid.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam {

struct StampedPose {
  double stamp_s = 0.0;
  Pose2 pose;  // base pose in the map frame
};

// Counters a back end reports for metrics.json (names are back-end specific).
struct SlamStats {
  std::vector<std::pair<std::string, double>> values;
};

class Slam {
 public:
  virtual ~Slam() = default;
  // Adds one scan (in the laser frame, whose pose on the base the back end was configured with) and
  // the odometry pose of the base at the scan's stamp. Scans must come in stamp order; a scan that
  // cannot be used (inconsistent header, time going backwards) is skipped and counted.
  virtual void AddScan(const LaserScan& scan, const Odometry& odom_at_scan) = 0;
  // Runs any final optimisation; later calls to Map()/Trajectory() reflect it.
  virtual void Finish() {}
  // Current best estimate of the base pose in the map frame.
  virtual Pose2 CurrentPose() const = 0;
  // Best estimate of the base pose at every processed scan.
  virtual std::vector<StampedPose> Trajectory() const = 0;
  // The current best map.
  virtual OccupancyGrid Map() const = 0;
  virtual SlamStats Stats() const { return {}; }
  virtual std::string Name() const = 0;
};

}  // namespace mwf::slam
