#include "core/pipeline/odometry_buffer.hpp"

#include <cmath>

#include "core/types/odometry_interpolation.hpp"

namespace mwf::pipeline {

bool OdometryBuffer::Add(const Odometry& o) {
  if (!std::isfinite(o.stamp_s) || !IsFinite(o.pose)) return false;
  if (!q_.empty() && o.stamp_s <= q_.back().stamp_s) return false;
  q_.push_back(o);
  while (q_.size() > 2 && q_.front().stamp_s < o.stamp_s - horizon_s_) q_.pop_front();
  return true;
}

std::optional<double> OdometryBuffer::LatestStamp() const {
  if (q_.empty()) return std::nullopt;
  return q_.back().stamp_s;
}

std::optional<Odometry> OdometryBuffer::At(double t) const {
  if (q_.empty() || !std::isfinite(t)) return std::nullopt;
  const Odometry& last = q_.back();
  if (t >= last.stamp_s) {
    const double dt = t - last.stamp_s;
    if (dt > max_extrapolation_s_) return std::nullopt;
    Odometry o = last;
    o.stamp_s = t;
    o.pose = last.pose * Pose2{last.twist.vx * dt, last.twist.vy * dt, last.twist.wz * dt};
    return o;
  }
  if (t < q_.front().stamp_s) return std::nullopt;
  // Find the pair (a, b) with a.stamp ≤ t < b.stamp.
  std::size_t hi = q_.size() - 1;
  while (hi > 0 && q_[hi - 1].stamp_s > t) --hi;
  const Odometry& a = q_[hi - 1];
  const Odometry& b = q_[hi];
  Odometry o = a;
  o.stamp_s = t;
  o.pose = InterpolatePose(a, b, t);
  o.twist = b.twist;
  return o;
}

}  // namespace mwf::pipeline
