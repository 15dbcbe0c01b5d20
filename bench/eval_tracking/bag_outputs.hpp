// Files written by `mwf track` (and the scan background of `mwf eval-tracking --out`): the people tracks as CSV and a picture of scans and tracks.
#pragma once

#include <string>
#include <vector>

#include "bench/eval_tracking/bag_run.hpp"
#include "bench/render/canvas.hpp"

namespace mwf::eval_tracking {

// One line per (scan, person): stamp_s,id,x_m,y_m,vx_mps,vy_mps,var_x_m2,var_y_m2,confidence in
// the tracking frame (odom, or the scan frame without odometry). Throws std::runtime_error naming
// the path when it cannot be written.
void WriteTracksCsv(const BagRunResult& run, const std::string& path);

// Scan points in the tracking frame for pictures: every 10th scan (grey) and the last (last), points
// beyond max_range_m from the sensor left out; bounds cover them and every sensor position.
struct ScanCloud {
  std::vector<Eigen::Vector2d> grey, last;
  render::Bounds bounds;
};
ScanCloud CollectScanCloud(const BagRunResult& run, double max_range_m);

// PNG of every 10th scan (grey) and the last scan (black) in the tracking frame, each person's
// trajectory in its palette colour with a disc at its last position. Points beyond max_range_m
// from the sensor are left out so the picture stays local.
void RenderTracks(const BagRunResult& run, const std::string& path, double max_range_m = 12.0);

}  // namespace mwf::eval_tracking
