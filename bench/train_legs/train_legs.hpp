// `mwf train-legs`: trains the leg forest (Leigh et al. 2015) from real labelled bags and/or
// simulated scans with per-beam labels, and measures held-out precision/recall on each data source.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/perception/leg_forest.hpp"
#include "core/perception/leg_training.hpp"
#include "core/perception/perception_config.hpp"

namespace mwf::perception {

struct TrainLegsOptions {
  std::string real_dir;           // leg_tracker_training folder; "" = no real data
  int sim_scans = 0;              // simulated scans to generate; 0 = no simulated data
  // Simulated scanners as "RES@RATE" (deg/beam @ Hz, e.g. "0.5@25"), the scans split evenly over
  // them; empty = DefaultSimLasers() (sim_data.hpp: 0.25°, 0.35°, 0.5° and 1°/beam).
  std::vector<std::string> sim_lasers;
  std::vector<std::string> train_on;  // subset of {"real", "sim"}; empty = every source given
  int heldout_positive = 7;       // positive_K_extracted.bag kept out of training
  std::uint64_t seed = 1;
  // Fraction of training negatives kept (seeded draw), as leg_tracker's undersample_negative_factor.
  double negative_keep_fraction = 0.5;
  std::string out_model;          // "" = do not save
  std::string report_json;        // "" = no JSON report
  ForestTrainOptions forest;
  PerceptionConfig config;
};

// Held-out figures of the trained model on one data source.
struct HeldOutResult {
  std::string source;  // "real", "sim", or "sim@R" (the sim held-out clusters at R deg/beam only)
  long train_pos = 0, train_neg = 0, test_pos = 0, test_neg = 0;
  DetectionCounts counts;           // cluster-level, at γ
  long labels = 0, labels_found = 0; // real only: labelled legs of the held-out bag with a detection ≤ 0.1 m
};

struct TrainLegsReport {
  std::vector<HeldOutResult> results;
  std::string trained_on;
  double train_seconds = 0.0;
};

// Builds the data sets, trains, evaluates, saves model/report as asked. Throws on bad options or data.
TrainLegsReport RunTrainLegs(const TrainLegsOptions& options);
// The report (--report FILE) as JSON: options, then one object per held-out source; doubles with 6
// significant digits (bench/export/json_io.hpp).
nlohmann::ordered_json ReportJson(const TrainLegsReport& report, const TrainLegsOptions& options);

}  // namespace mwf::perception
