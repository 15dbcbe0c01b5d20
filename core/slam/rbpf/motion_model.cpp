#include "core/slam/rbpf/motion_model.hpp"

#include <cmath>

namespace mwf::slam::rbpf {

Pose2 SampleMotion(const Pose2& from, const Pose2& delta, const MotionNoise& n, Rng& rng, double extra_xy,
                   double extra_theta) {
  const double ax = std::abs(delta.x), ay = std::abs(delta.y), at = std::abs(delta.theta);
  const double sxy = 0.3 * n.srr;
  auto gauss = [&rng](double sigma) { return sigma > 0.0 ? rng.Normal(0.0, sigma) : 0.0; };
  const double sx = n.srr * ax + n.str * at + sxy * ay;
  const double sy = n.srr * ay + n.str * at + sxy * ax;
  const double st = n.stt * at + n.srt * std::hypot(delta.x, delta.y);
  Pose2 noisy;
  noisy.x = delta.x + gauss(std::hypot(sx, extra_xy));
  noisy.y = delta.y + gauss(std::hypot(sy, extra_xy));
  noisy.theta = WrapAngle(delta.theta + gauss(std::hypot(st, extra_theta)));
  return from * noisy;
}

}  // namespace mwf::slam::rbpf
