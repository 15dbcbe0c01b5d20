// Writing one run's folder (DESIGN.md "Outputs of one run"): run.yaml, map.pgm/map.yaml, map.bt,
// trajectory.tum + trajectory_truth.tum, overlay.png, metrics.json (log.bag and scene.png are
// written by their recorders into the same folder). The folder is built as <out>.partial and
// renamed into place at the end, so a failed run never leaves something that looks like a result.
#pragma once

#include <string>

#include "bench/run/run_config.hpp"
#include "bench/run/run_scenario.hpp"

namespace mwf::run {

// Summary figures (also in metrics.json), for the command's printout.
struct RunSummary {
  double adnn_exact_cm = -1.0;      // estimate vs the exact geometry map (gt → est)
  double adnn_exact_rev_cm = -1.0;  // est → gt
  double adnn_gt_cm = -1.0;         // vs the no-people run's map (the paper's), when given
  double adnn_gt_rev_cm = -1.0;
  std::string map_note;             // why the map metrics are missing ("" when computed)
  double ate_rmse_m = -1.0;
  double odom_ate_rmse_m = -1.0;  // dead reckoning alone, for comparison
  double filter_precision = 0.0, filter_recall = 0.0;
  double mota = 0.0;
  double follow_distance_mean_m = 0.0, follow_distance_std_m = 0.0;
  double real_time_factor = 0.0;
};

// The files a finished run's folder holds, space-separated, as `mwf run` lists them: the map files
// only with a SLAM back end, the images only with options.write_images, log.bag only with write_bag.
std::string RunFolderFiles(const ResolvedRun& run);

// Creates `<out>.partial/` (removing a stale one) for the recorders to write into.
std::string BeginRunFolder(const std::string& out_dir);
// Evaluates the run and writes the remaining files into `partial_dir`, then renames it to
// `out_dir` (replacing an earlier result). Throws on I/O errors (the partial folder stays).
RunSummary FinishRunFolder(const ResolvedRun& run, const RunResult& result, const std::string& partial_dir);

}  // namespace mwf::run
