// `mwf eval-tracking BAG --scan-topic T --truth-topic T2 [--json FILE] [--min-angle A --max-angle B]`:
// CLEAR-MOT (Bernardin & Stiefelhagen 2008; 0.75 m threshold as Leigh et al. 2015) of the tracker
// against a ground-truth people topic of the bag, scored at the annotated scans only.
#include <cstdio>
#include <fstream>
#include <memory>

#include "bench/cli/command.hpp"
#include "bench/eval_tracking/bag_outputs.hpp"
#include "bench/eval_tracking/bag_run.hpp"

namespace {

struct Args {
  std::string bag, config, json, model;
  mwf::eval_tracking::BagRunOptions o;
};

void Run(Args a) {
  if (!a.config.empty()) mwf::eval_tracking::LoadRunConfig(a.config, a.o);
  if (!a.model.empty()) a.o.perception.model_path = a.model;
  if (!(a.o.min_angle_rad <= a.o.max_angle_rad)) throw std::runtime_error("--min-angle must not exceed --max-angle");
  const auto r = mwf::eval_tracking::RunOnBag(a.bag, a.o);
  const auto& m = r.mot;
  std::printf("model: %s\n", r.model_path.c_str());
  std::printf("scans: %zu (%zu bad), truth messages scored: %zu (%zu without a scan)\n", r.scans.size(), r.bad_scans,
              r.truth.size(), r.truth_unmatched);
  std::printf("MOTA %.3f  MOTP %.3f m  misses %zu  false positives %zu  ID switches %zu  (of %zu true, %zu matched)\n",
              m.Mota(), m.Motp(), m.misses, m.false_positives, m.id_switches, m.ground_truth, m.matches);
  if (!a.json.empty()) {
    std::ofstream f(a.json);
    f << m.ToJson() << "\n";
    if (!f) throw std::runtime_error("cannot write " + a.json);
  }
}

const mwf::cli::Registrar kEvalTracking("eval-tracking", [](CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* c = app.add_subcommand("eval-tracking", "CLEAR-MOT of the people tracker against a truth topic of a bag");
  c->add_option("bag", args->bag, "ROS 1 bag (format 2.0)")->required();
  c->add_option("--scan-topic", args->o.scan_topic, "sensor_msgs/LaserScan topic")->required();
  c->add_option("--truth-topic", args->o.truth_topic,
                "people with ids (leg_tracker/PersonArray or the same without header), positions in the scan frame")
      ->required();
  c->add_option("--odom-topic", args->o.odom_topic, "nav_msgs/Odometry topic (default: track in the scan frame)");
  c->add_option("--model", args->model, "leg forest model (default: the shipped one for the scan resolution)");
  c->add_option("--config", args->config, "YAML with optional tracker: and perception: sections");
  c->add_option("--json", args->json, "write the metrics as JSON here");
  c->add_option("--min-angle", args->o.min_angle_rad, "score only bearings >= this (rad, scan frame)");
  c->add_option("--max-angle", args->o.max_angle_rad, "score only bearings <= this (rad, scan frame)");
  c->add_option("--threshold", args->o.mot.match_threshold_m, "CLEAR-MOT match threshold (m, default 0.75)");
  c->callback([args] { Run(*args); });
});

}  // namespace
