// Google Benchmark of the tracker (paper II-A): (1) the tracker update alone with 20 leg
// detections and 800 static points per scan; (2) the whole segment + features + forest + track
// step on a 1081-beam scan with 2 people and clutter (issue 3 target: ≤ 0.3 ms median).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "bench/perf/synthetic_scene.hpp"
#include "core/perception/leg_detector.hpp"
#include "core/perception/leg_training.hpp"
#include "core/tracking/detector_input.hpp"
#include "core/tracking/tracker.hpp"

namespace {

using mwf::tracking::Tracker;
using mwf::tracking::TrackerInput;

// Ten people walking on circles (20 legs) and 800 static points, periodic over 400 scans.
std::vector<TrackerInput> CirclingPeople() {
  std::vector<TrackerInput> seq(400);
  for (int k = 0; k < 400; ++k) {
    const double t = 0.025 * k;
    for (int p = 0; p < 10; ++p) {
      const double a = 2.0 * M_PI * t / 10.0 + p * 0.628;
      const Eigen::Vector2d c((3.0 + 0.3 * p) * std::cos(a), (3.0 + 0.3 * p) * std::sin(a));
      const Eigen::Vector2d side(std::cos(a), std::sin(a));
      seq[k].legs.push_back({c + 0.12 * side, 0.7});
      seq[k].legs.push_back({c - 0.12 * side, 0.7});
    }
    for (int i = 0; i < 800; ++i) {
      const double b = 2.0 * M_PI * i / 800.0;
      seq[k].static_points.emplace_back(8.0 * std::cos(b), 8.0 * std::sin(b));
    }
  }
  return seq;
}

void BM_TrackerUpdate20Legs(benchmark::State& state) {
  std::vector<TrackerInput> seq = CirclingPeople();
  Tracker tracker;
  long k = 0;
  for (auto _ : state) {
    TrackerInput& in = seq[static_cast<std::size_t>(k % 400)];
    in.stamp_s = 0.025 * static_cast<double>(k++);
    benchmark::DoNotOptimize(tracker.Update(in));
  }
  state.counters["people"] = static_cast<double>(tracker.People().size());
  state.counters["legs"] = static_cast<double>(tracker.Legs().size());
}
BENCHMARK(BM_TrackerUpdate20Legs)->Unit(benchmark::kMicrosecond);

// The shipped default forest when present, else one trained on synthetic scenes of this file.
mwf::perception::LegForest BenchForest(const mwf::perception::PerceptionConfig& cfg) {
  mwf::perception::LegForest forest;
  const std::string path = mwf::perception::DefaultModelPath();
  if (std::filesystem::exists(path)) {
    forest.Load(path);
    return forest;
  }
  std::vector<mwf::perception::FeatureVector> x;
  std::vector<bool> y;
  for (int k = 0; k < 400; k += 7) {
    std::vector<bool> labels;
    const mwf::LaserScan s = mwf::tracking_bench::CastScan(mwf::tracking_bench::SceneAt(k), 0.0, &labels);
    for (const auto& smp : mwf::perception::BeamLabelledSamples(s, labels, cfg)) {
      x.push_back(smp.features);
      y.push_back(smp.is_leg);
    }
  }
  forest.Train(x, y, mwf::perception::ForestTrainOptions{});
  return forest;
}

void BM_DetectAndTrack1081(benchmark::State& state) {
  const mwf::perception::PerceptionConfig cfg;
  const mwf::perception::LegDetector detector(cfg, BenchForest(cfg));
  std::vector<mwf::LaserScan> scans;
  for (int k = 0; k < 400; ++k) scans.push_back(mwf::tracking_bench::CastScan(mwf::tracking_bench::SceneAt(k), 0.0));
  Tracker tracker;
  long k = 0;
  for (auto _ : state) {
    mwf::LaserScan& s = scans[static_cast<std::size_t>(k % 400)];
    s.stamp_s = 0.025 * static_cast<double>(k++);
    benchmark::DoNotOptimize(mwf::tracking::TrackScan(detector, tracker, s));
  }
  state.counters["people"] = static_cast<double>(tracker.People().size());
  state.counters["legs"] = static_cast<double>(tracker.Legs().size());
}
BENCHMARK(BM_DetectAndTrack1081)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
