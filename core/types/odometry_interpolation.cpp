#include "core/types/odometry_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mwf {

Pose2 InterpolatePose(const Odometry& a, const Odometry& b, double t) {
  const double f = (t - a.stamp_s) / (b.stamp_s - a.stamp_s);
  const Pose2 d = Between(a.pose, b.pose);
  return a.pose * Pose2{f * d.x, f * d.y, f * d.theta};
}

Odometry InterpolateOdometry(const std::vector<Odometry>& odom, double t, double max_gap_s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Odometry out{t, Pose2{nan, nan, nan}, {}};
  const auto hi = std::lower_bound(odom.begin(), odom.end(), t, [](const Odometry& o, double s) { return o.stamp_s < s; });
  if (hi == odom.end()) return out;
  if (hi->stamp_s == t || hi == odom.begin()) {
    if (std::abs(hi->stamp_s - t) < 0.05) out.pose = hi->pose;
    return out;
  }
  const Odometry& a = *(hi - 1);
  const Odometry& b = *hi;
  if (b.stamp_s - a.stamp_s > max_gap_s) return out;  // a gap in odometry: missing
  out.pose = InterpolatePose(a, b, t);
  return out;
}

}  // namespace mwf
