#include "bench/run/run_outputs.hpp"

#include <filesystem>
#include <fstream>

#include "bench/eval/adnn.hpp"
#include "bench/eval/geometry_map.hpp"
#include "bench/eval/trajectory_error.hpp"
#include "bench/export/json_io.hpp"
#include "bench/export/map_io.hpp"
#include "bench/export/trajectory_io.hpp"
#include "bench/render/image.hpp"
#include "bench/render/overlay.hpp"
#include "bench/run/peak_memory.hpp"

namespace fs = std::filesystem;

namespace mwf::run {

std::string RunFolderFiles(const ResolvedRun& run) {
  // The order FinishRunFolder and the recorders write them in (see cmd_run.cpp for scene.png, log.bag).
  const bool slam = run.options.slam != "none";
  std::string files;
  auto add = [&files](const char* f) {
    if (!files.empty()) files += ' ';
    files += f;
  };
  if (slam) add("map.pgm map.yaml map.bt trajectory.tum trajectory_truth.tum");
  if (slam && run.options.write_images) add("overlay.png");
  if (run.options.write_images) add("scene.png");
  add("metrics.json run.yaml");
  if (run.options.write_bag) add("log.bag");
  return files;
}

std::string BeginRunFolder(const std::string& out_dir) {
  const std::string partial = out_dir + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial);
  return partial;
}

namespace {

using exporter::Json;
using exporter::NumberG;

Json StatsJson(const slam::SlamStats& s) {
  Json o = Json::object();
  for (const auto& [name, value] : s.values) o[name] = NumberG(value);
  return o;
}

Json PipelineJson(const pipeline::PipelineStats& p, const tracking::TrackerStats& t) {
  return {{"scans", p.scans},
          {"skipped_inconsistent", p.skipped_inconsistent},
          {"skipped_no_odometry", p.skipped_no_odometry},
          {"skipped_time", p.skipped_time},
          {"beams_removed", p.beams_removed},
          {"tracker_resets", t.resets},
          {"people_started", t.people_started}};
}

}  // namespace

