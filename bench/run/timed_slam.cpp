#include "bench/run/timed_slam.hpp"

#include <algorithm>

#include "core/slam/rbpf/rbpf_slam.hpp"

namespace mwf::run {

TimedSlam::TimedSlam(std::unique_ptr<slam::Slam> inner, std::function<double()> clock_s)
    : inner_(std::move(inner)),
      rbpf_(dynamic_cast<const slam::rbpf::RbpfSlam*>(inner_.get())),
      clock_s_(std::move(clock_s)) {}

std::size_t TimedSlam::ProcessedCount() const {
  return rbpf_ ? static_cast<std::size_t>(rbpf_->counters().processed) : timing_.scans;
}

void TimedSlam::AddScan(const LaserScan& scan, const Odometry& odom_at_scan) {
  const std::size_t before = ProcessedCount();
  const double t0 = clock_s_();
  inner_->AddScan(scan, odom_at_scan);
  const double dt = clock_s_() - t0;
  ++timing_.scans;
  timing_.total_s += dt;
  if (ProcessedCount() > before) {
    ++timing_.processed_updates;
    timing_.processed_total_s += dt;
    timing_.processed_max_s = std::max(timing_.processed_max_s, dt);
  }
}

}  // namespace mwf::run
