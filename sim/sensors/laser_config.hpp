// Configuration of the simulated 2D laser scanner. Defaults: Hokuyo UTM-30LX (data sheet: 270°,
// 0.25° steps = 1081 beams, 25 ms scan = 40 Hz, 0.1–30 m, accuracy ±30 mm to 10 m, ±50 mm beyond;
// per-beam scatter and edge effects below),
// mounted on the front of the Dingo's top plate. Any field of view and resolution may be set.
#pragma once

#include <string>

#include "core/config/yaml_reader.hpp"
#include "core/types/pose2.hpp"

namespace mwf::sim {

enum class RangeNoise {
  kGaussian3Sigma,  // ±bound is 3σ of a normal, draws clamped to ±bound (default)
  kUniform,         // uniform in ±bound
  kNone,            // exact ranges (tests)
};

// Bound on the simulated scanner's beams per scan (a UTM-30LX has 1081; 0.01° over 360° is 36001).
constexpr int kMaxLaserBeams = 100000;

struct LaserConfig {
  std::string frame_id = "laser";
  double fov_deg = 270.0;            // centred on the sensor x axis
  double resolution_deg = 0.25;      // angle between beams; fov / resolution must be whole
  double rate_hz = 40.0;             // scans per second
  double range_min_m = 0.1;
  double range_max_m = 30.0;
  RangeNoise noise = RangeNoise::kGaussian3Sigma;
  // Per-beam scatter bounds: the data sheet's accuracy. That bounds the whole error, most of which
  // depends on the target (colour, material, incidence: Kneip et al. 2009 for the URG-04LX) and
  // stays put from scan to scan, so beam-to-beam scatter is smaller: walls in the real leg_tracker
  // scans (../shared/data) scatter 2–4 mm rms about a line (measured). `mwf train-legs` simulates
  // half these bounds (sim_data.hpp, TrainingLaser); the scenario runs keep the data sheet's.
  double noise_near_bound_m = 0.030;  // error bound for true ranges <= noise_near_limit_m
  double noise_far_bound_m = 0.050;   // error bound beyond
  double noise_near_limit_m = 10.0;
  double quantum_m = 0.001;           // reported ranges are multiples of this (0: no quantisation)
  // Edge effects (laser_model.hpp "Edge effects"; 0 turns each off). Off by default: with them the
  // RBPF no longer holds the featureless corridor (tests/scenario/closed_loop_test.cpp; sim/sensors/README.md);
  // `mwf train-legs` turns them on (sim_data.hpp, TrainingLaser).
  double grazing_dropout_start_deg = 70.0;  // incidence from which beams start to return nothing
  double grazing_dropout_max = 0.0;         // probability of no return at 90° incidence (linear from start)
  double mixed_pixel_probability = 0.0;     // chance that a beam at a depth jump reports a point between
  double mixed_pixel_min_jump_m = 0.15;     // range step between neighbouring beams that counts as a jump
  Pose2 laser_in_base{0.20, 0.0, 0.0};  // laser frame in the robot base frame

  // Number of beams: fov / resolution + 1 (1081 for the defaults).
  int beam_count() const;
  double angle_min_rad() const;
  double angle_increment_rad() const;
};

// Reads overrides (keys: frame_id, fov_deg, resolution_deg, rate_hz, range_min_m, range_max_m,
// noise: gaussian3sigma|uniform|none, noise_near_bound_m, noise_far_bound_m, noise_near_limit_m,
// quantum_m, grazing_dropout_start_deg, grazing_dropout_max, mixed_pixel_probability,
// mixed_pixel_min_jump_m, laser_in_base: {x, y, theta}) and validates them; rejects unknown keys.
LaserConfig LoadLaserConfig(config::MapReader& reader, LaserConfig base = {});
std::string RangeNoiseName(RangeNoise noise);

}  // namespace mwf::sim
