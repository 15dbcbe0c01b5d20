#include "sim/sensors/laser_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mwf::sim {

LaserModel::LaserModel(const LaserConfig& config, Rng rng)
    : config_(config), rng_(rng), fan_(config.angle_min_rad(), config.angle_increment_rad(), config.beam_count()) {}

LaserScan LaserModel::EmptyScan(double stamp_s) const {
  LaserScan s;
  s.stamp_s = stamp_s;
  s.frame_id = config_.frame_id;
  s.angle_increment = config_.angle_increment_rad();
  s.angle_min = config_.angle_min_rad();
  s.angle_max = s.angle_min + (config_.beam_count() - 1) * s.angle_increment;
  s.time_increment_s = 0.0;
  s.scan_time_s = 1.0 / config_.rate_hz;
  s.range_min = config_.range_min_m;
  s.range_max = config_.range_max_m;
  return s;
}

float LaserModel::Measure(double true_m) {
  const double bound = true_m <= config_.noise_near_limit_m ? config_.noise_near_bound_m : config_.noise_far_bound_m;
  double r = true_m;
  switch (config_.noise) {
    case RangeNoise::kGaussian3Sigma:
      r += std::clamp(rng_.Normal(0.0, bound / 3.0), -bound, bound);
      break;
    case RangeNoise::kUniform:
      r += rng_.Uniform(-bound, bound);
      break;
    case RangeNoise::kNone:
      break;
  }
  if (config_.quantum_m > 0.0) r = std::round(r / config_.quantum_m) * config_.quantum_m;
  if (r > config_.range_max_m) return std::numeric_limits<float>::infinity();
  if (r < config_.range_min_m) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(r);
}

void LaserModel::ApplyEdgeEffects(std::vector<BeamLabel>* labels) {
  const bool grazing = config_.grazing_dropout_max > 0.0 && config_.grazing_dropout_start_deg < 90.0;
  const bool mixed = config_.mixed_pixel_probability > 0.0;
  if (!grazing && !mixed) return;
  const std::size_t n = true_ranges_.size();
  true_labels_ = *labels;
  const std::vector<double>& r = true_ranges_;
  const double inc = std::abs(config_.angle_increment_rad());
  const double start = config_.grazing_dropout_start_deg * M_PI / 180.0;
  const double jump = config_.mixed_pixel_min_jump_m;
  const auto hit = [&](std::size_t k) { return true_labels_[k].kind != HitKind::kNothing; };
  // Neighbour k of beam i lies on the same surface: same label, and a range step below the jump
  // plus 10 % of the range (a wall seen at 88° from 10 m steps 1.2 m per 0.25° beam).
  const auto same = [&](std::size_t i, std::size_t k) {
    return hit(k) && true_labels_[k] == true_labels_[i] && std::abs(r[k] - r[i]) < jump + 0.1 * r[i];
  };
  std::vector<double> out = r;
  for (std::size_t i = 0; i < n; ++i) {
    if (!hit(i)) continue;
    const bool has_prev = i > 0 && same(i, i - 1), has_next = i + 1 < n && same(i, i + 1);
    if (grazing && (has_prev || has_next)) {
      const double span = (has_next ? r[i + 1] : r[i]) - (has_prev ? r[i - 1] : r[i]);
      const double dr_dphi = span / (inc * ((has_prev ? 1.0 : 0.0) + (has_next ? 1.0 : 0.0)));
      const double theta = std::atan2(std::abs(dr_dphi), r[i]);
      if (theta > start) {
        const double p = config_.grazing_dropout_max * (theta - start) / (0.5 * M_PI - start);
        if (rng_.Uniform() < p) {
          (*labels)[i] = BeamLabel{};
          continue;
        }
      }
    }
    if (!mixed) continue;
    // The nearer side of an edge to a farther surface.
    for (const std::size_t k : {i - 1, i + 1}) {
      if (k >= n || !hit(k) || r[k] - r[i] <= jump) continue;  // (i - 1 wraps for i = 0)
      if (rng_.Uniform() < config_.mixed_pixel_probability) {
        const double u = rng_.Uniform();
        out[i] = r[i] + u * (r[k] - r[i]);
        if (u >= 0.5) (*labels)[i] = true_labels_[k];
      }
      break;
    }
  }
  true_ranges_ = std::move(out);
}

void LaserModel::Scan(const PhysicsWorld& world, const Pose2& laser_in_world, double stamp_s, LaserScan* scan,
                      std::vector<BeamLabel>* labels) {
  *scan = EmptyScan(stamp_s);
  world.CastScan(fan_, laser_in_world, config_.range_max_m, &true_ranges_, labels);
  ApplyEdgeEffects(labels);
  const std::size_t n = true_ranges_.size();
  scan->ranges.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if ((*labels)[i].kind == HitKind::kNothing) {
      scan->ranges[i] = std::numeric_limits<float>::infinity();
      continue;
    }
    const float r = Measure(true_ranges_[i]);
    scan->ranges[i] = r;
    if (!std::isfinite(r)) (*labels)[i] = BeamLabel{};
  }
}

LaserScan DecimateScan(const LaserScan& scan, int factor) {
  if (factor < 1) throw std::invalid_argument("DecimateScan: factor must be >= 1");
  LaserScan out = scan;
  out.ranges.clear();
  out.intensities.clear();
  for (std::size_t i = 0; i < scan.ranges.size(); i += static_cast<std::size_t>(factor)) {
    out.ranges.push_back(scan.ranges[i]);
    if (!scan.intensities.empty()) out.intensities.push_back(scan.intensities[i]);
  }
  out.angle_increment = scan.angle_increment * factor;
  out.angle_max = out.angle_min + static_cast<double>(out.ranges.size() - 1) * out.angle_increment;
  out.time_increment_s = scan.time_increment_s * factor;
  return out;
}

std::vector<BeamLabel> DecimateLabels(const std::vector<BeamLabel>& labels, int factor) {
  if (factor < 1) throw std::invalid_argument("DecimateLabels: factor must be >= 1");
  std::vector<BeamLabel> out;
  for (std::size_t i = 0; i < labels.size(); i += static_cast<std::size_t>(factor)) out.push_back(labels[i]);
  return out;
}

}  // namespace mwf::sim
