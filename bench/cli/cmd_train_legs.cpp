// `mwf train-legs`: trains the leg detector's random forest (Leigh et al. 2015) from real labelled
// bags and/or simulated scans, prints held-out precision/recall and saves the model.
#include <cstdio>

#include "bench/cli/command.hpp"
#include "bench/train_legs/train_legs.hpp"

namespace {

struct Args {
  mwf::perception::TrainLegsOptions o;
  std::uint64_t seed = 1;
};

void Run(const Args& a) {
  mwf::perception::TrainLegsOptions o = a.o;
  o.seed = a.seed;
  const auto report = mwf::perception::RunTrainLegs(o);
  std::printf("trained on %s (%d trees, seed %llu) in %.1f s\n", report.trained_on.c_str(), o.forest.num_trees,
              static_cast<unsigned long long>(o.seed), report.train_seconds);
  std::printf("%-6s %8s %8s %8s %8s %10s %8s %s\n", "heldout", "pos", "neg", "tp", "fp", "precision", "recall",
              "labels found");
  for (const auto& r : report.results) {
    std::printf("%-6s %8ld %8ld %8ld %8ld %10.3f %8.3f", r.source.c_str(), r.test_pos, r.test_neg, r.counts.true_pos,
                r.counts.false_pos, r.counts.Precision(), r.counts.Recall());
    if (r.labels) std::printf(" %ld/%ld", r.labels_found, r.labels);
    std::printf("\n");
  }
  if (!o.out_model.empty()) std::printf("model: %s\n", o.out_model.c_str());
}

const mwf::cli::Registrar kTrainLegs("train-legs", [](CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* c = app.add_subcommand("train-legs", "Train the leg detector's random forest (real bags and/or simulation)");
  c->add_option("--real", args->o.real_dir, "folder of leg_tracker's training bags (positive_*_extracted.bag, negative_2.bag)");
  c->add_option("--sim", args->o.sim_scans, "number of simulated scans to generate from the shipped scenarios");
  c->add_option("--sim-lasers", args->o.sim_lasers,
                 "simulated scanners as RES@RATE (deg/beam @ Hz; default 0.25@40 0.3515625@10 0.5@25 1@10)")
      ->delimiter(',');
  c->add_option("--train-on", args->o.train_on, "train on these sources only: real, sim (default: all given)");
  c->add_option("--heldout", args->o.heldout_positive, "positive bag K (positive_K_extracted.bag) kept out of training");
  c->add_option("--seed", args->seed, "random seed (training is reproducible from it)");
  c->add_option("--neg-keep", args->o.negative_keep_fraction, "fraction of training negatives kept (undersampling)");
  c->add_option("--depth", args->o.forest.max_depth, "maximum tree depth");
  c->add_option("--min-samples", args->o.forest.min_sample_count, "minimum samples to split a node");
  c->add_option("--trees", args->o.forest.num_trees, "number of trees");
  c->add_option("--out", args->o.out_model, "save the model here (.yml or .yml.gz)");
  c->add_option("--report", args->o.report_json, "write the held-out precision/recall as JSON here");
  c->callback([args] { Run(*args); });
});

}  // namespace
