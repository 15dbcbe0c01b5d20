// A Slam that forwards to a back end and times its AddScan calls with a wall clock supplied by the
// caller (bench only: core stays free of clocks). An update counts as processed when the back end
// says so (rbpf: its processed-scan counter rose, i.e. the filter ran; other back ends: every
// scan), so the mean processed update is the "mean filter update" measured in a whole run.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/slam/slam.hpp"

namespace mwf::slam::rbpf {
class RbpfSlam;
}  // namespace mwf::slam::rbpf

namespace mwf::run {

struct SlamTiming {
  std::size_t processed_updates = 0;
  double processed_total_s = 0.0;
  double processed_max_s = 0.0;
  std::size_t scans = 0;
  double total_s = 0.0;  // all AddScan calls
  double MeanProcessedMs() const { return processed_updates ? 1e3 * processed_total_s / static_cast<double>(processed_updates) : 0.0; }
};

class TimedSlam : public slam::Slam {
 public:
  TimedSlam(std::unique_ptr<slam::Slam> inner, std::function<double()> clock_s);
  void AddScan(const LaserScan& scan, const Odometry& odom_at_scan) override;
  void Finish() override { inner_->Finish(); }
  Pose2 CurrentPose() const override { return inner_->CurrentPose(); }
  std::vector<slam::StampedPose> Trajectory() const override { return inner_->Trajectory(); }
  OccupancyGrid Map() const override { return inner_->Map(); }
  slam::SlamStats Stats() const override { return inner_->Stats(); }
  std::string Name() const override { return inner_->Name(); }
  const SlamTiming& timing() const { return timing_; }
  const slam::Slam& inner() const { return *inner_; }

 private:
  std::size_t ProcessedCount() const;
  std::unique_ptr<slam::Slam> inner_;
  const slam::rbpf::RbpfSlam* rbpf_;  // inner_ when it is the rbpf back end, else null
  std::function<double()> clock_s_;
  SlamTiming timing_;
};

}  // namespace mwf::run
