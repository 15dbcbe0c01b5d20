#include "sim/sensors/wheel_odometry.hpp"

#include <cmath>
#include <utility>

namespace mwf::sim {

OdometryConfig LoadOdometryConfig(config::MapReader& r, OdometryConfig c) {
  r.Read("rate_hz", &c.rate_hz, config::Greater(0.0));
  r.Read("trans_scale_mean", &c.trans_scale_mean, config::Greater(-0.5).Below(0.5));
  r.Read("rot_scale_mean", &c.rot_scale_mean, config::Greater(-0.5).Below(0.5));
  r.Read("drift_mean_rad_per_m", &c.drift_mean_rad_per_m);
  for (auto [key, value] : {std::pair{"trans_scale_sigma", &c.trans_scale_sigma},
                            {"trans_noise_m_per_sqrt_m", &c.trans_noise_m_per_sqrt_m},
                            {"rot_scale_sigma", &c.rot_scale_sigma},
                            {"rot_noise_rad_per_sqrt_rad", &c.rot_noise_rad_per_sqrt_rad},
                            {"drift_sigma_rad_per_m", &c.drift_sigma_rad_per_m},
                            {"drift_noise_rad_per_sqrt_m", &c.drift_noise_rad_per_sqrt_m}})
    r.Read(key, value, config::AtLeast(0.0));
  r.Finish();
  return c;
}

WheelOdometry::WheelOdometry(const OdometryConfig& config, Rng rng, const Pose2& true_start)
    : config_(config), rng_(rng), prev_true_(true_start) {
  trans_scale_ = rng_.Normal(config_.trans_scale_mean, config_.trans_scale_sigma);
  rot_scale_ = rng_.Normal(config_.rot_scale_mean, config_.rot_scale_sigma);
  drift_rad_per_m_ = rng_.Normal(config_.drift_mean_rad_per_m, config_.drift_sigma_rad_per_m);
}

Odometry WheelOdometry::Update(const Pose2& true_pose, double stamp_s) {
  const Pose2 d = Between(prev_true_, true_pose);  // true increment in the previous base frame
  prev_true_ = true_pose;
  const double dist = std::hypot(d.x, d.y);
  // Measured increment: scale errors, then random walks with variance ∝ distance / angle.
  const double sx = std::sqrt(std::abs(d.x)), sy = std::sqrt(std::abs(d.y));
  const double mx = d.x * (1.0 + trans_scale_) + rng_.Normal(0.0, config_.trans_noise_m_per_sqrt_m * sx);
  const double my = d.y * (1.0 + trans_scale_) + rng_.Normal(0.0, config_.trans_noise_m_per_sqrt_m * sy);
  const double mth = d.theta * (1.0 + rot_scale_) +
                     rng_.Normal(0.0, config_.rot_noise_rad_per_sqrt_rad * std::sqrt(std::abs(d.theta))) +
                     drift_rad_per_m_ * dist + rng_.Normal(0.0, config_.drift_noise_rad_per_sqrt_m * std::sqrt(dist));
  Odometry out;
  out.stamp_s = stamp_s;
  out.pose = started_ ? last_.pose * Pose2{mx, my, mth} : Pose2{};
  const double dt = stamp_s - last_.stamp_s;
  if (started_ && dt > 0.0) out.twist = {mx / dt, my / dt, mth / dt};
  started_ = true;
  last_ = out;
  return out;
}

}  // namespace mwf::sim
