// Odometry motion model of OpenSLAM GMapping (MotionModel::drawFromMotion), the proposal's prior
// in Grisetti, Stachniss, Burgard 2007 §III: the relative motion measured by odometry, expressed in
// the frame of the previous pose, is perturbed by zero-mean Gaussians whose standard deviations grow
// with the motion. The coefficients enter as in GMapping's code (see SampleMotion), whose use of
// srt/str is swapped with respect to the slam_gmapping documentation.
#pragma once

#include "core/types/pose2.hpp"
#include "core/types/rng.hpp"

namespace mwf::slam::rbpf {

struct MotionNoise {
  double srr = 0.1;  // translation std-dev per metre of translation
  double srt = 0.2;  // rotation std-dev (rad) per metre of translation
  double str = 0.1;  // translation std-dev (m) per radian of rotation
  double stt = 0.2;  // rotation std-dev per radian of rotation
  bool operator==(const MotionNoise&) const = default;
};

// Standard deviations of the motion noise in the frame of the previous pose (x, y in m, θ in rad),
// as SampleMotion uses them, extra noise included.
struct MotionStdDevs {
  double x = 0.0, y = 0.0, theta = 0.0;
};
MotionStdDevs MotionNoiseStdDevs(const Pose2& delta, const MotionNoise& noise, double extra_sigma_xy_m = 0.0,
                                 double extra_sigma_theta_rad = 0.0);

// Draws a pose from p(x_t | x_{t-1} = `from`, odometry motion `delta` in from's frame):
//   x' = dx + N(srr|dx| + str|dθ| + 0.3·srr|dy|),  y' = dy + N(srr|dy| + str|dθ| + 0.3·srr|dx|),
//   θ' = dθ + N(stt|dθ| + srt·|(dx,dy)|), then `from` ∘ (x', y', θ'). extra_sigma_xy_m and
// extra_sigma_theta_rad add independent noise (used for missing or jumping odometry).
Pose2 SampleMotion(const Pose2& from, const Pose2& delta, const MotionNoise& noise, Rng& rng,
                   double extra_sigma_xy_m = 0.0, double extra_sigma_theta_rad = 0.0);

// log p(x_t = `pose` | x_{t-1} = `from`, `delta`) up to a constant: −½ Σ (e_k / σ_k)² over the
// three components of the error e = (from⁻¹ ∘ pose) − delta (θ wrapped), with σ from
// MotionNoiseStdDevs floored at 1 mm / 1 mrad so that a motion of zero keeps a finite density.
double MotionLogDensity(const Pose2& from, const Pose2& delta, const Pose2& pose, const MotionNoise& noise,
                        double extra_sigma_xy_m = 0.0, double extra_sigma_theta_rad = 0.0);

}  // namespace mwf::slam::rbpf
