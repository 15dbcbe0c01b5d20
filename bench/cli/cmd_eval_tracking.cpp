// `mwf eval-tracking BAG --scan-topic T --truth-topic T2 [--odom-topic O [--laser-pose X Y THETA]]
// [--min-angle-deg A --max-angle-deg B | --min-angle A --max-angle B] [--json FILE] [--out DIR]`:
// CLEAR-MOT (Bernardin & Stiefelhagen 2008) of the tracker against a ground-truth people topic of
// the bag, by the protocol of leg_tracker_benchmarks' clear_mot.py (every scan scored, laser frame,
// sector on truth and tracks, match < 0.75 m; bench/eval_tracking/bag_run.hpp).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "bench/cli/command.hpp"
#include "bench/eval_tracking/association_outputs.hpp"
#include "bench/cli/bag_cli.hpp"
#include "bench/eval_tracking/sector_options.hpp"
#include "bench/export/json_io.hpp"

namespace {

struct Args {
  mwf::eval_tracking::BagCliArgs in;
  mwf::eval_tracking::SectorOptions sector;
  double threshold_m = 0.75;
  std::string json, out;
};

void Run(const Args& a) {
  mwf::eval_tracking::BagRunOptions o = mwf::eval_tracking::ResolveBagCliArgs(a.in);
  std::tie(o.min_angle_rad, o.max_angle_rad) = mwf::eval_tracking::SectorFromOptions(a.sector);
  if (!(a.threshold_m > 0.0)) throw std::runtime_error("--threshold must be a positive distance in metres");
  o.mot.match_threshold_m = a.threshold_m;
  const auto r = mwf::eval_tracking::RunOnBag(a.in.bag, o);
  const auto& m = r.mot;
  std::printf("model: %s\n", r.model_path.c_str());
  std::printf("laser mount: %s; tracking frame: %s\n", r.mount_source.c_str(), r.tracking_frame.c_str());
  std::printf("sector: %.4f .. %.4f rad (%.2f .. %.2f deg), truth and tracks, laser frame\n", o.min_angle_rad,
              o.max_angle_rad, o.min_angle_rad * 180.0 / M_PI, o.max_angle_rad * 180.0 / M_PI);
  std::printf("scans: %zu (%zu bad), all scored; truth: %zu messages on %zu scans (%zu before the first scan, "
              "%zu of bad scans, not scored)\n",
              r.scans.size(), r.bad_scans, r.truth_messages, r.truth.size(), r.truth_unmatched, r.truth_after_bad_scan);
  std::printf("MOTA %.3f  MOTP %.3f m  misses %zu  false positives %zu  ID switches %zu  (of %zu true, %zu matched)\n",
              m.Mota(), m.Motp(), m.misses, m.false_positives, m.id_switches, m.ground_truth, m.matches);
  if (!a.json.empty()) mwf::exporter::WriteJsonFile(a.json, m.ToJson());
  if (!a.out.empty()) {
    std::filesystem::create_directories(a.out);
    mwf::eval_tracking::WriteAssociationsCsv(r, a.out + "/associations.csv");
    mwf::eval_tracking::RenderAssociations(r, a.out + "/associations.png");
    mwf::exporter::WriteJsonFile(a.out + "/mot.json", m.ToJson());
    std::printf("wrote %s/associations.csv, associations.png and mot.json\n", a.out.c_str());
  }
}

const mwf::cli::Registrar kEvalTracking("eval-tracking", [](CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* c = app.add_subcommand("eval-tracking",
                               "CLEAR-MOT of the people tracker against a truth topic of a bag (leg_tracker_benchmarks "
                               "protocol: every scan scored, laser frame, match < threshold)");
  mwf::eval_tracking::AddBagCliOptions(c, args->in);
  c->add_option("--truth-topic", args->in.o.truth_topic,
                "people with ids in the scan frame: leg_tracker/Person (one message per person, all after a scan "
                "form its frame), leg_tracker/PersonArray, or the array without header")
      ->required();
  auto* min_deg = c->add_option("--min-angle-deg", args->sector.min_deg,
                                "score only bearings >= this (degrees, laser frame; the benchmark's min_angle)");
  auto* max_deg = c->add_option("--max-angle-deg", args->sector.max_deg,
                                "score only bearings <= this (degrees, laser frame; the benchmark's max_angle)");
  c->add_option("--min-angle", args->sector.min_rad, "the same in radians (|a| <= pi; degrees are refused)")
      ->excludes(min_deg);
  c->add_option("--max-angle", args->sector.max_rad, "the same in radians (|a| <= pi; degrees are refused)")
      ->excludes(max_deg);
  c->add_option("--threshold", args->threshold_m, "CLEAR-MOT match threshold: a match needs distance < this (m)")
      ->capture_default_str();
  c->add_option("--json", args->json, "write the metrics as JSON here");
  c->add_option("--out", args->out,
                "folder for associations.csv (one row per scan x object: match/switch/miss/fp), associations.png "
                "(odometry frame) and mot.json");
  c->callback([args] { Run(*args); });
});

}  // namespace
