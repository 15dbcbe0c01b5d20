// Map overlays as in the paper's Figures 4–5: ground-truth map in red, estimated map in blue.
#pragma once

#include <vector>

#include "bench/render/canvas.hpp"
#include "bench/render/image.hpp"
#include "core/types/occupancy_grid.hpp"
#include "core/types/pose2.hpp"

namespace mwf::render {

struct OverlayOptions {
  double occupied_thresh = 0.65;  // a cell with p >= this is drawn
  Pose2 est_to_gt;                // places the estimate (and path) in the ground-truth frame,
                                  // e.g. eval::AdnnResult::est_to_gt
  double pixels_per_m = 50.0;     // reduced so that no side exceeds max_side_px
  int max_side_px = 2000;
  int margin_px = 10;
  Rgba gt_color = colors::kRed;
  Rgba est_color = colors::kBlue;
  Rgba path_color = colors::kGreen;
  double path_width_px = 1.5;
  bool scale_bar = true;  // a 1 m bar in the bottom-left corner
  bool legend = true;      // "ground truth" / "estimate" swatches in the top-right corner
  double padding_m = 0.25;  // blank world margin around the drawn cells and path
};

// White background, occupied ground-truth cells red, occupied estimate cells blue on top, then the
// path (poses in the estimate's frame) as a polyline, then a 1 m scale bar. The view covers the
// occupied cells of both maps (estimate transformed by est_to_gt; a map with none counts whole)
// and the path, plus padding_m; then the legend.
Image RenderOverlay(const OccupancyGrid& gt, const OccupancyGrid& est, const std::vector<Pose2>& path = {},
                    const OverlayOptions& options = {});

}  // namespace mwf::render
