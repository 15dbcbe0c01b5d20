// Labelled leg-detector samples from the simulator (sim/): scans of the shipped scenarios with the
// simulator's per-beam labels (a cluster is a leg when most of its beams hit a leg).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/perception/leg_training.hpp"
#include "core/types/laser_scan.hpp"
#include "sim/sensors/laser_config.hpp"

namespace mwf::perception {

// A simulated scan and, per beam, whether it hit a person's leg.
struct SimLabelledScan {
  LaserScan scan;
  std::vector<bool> beam_is_leg;
};

// A simulated scanner to collect scans with: the scenario's laser with this angular resolution and
// scan rate (the field of view stays 270°, so the resolution must divide it: 0.3515625° = 360°/1024
// gives leg_tracker's 768 beams).
struct SimLaser {
  double resolution_deg = 0.25;
  double rate_hz = 40.0;
};

// The scanners `mwf train-legs` simulates by default: the UTM-30LX (0.25°, 40 Hz), leg_tracker's
// 0.35° scanner (here 10 Hz, the nearest rate the 200 Hz physics step divides to its 7.5 Hz), a
// SICK-like 0.5° at 25 Hz and a 1° scanner at 10 Hz — the 0.25–1°/beam, 5–40 Hz range the default
// models must serve (models/README.md).
std::vector<SimLaser> DefaultSimLasers();

// The laser of the training scans: the scenario's, with the per-beam scatter of real scanners (half
// the UTM-30LX data sheet's accuracy bounds: σ 5 mm to 10 m) and the edge effects on (grazing
// dropouts up to 0.5 at 90°, mixed pixels at 0.1 of depth jumps); laser_config.hpp, laser_model.hpp.
sim::LaserConfig TrainingLaser(sim::LaserConfig scenario_laser);

// Share of the simulated people wearing a skirt or long coat (agents::PersonSpec::skirt_probability,
// one wide cluster instead of two legs) in the training scans; the scenarios themselves have none.
inline constexpr double kTrainingSkirtProbability = 0.15;
// Trousers in the training scans: leg radius up to this above the bare leg (agents::PersonSpec).
inline constexpr double kTrainingTrouserExtraMax_m = 0.03;

// About `num_scans` scans from the shipped scenarios (worlds/scenarios/*people*.yaml), split evenly
// over scenarios × `lasers` (empty = each scenario's own laser), about ten scans per simulated second
// (every `stride`-th scan at 40 Hz, proportionally fewer at lower rates), seeds derived from `seed`.
// Every person wears trousers or, with kTrainingSkirtProbability, a skirt. Scenarios are rerun with the next seed
// when they end before their share is collected. One run per
// scenario and laser, in that order (scenario-major).
std::vector<std::vector<SimLabelledScan>> SimulateScenarios(int num_scans, std::uint64_t seed, int stride = 4,
                                                            const std::vector<SimLaser>& lasers = {});

struct SimSplit {
  std::vector<LabelledSample> train, test;
  std::vector<SimLabelledScan> test_scans;
  // The held-out samples again, per simulated angular resolution (deg/beam, ascending).
  std::vector<std::pair<double, std::vector<LabelledSample>>> test_by_resolution;
};
// Train on the first 75% (in time) of each run's scans (scenario × laser), hold out the last 25%.
SimSplit BuildSimSplit(int num_scans, std::uint64_t seed, const PerceptionConfig& config,
                       const std::vector<SimLaser>& lasers = DefaultSimLasers());

// The scenario files used (absolute paths).
std::vector<std::string> SimScenarioFiles();

}  // namespace mwf::perception
