#include "sim/physics/beam_sweep.hpp"

#include <algorithm>
#include <cmath>

namespace mwf::sim {
namespace {

constexpr double kAngleSlack = 1e-9;  // beams this close outside a shape's extent are still tried

// Calls fn(k) for every beam k whose angle lies in [lo, hi] (rad, hi - lo < 2π, any branch).
template <class Fn>
void ForBeamsIn(const BeamFan& fan, double lo, double hi, Fn&& fn) {
  const double inc = fan.increment();
  const double span_end = fan.angle_min() + (fan.count() - 1) * inc;
  for (double shift : {-2.0 * M_PI, 0.0, 2.0 * M_PI}) {
    const double a = lo + shift - kAngleSlack, b = hi + shift + kAngleSlack;
    if (b < fan.angle_min() || a > span_end) continue;
    const int k0 = std::max(0, static_cast<int>(std::ceil((a - fan.angle_min()) / inc)));
    const int k1 = std::min(fan.count() - 1, static_cast<int>(std::floor((b - fan.angle_min()) / inc)));
    for (int k = k0; k <= k1; ++k) fn(k);
  }
}

}  // namespace

BeamFan::BeamFan(double angle_min_rad, double increment_rad, int count)
    : angle_min_(angle_min_rad), increment_(increment_rad), count_(count) {
  cos_.resize(static_cast<std::size_t>(count));
  sin_.resize(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double a = angle_min_rad + k * increment_rad;
    cos_[static_cast<std::size_t>(k)] = std::cos(a);
    sin_[static_cast<std::size_t>(k)] = std::sin(a);
  }
}

void SweepSegments(const BeamFan& fan, const Pose2& sensor, double max_range_m,
                   const std::vector<SweepSegment>& segments, double* ranges, std::uintptr_t* tags) {
  const Pose2 to_sensor = sensor.Inverse();
  for (const auto& seg : segments) {
    const Eigen::Vector2d p = to_sensor.Transform(seg.a);
    const Eigen::Vector2d q = to_sensor.Transform(seg.b);
    const Eigen::Vector2d e = q - p;
    const double len2 = e.squaredNorm();
    if (len2 <= 0.0) continue;
    // Skip segments wholly out of range (distance from the sensor to the segment).
    const double s = std::clamp(-p.dot(e) / len2, 0.0, 1.0);
    if ((p + s * e).norm() > max_range_m) continue;
    const double cross_pe = p.x() * e.y() - p.y() * e.x();  // sensor on the segment's line: no hit
    if (cross_pe == 0.0) continue;
    const double ap = std::atan2(p.y(), p.x());
    const double sweep = WrapAngle(std::atan2(q.y(), q.x()) - ap);
    const double lo = sweep >= 0.0 ? ap : ap + sweep;
    ForBeamsIn(fan, lo, lo + std::abs(sweep), [&](int k) {
      // Ray t·d meets the segment's line where cross(t·d − p, e) = 0.
      const double denom = fan.cos(k) * e.y() - fan.sin(k) * e.x();
      if (denom == 0.0) return;
      const double t = cross_pe / denom;
      if (t > 0.0 && t < ranges[k]) {
        ranges[k] = t;
        tags[k] = seg.tag;
      }
    });
  }
}

void SweepCircles(const BeamFan& fan, const Pose2& sensor, double max_range_m,
                  const std::vector<SweepCircle>& circles, double* ranges, std::uintptr_t* tags) {
  const Pose2 to_sensor = sensor.Inverse();
  for (const auto& circle : circles) {
    const Eigen::Vector2d c = to_sensor.Transform(circle.center);
    const double d2 = c.squaredNorm(), r = circle.radius_m;
    const double d = std::sqrt(d2);
    if (d <= r || d - r > max_range_m) continue;
    const double half = std::asin(r / d);
    const double ac = std::atan2(c.y(), c.x());
    ForBeamsIn(fan, ac - half, ac + half, [&](int k) {
      const double along = fan.cos(k) * c.x() + fan.sin(k) * c.y();
      const double disc = r * r - (d2 - along * along);
      if (along <= 0.0 || disc < 0.0) return;
      const double t = along - std::sqrt(disc);
      if (t > 0.0 && t < ranges[k]) {
        ranges[k] = t;
        tags[k] = circle.tag;
      }
    });
  }
}

}  // namespace mwf::sim
