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
  r.Optional("frame_id", c.frame_id);
  r.Expect(!c.frame_id.empty(), "frame_id", "a non-empty frame name");
  r.Optional("fov_deg", c.fov_deg);
  r.Expect(c.fov_deg > 0.0 && c.fov_deg <= 360.0, "fov_deg", "a field of view in (0, 360] degrees");
  r.Optional("resolution_deg", c.resolution_deg);
  r.Expect(c.resolution_deg > 0.0 && c.resolution_deg <= c.fov_deg, "resolution_deg", "a beam spacing in (0, fov_deg]");
  const double steps = c.fov_deg / c.resolution_deg;
  r.Expect(steps <= kMaxLaserBeams - 1, "resolution_deg",
           "a spacing giving at most " + std::to_string(kMaxLaserBeams) + " beams over fov_deg");
  r.Expect(std::abs(steps - std::round(steps)) < 1e-6, "resolution_deg", "a spacing that divides fov_deg evenly");
  r.Optional("rate_hz", c.rate_hz);
  r.Expect(c.rate_hz > 0.0, "rate_hz", "a scan rate > 0");
  r.Optional("range_min_m", c.range_min_m);
  r.Expect(c.range_min_m >= 0.0, "range_min_m", "a range >= 0");
  r.Optional("range_max_m", c.range_max_m);
  r.Expect(c.range_max_m > c.range_min_m, "range_max_m", "a range > range_min_m");
  std::string noise = RangeNoiseName(c.noise);
  r.Optional("noise", noise);
  if (noise == "gaussian3sigma") c.noise = RangeNoise::kGaussian3Sigma;
  else if (noise == "uniform") c.noise = RangeNoise::kUniform;
  else if (noise == "none") c.noise = RangeNoise::kNone;
  else r.Fail("noise", "expected 'gaussian3sigma', 'uniform' or 'none', got '" + noise + "'");
  r.Optional("noise_near_bound_m", c.noise_near_bound_m);
  r.Expect(c.noise_near_bound_m >= 0.0, "noise_near_bound_m", "a bound >= 0");
  r.Optional("noise_far_bound_m", c.noise_far_bound_m);
  r.Expect(c.noise_far_bound_m >= 0.0, "noise_far_bound_m", "a bound >= 0");
  r.Optional("noise_near_limit_m", c.noise_near_limit_m);
  r.Expect(c.noise_near_limit_m >= 0.0, "noise_near_limit_m", "a range >= 0");
  r.Optional("quantum_m", c.quantum_m);
  r.Expect(c.quantum_m >= 0.0 && c.quantum_m < 1.0, "quantum_m", "a quantum in [0, 1) m");
  r.Optional("grazing_dropout_start_deg", c.grazing_dropout_start_deg);
  r.Expect(c.grazing_dropout_start_deg >= 0.0 && c.grazing_dropout_start_deg < 90.0, "grazing_dropout_start_deg",
           "an incidence angle in [0, 90) degrees");
  r.Optional("grazing_dropout_max", c.grazing_dropout_max);
  r.Expect(c.grazing_dropout_max >= 0.0 && c.grazing_dropout_max <= 1.0, "grazing_dropout_max", "a probability in [0, 1]");
  r.Optional("mixed_pixel_probability", c.mixed_pixel_probability);
  r.Expect(c.mixed_pixel_probability >= 0.0 && c.mixed_pixel_probability <= 1.0, "mixed_pixel_probability",
           "a probability in [0, 1]");
  r.Optional("mixed_pixel_min_jump_m", c.mixed_pixel_min_jump_m);
  r.Expect(c.mixed_pixel_min_jump_m > 0.0, "mixed_pixel_min_jump_m", "a range step > 0 m");
  if (r.Has("mount")) {
    auto m = r.Child("mount");
    m.Optional("x", c.mount.x);
    m.Optional("y", c.mount.y);
    m.Optional("theta", c.mount.theta);
    m.Finish();
  }
  r.Finish();
  return c;
}

}  // namespace mwf::sim
