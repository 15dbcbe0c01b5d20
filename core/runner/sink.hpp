// Consumers of a run (Runner::AddSink): run-folder recorders, metrics, images, a progress display;
// later ROS publishers and a video. Sinks observe; they never change the run.
#pragma once

#include "core/follow/follower.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/types/laser_scan.hpp"

namespace mwf::runner {

// One scan and what the pipeline made of it (result.used = false: skipped, see skip_reason).
struct ScanStep {
  const LaserScan& scan;
  const pipeline::ScanResult& result;
  const pipeline::Pipeline& pipeline;
};

// One step of the follower (at the odometry rate, closed loop only).
struct ControlStep {
  double stamp_s;
  const follow::FollowerOutput& output;
  const pipeline::ScanResult* last_scan;  // the last scan the pipeline used, or null
};

class Sink {
 public:
  virtual ~Sink() = default;
  virtual void OnScan(const ScanStep& /*step*/) {}
  virtual void OnControl(const ControlStep& /*step*/) {}
};

}  // namespace mwf::runner
