// Files written by `mwf eval-tracking --out DIR`: every CLEAR-MOT event as CSV and as a picture.
#pragma once

#include <string>

#include "bench/eval_tracking/bag_run.hpp"

namespace mwf::eval_tracking {

// DIR/associations.csv: one row per event of every scored scan,
// stamp_s,scan_index,truth_id,track_id,kind,distance_m,truth_x_m,truth_y_m,track_x_m,track_y_m
// with kind = match | switch | miss | fp, positions in the laser frame of that scan, and the
// truth (miss) or the track (fp) columns left empty where the event has none. Throws
// std::runtime_error naming the path when it cannot be written.
void WriteAssociationsCsv(const BagRunResult& run, const std::string& path);

// PNG in the odometry (tracking) frame: every 10th scan in grey, the sensor path in blue, each
// track's trail faint in its palette colour ("T" + id at its end), the annotated people's trails
// thick in dark grey ("P" + id), and the events of the sector: matches as green links truth → track,
// misses as red rings, false positives as orange crosses, ID switches as magenta rings and links;
// the totals in the top-left corner, a legend top right.
void RenderAssociations(const BagRunResult& run, const std::string& path, double max_range_m = 12.0);

}  // namespace mwf::eval_tracking
