// A source of time-ordered scans and odometry for the Runner (runner.hpp): the simulator in closed
// loop (sim/engine/sim_source.hpp), a recording (recording_source.hpp: a ROS bag or a CARMEN log,
// hw/recordings/), and — the same interface — a live scanner or a ROS topic. A source states what it
// knows about its sensor (SourceInfo) before it runs.
#pragma once

#include <string>

#include "core/types/laser_scan.hpp"
#include "core/types/motion.hpp"
#include "core/types/pose2.hpp"

namespace mwf::runner {

struct SourceInfo {
  std::string kind;  // "simulation", "rosbag", "carmen", ...
  std::string name;  // the scenario or file
  // The scanner's mounting pose on the base as the source states it (a CARMEN log's laser pose, a
  // bag's base -> laser transform, the simulated robot), identity when it states none.
  Pose2 laser_in_base;
  std::string laser_in_base_source;  // where laser_in_base came from, for the user
  double angle_increment_rad = 0.0;  // of the scans (chooses the leg model); 0 = not known
  std::string notes;                 // how the source read what it states (e.g. a PARAM's units), for the user
};

// Receives a source's events in time order.
class EventHandler {
 public:
  virtual ~EventHandler() = default;
  // An odometry message of the base (any rate).
  virtual void OnOdometry(const Odometry& odom) = 0;
  // A scan. `odom_at_scan` is the base's odometry at the scan's stamp when the source states it (a
  // CARMEN line's pose, odometry interpolated offline over a whole recording, laser odometry; a NaN
  // pose means missing); null lets the pipeline interpolate the odometry messages it was given.
  virtual void OnScan(const LaserScan& scan, const Odometry* odom_at_scan) = 0;
};

class Source {
 public:
  virtual ~Source() = default;
  virtual const SourceInfo& Info() const = 0;
  // Delivers every event to `handler`, in time order, until the source ends (the end of a
  // recording, the scenario's duration, a stop request).
  virtual void Run(EventHandler& handler) = 0;
  // True when Command reaches a robot (closed loop: the Runner's follower may drive it).
  virtual bool TakesCommands() const { return false; }
  // A velocity command to the robot's base, in its own frame; ignored by sources without a robot.
  virtual void Command(const Twist& /*cmd*/) {}
};

}  // namespace mwf::runner
