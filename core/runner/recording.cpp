#include "core/runner/recording.hpp"

#include <cmath>

#include "core/slam/graph/laser_odometry.hpp"
#include "core/types/rng.hpp"

namespace mwf::runner {

void MakeStationary(Recording& in) {
  in.odom_at_scan.clear();
  for (const LaserScan& s : in.scans) in.odom_at_scan.push_back(Odometry{s.stamp_s, Pose2{}, {}});
}

void UseLaserOdometry(Recording& in) {
  slam::graph::GraphSlamConfig gc;
  gc.laser_in_base = in.info.laser_in_base;
  const std::vector<Pose2> poses = slam::graph::LaserOdometry(in.scans, gc);
  in.odom_at_scan.clear();
  for (std::size_t i = 0; i < in.scans.size(); ++i) in.odom_at_scan.push_back(Odometry{in.scans[i].stamp_s, poses[i], {}});
}

void AddOdometryNoise(Recording& in, std::uint64_t seed, double k_t, double k_r) {
  Rng rng(seed, "odometry_noise");
  Pose2 prev_in, noisy;
  bool first = true;
  for (Odometry& o : in.odom_at_scan) {
    if (!std::isfinite(o.pose.x)) continue;
    if (first) {
      prev_in = noisy = o.pose;
      first = false;
      continue;
    }
    Pose2 d = Between(prev_in, o.pose);
    const double len = std::hypot(d.x, d.y);
    d.x += rng.Normal(0.0, k_t * len);
    d.y += rng.Normal(0.0, k_t * len);
    d.theta += rng.Normal(0.0, k_r * std::abs(d.theta) + 0.02 * len);
    prev_in = o.pose;
    noisy = noisy * d;
    o.pose = noisy;
  }
}

void RecordingSource::Run(EventHandler& handler) {
  const bool stated = rec_.odom_at_scan.size() == rec_.scans.size();
  for (std::size_t i = 0; i < rec_.scans.size(); ++i) handler.OnScan(rec_.scans[i], stated ? &rec_.odom_at_scan[i] : nullptr);
}

}  // namespace mwf::runner
