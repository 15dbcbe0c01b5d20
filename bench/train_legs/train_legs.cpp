// `mwf train-legs` (Leigh et al. 2015, leg_tracker's train_leg_detector): data sets, training, held-out
// precision/recall.
#include "bench/train_legs/train_legs.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "bench/export/json_io.hpp"
#include "bench/train_legs/real_data.hpp"
#include "core/types/rng.hpp"
#ifdef MWF_PERCEPTION_HAVE_SIM
#include "bench/train_legs/sim_data.hpp"
#endif

namespace mwf::perception {
namespace {

bool Wants(const TrainLegsOptions& o, const std::string& source) {
  return o.train_on.empty() || std::find(o.train_on.begin(), o.train_on.end(), source) != o.train_on.end();
}

#ifdef MWF_PERCEPTION_HAVE_SIM
std::vector<SimLaser> ParseSimLasers(const std::vector<std::string>& specs) {
  if (specs.empty()) return DefaultSimLasers();
  std::vector<SimLaser> out;
  for (const auto& spec : specs) {
    SimLaser l;
    char at = 0;
    std::istringstream in(spec);
    if (!(in >> l.resolution_deg >> at >> l.rate_hz) || at != '@' || !in.eof() || !(l.resolution_deg > 0.0) ||
        !(l.rate_hz > 0.0))
      throw std::invalid_argument("train-legs: --sim-lasers takes RES@RATE (deg/beam @ Hz), got '" + spec + "'");
    out.push_back(l);
  }
  return out;
}
#endif

std::string Trimmed(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void Count(const std::vector<LabelledSample>& s, long& pos, long& neg) {
  for (const auto& x : s) (x.is_leg ? pos : neg) += 1;
}

}  // namespace

TrainLegsReport RunTrainLegs(const TrainLegsOptions& o) {
  if (o.real_dir.empty() && o.sim_scans <= 0) throw std::invalid_argument("train-legs: give --real DIR and/or --sim N_SCANS");
  for (const auto& t : o.train_on) {
    if (t != "real" && t != "sim") throw std::invalid_argument("train-legs: --train-on takes 'real' or 'sim', got '" + t + "'");
    if (t == "real" && o.real_dir.empty()) throw std::invalid_argument("train-legs: --train-on real needs --real DIR");
    if (t == "sim" && o.sim_scans <= 0) throw std::invalid_argument("train-legs: --train-on sim needs --sim N_SCANS");
  }
  struct Source {
    std::string name;
    std::vector<LabelledSample> train, test;
    std::vector<LabelledScan> test_scans;
    bool evaluate_only = false;  // a subset of another source's held-out set
  };
  std::vector<Source> sources;
  if (!o.real_dir.empty()) {
    RealSplit split = BuildRealSplit(o.real_dir, o.config, o.heldout_positive);
    sources.push_back({"real", std::move(split.train), std::move(split.test), std::move(split.test_scans)});
    std::fprintf(stderr, "real: held out %s and the last 25%% of negative_2.bag\n", split.heldout_bag.c_str());
  }
  if (o.sim_scans > 0) {
#ifdef MWF_PERCEPTION_HAVE_SIM
    SimSplit split = BuildSimSplit(o.sim_scans, o.seed, o.config, ParseSimLasers(o.sim_lasers));
    sources.push_back({"sim", std::move(split.train), std::move(split.test), {}});
    if (split.test_by_resolution.size() > 1) {
      for (auto& [deg, test] : split.test_by_resolution)
        sources.push_back({"sim@" + Trimmed(deg), {}, std::move(test), {}, true});
    }
#else
    throw std::invalid_argument("train-legs: --sim needs the simulator (sim/), which this build lacks");
#endif
  }

  if (!(o.negative_keep_fraction > 0.0 && o.negative_keep_fraction <= 1.0))
    throw std::invalid_argument("train-legs: --neg-keep must be in (0, 1]");
  std::vector<FeatureVector> x;
  std::vector<bool> y;
  TrainLegsReport report;
  Rng rng(o.seed, "train_legs_undersample");
  for (auto& s : sources) {
    if (s.evaluate_only || !Wants(o, s.name)) continue;
    report.trained_on += (report.trained_on.empty() ? "" : "+") + s.name;
    for (const auto& smp : s.train) {
      if (!smp.is_leg && rng.Uniform() >= o.negative_keep_fraction) continue;
      x.push_back(smp.features);
      y.push_back(smp.is_leg);
    }
  }
  ForestTrainOptions fo = o.forest;
  fo.seed = o.seed;
  LegForest forest;
  const auto t0 = std::chrono::steady_clock::now();
  forest.Train(x, y, fo);
  report.train_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  for (const auto& s : sources) {
    HeldOutResult r;
    r.source = s.name;
    if (!s.evaluate_only && Wants(o, s.name)) Count(s.train, r.train_pos, r.train_neg);  // before undersampling
    Count(s.test, r.test_pos, r.test_neg);
    r.counts = Evaluate(forest, s.test, o.config.min_confidence);
    if (!s.test_scans.empty()) {
      const LabelRecall lr = MeasureLabelRecall(s.test_scans, o.config, forest);
      r.labels = lr.labels;
      r.labels_found = lr.found;
    }
    report.results.push_back(r);
  }
  if (!o.out_model.empty()) forest.Save(o.out_model);
  if (!o.report_json.empty()) exporter::WriteJsonFile(o.report_json, ReportJson(report, o));
  return report;
}

nlohmann::ordered_json ReportJson(const TrainLegsReport& report, const TrainLegsOptions& o) {
  using exporter::NumberG;
  exporter::Json j;
  j["trained_on"] = report.trained_on;
  j["seed"] = o.seed;
  j["trees"] = o.forest.num_trees;
  j["negative_keep_fraction"] = NumberG(o.negative_keep_fraction);
  j["min_confidence"] = NumberG(o.config.min_confidence);
  j["train_seconds"] = NumberG(report.train_seconds);
  j["model"] = o.out_model;
  j["heldout"] = exporter::Json::array();
  for (const HeldOutResult& r : report.results) {
    exporter::Json h;
    h["source"] = r.source;
    h["train_pos"] = r.train_pos;
    h["train_neg"] = r.train_neg;
    h["test_pos"] = r.test_pos;
    h["test_neg"] = r.test_neg;
    h["tp"] = r.counts.true_pos;
    h["fp"] = r.counts.false_pos;
    h["fn"] = r.counts.false_neg;
    h["tn"] = r.counts.true_neg;
    h["precision"] = NumberG(r.counts.Precision());
    h["recall"] = NumberG(r.counts.Recall());
    if (r.labels) {  // real data only
      h["labels"] = r.labels;
      h["labels_found"] = r.labels_found;
    }
    j["heldout"].push_back(std::move(h));
  }
  return j;
}

}  // namespace mwf::perception
