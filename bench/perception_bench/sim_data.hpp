// Labelled leg-detector samples from the simulator (sim/): scans of the shipped scenarios with the
// simulator's per-beam labels (a cluster is a leg when most of its beams hit a leg).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/perception/leg_training.hpp"
#include "core/types/laser_scan.hpp"

namespace mwf::perception {

// A simulated scan and, per beam, whether it hit a person's leg.
struct SimLabelledScan {
  LaserScan scan;
  std::vector<bool> beam_is_leg;
};

// About `num_scans` scans from the shipped scenarios (worlds/scenarios/*people*.yaml), split evenly,
// one scan every `stride` scans (40 Hz), seeds derived from `seed`. Scenarios are rerun with the next
// seed when they end before their share is collected.
std::vector<std::vector<SimLabelledScan>> SimulateScenarios(int num_scans, std::uint64_t seed, int stride = 4);

struct SimSplit {
  std::vector<LabelledSample> train, test;
  std::vector<SimLabelledScan> test_scans;
};
// Train on the first 75% (in time) of each scenario's scans, hold out the last 25%.
SimSplit BuildSimSplit(int num_scans, std::uint64_t seed, const PerceptionConfig& config);

// The scenario files used (absolute paths).
std::vector<std::string> SimScenarioFiles();

}  // namespace mwf::perception
