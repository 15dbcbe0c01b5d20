// Simulated training scans for the leg forest from the shipped scenarios (sim/ engine, per-beam labels).
#include "bench/train_legs/sim_data.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "sim/engine/scripted_driver.hpp"
#include "sim/engine/simulation.hpp"
#include "sim/scenario/scenario.hpp"

namespace mwf::perception {
namespace {

// Keeps every stride-th scan with its leg flags, up to `limit`.
class Collector : public sim::SimObserver {
 public:
  Collector(int stride, std::size_t limit, std::vector<SimLabelledScan>* out) : stride_(stride), limit_(limit), out_(out) {}
  void OnScan(const sim::ScanFrame& frame) override {
    if (count_++ % stride_ != 0 || out_->size() >= limit_) return;
    SimLabelledScan s;
    s.scan = frame.scan;
    s.beam_is_leg.reserve(frame.labels.size());
    for (const auto& l : frame.labels) s.beam_is_leg.push_back(l.kind == sim::HitKind::kPerson);
    out_->push_back(std::move(s));
  }
  bool Full() const { return out_->size() >= limit_; }

 private:
  int stride_;
  std::size_t limit_;
  std::vector<SimLabelledScan>* out_;
  long count_ = 0;
};

}  // namespace

std::vector<std::string> SimScenarioFiles() {
  const std::string dir = std::string(MWF_WORLDS_DIR) + "/scenarios/";
  return {dir + "corridor_1_person.yaml", dir + "corridor_2_people.yaml", dir + "meeting_room_1_person.yaml",
          dir + "meeting_room_2_people.yaml"};
}

sim::LaserConfig TrainingLaser(sim::LaserConfig l) {
  l.noise_near_bound_m = 0.5 * l.noise_near_bound_m;
  l.noise_far_bound_m = 0.5 * l.noise_far_bound_m;
  l.grazing_dropout_max = 0.5;
  l.mixed_pixel_probability = 0.1;
  return l;
}

std::vector<SimLaser> DefaultSimLasers() { return {{0.25, 40.0}, {0.3515625, 10.0}, {0.5, 25.0}, {1.0, 10.0}}; }

std::vector<std::vector<SimLabelledScan>> SimulateScenarios(int num_scans, std::uint64_t seed, int stride,
                                                            const std::vector<SimLaser>& lasers) {
  const std::vector<std::string> files = SimScenarioFiles();
  const std::size_t variants = std::max<std::size_t>(1, lasers.size());
  const std::size_t num_runs = files.size() * variants;
  std::vector<std::vector<SimLabelledScan>> runs(num_runs);
  const auto share = static_cast<std::size_t>((static_cast<std::size_t>(num_scans) + num_runs - 1) / num_runs);
  for (std::size_t k = 0; k < num_runs; ++k) {
    const std::size_t file = k / variants;
    scenario::Scenario sc = scenario::LoadScenario(files[file]);
    for (auto& person : sc.people) {
      person.skirt_probability = kTrainingSkirtProbability;
      person.trouser_extra_max_m = kTrainingTrouserExtraMax_m;
    }
    sim::SimConfig cfg = sim::SimConfigFor(sc);
    cfg.laser = TrainingLaser(cfg.laser);
    int run_stride = stride;
    if (!lasers.empty()) {
      const SimLaser& l = lasers[k % variants];
      run_stride = std::max(1, static_cast<int>(std::lround(stride * l.rate_hz / cfg.laser.rate_hz)));
      cfg.laser.resolution_deg = l.resolution_deg;
      cfg.laser.rate_hz = l.rate_hz;
    }
    // Seeds of the first laser variant are the single-laser seeds of earlier versions.
    const std::uint64_t run_seed = seed * 1000 + file * 50 + (k % variants) * 1000000;
    for (std::uint64_t rerun = 0; runs[k].size() < share && rerun < 20; ++rerun) {
      sim::Simulation simulation(sc, cfg, run_seed + rerun);
      sim::ScriptedDriver driver(sc.robot.route, sc.robot.start, cfg.robot, cfg.driver);
      driver.Attach(&simulation);
      Collector collector(run_stride, share, &runs[k]);
      simulation.AddObserver(&driver);
      simulation.AddObserver(&collector);
      while (simulation.time_s() < sc.duration_s && !collector.Full()) simulation.Step();
    }
  }
  return runs;
}

SimSplit BuildSimSplit(int num_scans, std::uint64_t seed, const PerceptionConfig& config,
                       const std::vector<SimLaser>& lasers) {
  SimSplit split;
  std::map<double, std::vector<LabelledSample>> by_resolution;
  for (auto& run : SimulateScenarios(num_scans, seed, 4, lasers)) {
    if (run.empty()) continue;
    const double deg = std::abs(run.front().scan.angle_increment) * 180.0 / M_PI;
    auto& per_resolution = by_resolution[std::round(deg * 1e4) / 1e4];
    const auto first_test = static_cast<std::size_t>(static_cast<double>(run.size()) * 0.75);
    for (std::size_t i = 0; i < run.size(); ++i) {
      auto& dst = i >= first_test ? split.test : split.train;
      for (auto& s : BeamLabelledSamples(run[i].scan, run[i].beam_is_leg, config)) {
        if (i >= first_test) per_resolution.push_back(s);
        dst.push_back(s);
      }
      if (i >= first_test) split.test_scans.push_back(std::move(run[i]));
    }
  }
  for (auto& [deg, samples] : by_resolution) split.test_by_resolution.emplace_back(deg, std::move(samples));
  return split;
}

}  // namespace mwf::perception
