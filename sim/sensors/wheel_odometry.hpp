// Simulated wheel odometry: integrates the robot's true motion with the error model of wheel
// encoders — a systematic scale error and heading drift drawn once per run (wheel radius and
// track-width miscalibration) plus random walks whose variance grows with the distance and angle
// travelled (slip) — in the spirit of the odometry motion model of Thrun, Burgard & Fox,
// "Probabilistic Robotics", ch. 5.4. The odometry frame starts at the robot's start pose (identity).
#pragma once

#include "core/config/yaml_reader.hpp"
#include "core/types/motion.hpp"
#include "core/types/rng.hpp"

namespace mwf::sim {

struct OdometryConfig {
  double rate_hz = 50.0;
  // Distance scale error (fraction of the distance travelled): mean and per-run std.
  double trans_scale_mean = 0.0;
  double trans_scale_sigma = 0.01;
  // Random walk of the distance (and, for a holonomic base, the sideways) error: std after 1 m, m/√m.
  double trans_noise_m_per_sqrt_m = 0.01;
  // Yaw scale error (fraction of the angle turned): mean and per-run std.
  double rot_scale_mean = 0.0;
  double rot_scale_sigma = 0.01;
  // Random walk of the yaw error per angle turned: std after 1 rad, rad/√rad.
  double rot_noise_rad_per_sqrt_rad = 0.01;
  // Systematic heading drift per metre travelled: mean and per-run std, rad/m.
  double drift_mean_rad_per_m = 0.0;
  double drift_sigma_rad_per_m = 0.003;
  // Random walk of the heading per distance travelled: std after 1 m, rad/√m.
  double drift_noise_rad_per_sqrt_m = 0.003;
};

// Reads overrides of every field above (rate_hz > 0, sigmas and noises >= 0); rejects unknown keys.
OdometryConfig LoadOdometryConfig(config::MapReader& reader, OdometryConfig base = {});

class WheelOdometry {
 public:
  // `rng` draws the per-run errors at construction and the random walks after; `true_start` is the
  // robot's true pose when odometry starts (it reads identity there).
  WheelOdometry(const OdometryConfig& config, Rng rng, const Pose2& true_start);

  // Integrates the motion from the previous true pose to `true_pose` (world frame) and returns
  // the odometry at stamp_s; its twist is the measured increment divided by the time since the
  // previous update (zero on the first).
  Odometry Update(const Pose2& true_pose, double stamp_s);

  const Odometry& last() const { return last_; }
  double trans_scale() const { return trans_scale_; }
  double rot_scale() const { return rot_scale_; }
  double drift_rad_per_m() const { return drift_rad_per_m_; }

 private:
  OdometryConfig config_;
  Rng rng_;
  double trans_scale_, rot_scale_, drift_rad_per_m_;
  Pose2 prev_true_;
  Odometry last_;
  bool started_ = false;
};

}  // namespace mwf::sim
