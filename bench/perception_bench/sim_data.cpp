// Simulated training scans for the leg forest from the shipped scenarios (sim/ engine, per-beam labels).
#include "bench/perception_bench/sim_data.hpp"

#include <algorithm>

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

std::vector<std::vector<SimLabelledScan>> SimulateScenarios(int num_scans, std::uint64_t seed, int stride) {
  const std::vector<std::string> files = SimScenarioFiles();
  std::vector<std::vector<SimLabelledScan>> runs(files.size());
  const auto share = static_cast<std::size_t>((num_scans + static_cast<int>(files.size()) - 1) / static_cast<int>(files.size()));
  for (std::size_t k = 0; k < files.size(); ++k) {
    const scenario::Scenario sc = scenario::LoadScenario(files[k]);
    const sim::SimConfig cfg = sim::SimConfigFor(sc);
    for (std::uint64_t rerun = 0; runs[k].size() < share && rerun < 20; ++rerun) {
      sim::Simulation simulation(sc, cfg, seed * 1000 + k * 50 + rerun);
      sim::ScriptedDriver driver(sc.robot.route, sc.robot.start, cfg.robot, cfg.driver);
      driver.Attach(&simulation);
      Collector collector(stride, share, &runs[k]);
      simulation.AddObserver(&driver);
      simulation.AddObserver(&collector);
      while (simulation.time_s() < sc.duration_s && !collector.Full()) simulation.Step();
    }
  }
  return runs;
}

SimSplit BuildSimSplit(int num_scans, std::uint64_t seed, const PerceptionConfig& config) {
  SimSplit split;
  for (auto& run : SimulateScenarios(num_scans, seed)) {
    const auto first_test = static_cast<std::size_t>(static_cast<double>(run.size()) * 0.75);
    for (std::size_t i = 0; i < run.size(); ++i) {
      auto& dst = i >= first_test ? split.test : split.train;
      for (auto& s : BeamLabelledSamples(run[i].scan, run[i].beam_is_leg, config)) dst.push_back(s);
      if (i >= first_test) split.test_scans.push_back(std::move(run[i]));
    }
  }
  return split;
}

}  // namespace mwf::perception