RunSummary FinishRunFolder(const ResolvedRun& run, const RunResult& result, const std::string& partial) {
  RunSummary sum;
  const std::string dir = partial + "/";
  {
    YAML::Emitter e;
    e << RunToYaml(run);
    std::ofstream(dir + "run.yaml") << "# mwf run: resolved configuration (rerun: mwf run SCENARIO with these options)\n"
                                    << e.c_str() << "\n";
  }
  // metrics.json (README.md "Outputs of a run"), its keys in the order they are set here.
  Json m;
  m["scenario"] = run.scenario.name;
  m["seed"] = run.seed;
  m["slam"] = run.options.slam;
  m["filter_enabled"] = run.options.filter;
  m["drive"] = run.follow_enabled ? "follow" : "scripted";
  m["termination"] = result.termination;

  slam::Slam* slam = result.pipeline->slam();
  if (slam) {
    const OccupancyGrid est = slam->Map();
    exporter::SaveMap(est, dir + "map");
    exporter::SaveOctomap(est, dir + "map.bt");
    const auto traj = slam->Trajectory();
    exporter::WriteTum(traj, dir + "trajectory.tum");
    exporter::WriteTum(result.truth_in_map, dir + "trajectory_truth.tum");

    // ADNN against the exact geometry map (world frame) and, when given, the no-people run's map.
    // Exact map: the world geometry's surfaces that a laser in the robot's free space can see.
    const OccupancyGrid exact = eval::VisibleSurfaces(eval::RasterizeGeometry(run.scenario.geometry, est.resolution_m),
                                                      result.start_in_world.Translation());
    const OccupancyGrid* overlay_gt = &exact;
    Pose2 overlay_tf;
    OccupancyGrid gt_map;
    if (eval::OccupiedPoints(est).empty()) {
      // A short run: the back end has not mapped a wall yet (the graph back end's cells need a few
      // hits to pass the occupied threshold). No map metric, but the run's other results stand.
      sum.map_note = "the SLAM map has no occupied cells yet (the run is too short for the back end to map a wall)";
      m["adnn_exact"] = nullptr;
      m["adnn_note"] = sum.map_note;
    } else {
      // The SLAM map frame is the odometry frame, which starts at the robot's true start pose: that
      // pose is the natural ICP start besides PCA's guesses (near-square rooms have ambiguous axes).
      eval::AdnnConfig ac;
      ac.extra_starts = {result.start_in_world};
      const eval::AdnnResult a = eval::ComputeAdnn(exact, est, ac);
      sum.adnn_exact_cm = a.gt_to_est_m * 100.0;
      sum.adnn_exact_rev_cm = a.est_to_gt_m * 100.0;
      m["adnn_exact"] = eval::AdnnToJson(a);
      overlay_tf = a.est_to_gt;
      if (!run.options.gt_map_yaml.empty()) {
        gt_map = exporter::LoadMap(run.options.gt_map_yaml);
        const eval::AdnnResult g = eval::ComputeAdnn(gt_map, est);
        sum.adnn_gt_cm = g.gt_to_est_m * 100.0;
        sum.adnn_gt_rev_cm = g.est_to_gt_m * 100.0;
        m["adnn_no_people"] = eval::AdnnToJson(g);
        m["gt_map"] = run.options.gt_map_yaml;
        overlay_gt = &gt_map;
        overlay_tf = g.est_to_gt;
      }
    }
    // Trajectory error against the truth (both in the map frame).
    if (traj.size() >= 2) {
      eval::TrajectoryErrorConfig tc;
      tc.max_dt_s = 1e-3;
      const eval::TrajectoryError te = eval::ComputeTrajectoryError(result.truth_in_map, traj, tc);
      sum.ate_rmse_m = te.ate_rmse_m;
      m["trajectory"] = eval::TrajectoryErrorToJson(te);
      if (result.odom_in_map.size() >= 2) {
        const eval::TrajectoryError to = eval::ComputeTrajectoryError(result.truth_in_map, result.odom_in_map, tc);
        sum.odom_ate_rmse_m = to.ate_rmse_m;
        m["odometry_trajectory"] = eval::TrajectoryErrorToJson(to);
      }
    }
    m["slam_stats"] = StatsJson(slam->Stats());
    if (run.options.write_images) {
      std::vector<Pose2> path;
      for (const auto& p : traj) path.push_back(p.pose);
      render::OverlayOptions oo;
      oo.est_to_gt = overlay_tf;
      render::WritePng(render::RenderOverlay(*overlay_gt, est, path, oo), dir + "overlay.png");
    }
  }
  const RunMetrics& rm = *result.metrics;
  sum.filter_precision = rm.filter_score().Precision();
  sum.filter_recall = rm.filter_score().Recall();
  sum.mota = rm.mot().Mota();
  sum.follow_distance_mean_m = rm.follow().target_distance_m.Mean();
  sum.follow_distance_std_m = rm.follow().target_distance_m.Std();
  sum.real_time_factor = result.wall_time_s > 0 ? result.sim_time_s / result.wall_time_s : 0.0;
  m["filter"] = rm.FilterJson();
  m["tracking"] = rm.TrackingJson();
  m["following"] = rm.FollowJson(run.follow_enabled);
  m["pipeline"] = PipelineJson(result.pipeline->stats(), result.pipeline->tracker().Stats());
  m["timing"] = {{"sim_time_s", NumberG(result.sim_time_s)},
                 {"wall_time_s", NumberG(result.wall_time_s)},
                 {"real_time_factor", NumberG(sum.real_time_factor)},
                 {"slam_finish_s", NumberG(result.slam_finish_s)},
                 {"slam_processed_updates", result.slam_timing.processed_updates},
                 {"slam_mean_processed_update_ms", NumberG(result.slam_timing.MeanProcessedMs())},
                 {"slam_max_processed_update_ms", NumberG(1e3 * result.slam_timing.processed_max_s)},
                 {"peak_resident_mb", NumberG(PeakResidentMb())}};
  exporter::WriteJsonFile(dir + "metrics.json", m);

  // Into place: replace an earlier result only now that everything is written.
  std::error_code ec;
  fs::remove_all(run.out_dir, ec);
  fs::create_directories(fs::path(run.out_dir).parent_path().empty() ? fs::path(".") : fs::path(run.out_dir).parent_path());
  fs::rename(partial, run.out_dir);
  return sum;
}

}  // namespace mwf::run
