#include "sim/sensors/laser_config.hpp"

#include <cmath>

namespace mwf::sim {

int LaserConfig::beam_count() const { return static_cast<int>(std::lround(fov_deg / resolution_deg)) + 1; }
double LaserConfig::angle_increment_rad() const { return resolution_deg * M_PI / 180.0; }
double LaserConfig::angle_min_rad() const { return -0.5 * (beam_count() - 1) * angle_increment_rad(); }

std::string RangeNoiseName(RangeNoise noise) {
  switch (noise) {
    case RangeNoise::kUniform: return "uniform";
    case RangeNoise::kNone: return "none";
    default: return "gaussian3sigma";
  }
}

LaserConfig LoadLaserConfig(config::MapReader& r, LaserConfig c) {
  r.Read("frame_id", &c.frame_id);
  r.Expect(!c.frame_id.empty(), "frame_id", "a non-empty frame name");
  r.Read("fov_deg", &c.fov_deg, config::Greater(0.0).AtMost(360.0));
  r.Read("resolution_deg", &c.resolution_deg, config::Greater(0.0).AtMost(c.fov_deg));  // at most fov_deg
  const double steps = c.fov_deg / c.resolution_deg;
  r.Expect(steps <= kMaxLaserBeams - 1, "resolution_deg",
           "a spacing giving at most " + std::to_string(kMaxLaserBeams) + " beams over fov_deg");
  r.Expect(std::abs(steps - std::round(steps)) < 1e-6, "resolution_deg", "a spacing that divides fov_deg evenly");
  r.Read("rate_hz", &c.rate_hz, config::Greater(0.0));
  r.Read("range_min_m", &c.range_min_m, config::AtLeast(0.0));
  r.Read("range_max_m", &c.range_max_m);
  r.Expect(c.range_max_m > c.range_min_m, "range_max_m", "a range > range_min_m");
  std::string noise = RangeNoiseName(c.noise);
  r.Read("noise", &noise);
  if (noise == "gaussian3sigma") c.noise = RangeNoise::kGaussian3Sigma;
  else if (noise == "uniform") c.noise = RangeNoise::kUniform;
  else if (noise == "none") c.noise = RangeNoise::kNone;
  else r.Fail("noise", "expected 'gaussian3sigma', 'uniform' or 'none', got '" + noise + "'");
  r.Read("noise_near_bound_m", &c.noise_near_bound_m, config::AtLeast(0.0));
  r.Read("noise_far_bound_m", &c.noise_far_bound_m, config::AtLeast(0.0));
  r.Read("noise_near_limit_m", &c.noise_near_limit_m, config::AtLeast(0.0));
  r.Read("quantum_m", &c.quantum_m, config::AtLeast(0.0).Below(1.0));
  r.Read("grazing_dropout_start_deg", &c.grazing_dropout_start_deg, config::AtLeast(0.0).Below(90.0));
  r.Read("grazing_dropout_max", &c.grazing_dropout_max, config::InRange(0.0, 1.0));
  r.Read("mixed_pixel_probability", &c.mixed_pixel_probability, config::InRange(0.0, 1.0));
  r.Read("mixed_pixel_min_jump_m", &c.mixed_pixel_min_jump_m, config::Greater(0.0));
  if (r.Has("laser_in_base")) {
    auto m = r.Child("laser_in_base");
    m.Read("x", &c.laser_in_base.x);
    m.Read("y", &c.laser_in_base.y);
    m.Read("theta", &c.laser_in_base.theta);
    m.Finish();
  }
  r.Finish();
  return c;
}

}  // namespace mwf::sim
