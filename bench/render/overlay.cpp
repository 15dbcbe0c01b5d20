// Ground truth (red) vs estimate (blue) overlay, as the paper's Figures 4–5.
#include "bench/render/overlay.hpp"

#include <algorithm>

namespace mwf::render {
namespace {

// Box around the drawn (occupied) cells of a grid placed by to_world; the whole grid when none is.
Bounds OccupiedBounds(const OccupancyGrid& g, const Pose2& to_world, double occupied_thresh) {
  Bounds out;
  const float thresh = static_cast<float>(occupied_thresh);
  const Pose2 cell_frame = to_world * g.origin;
  const double r = g.resolution_m;
  auto add_box = [&](double x0, double y0, double x1, double y1) {
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y0), Eigen::Vector2d(x0, y1),
                                      Eigen::Vector2d(x1, y1)})
      out.Add(cell_frame.Transform(c));
  };
  int lo_x = g.width, lo_y = g.height, hi_x = -1, hi_y = -1;
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix)
      if (g.at(ix, iy) >= thresh) {
        lo_x = std::min(lo_x, ix);
        hi_x = std::max(hi_x, ix);
        lo_y = std::min(lo_y, iy);
        hi_y = std::max(hi_y, iy);
      }
  if (hi_x < 0) add_box(0.0, 0.0, g.width * r, g.height * r);
  else add_box(lo_x * r, lo_y * r, (hi_x + 1) * r, (hi_y + 1) * r);
  return out;
}

}  // namespace

Image RenderOverlay(const OccupancyGrid& gt, const OccupancyGrid& est, const std::vector<Pose2>& path,
                    const OverlayOptions& o) {
  Bounds view = OccupiedBounds(gt, Pose2{}, o.occupied_thresh);
  view.Add(OccupiedBounds(est, o.est_to_gt, o.occupied_thresh));
  for (const auto& p : path) view.Add(o.est_to_gt.Transform(p.Translation()));
  view = view.Padded(o.padding_m);
  Canvas canvas = Canvas::ForBounds(view, o.pixels_per_m, o.max_side_px, o.margin_px, colors::kWhite);
  GridStyle gt_style = GridStyle::OccupiedOnly(o.gt_color);
  gt_style.occupied_thresh = o.occupied_thresh;
  GridStyle est_style = GridStyle::OccupiedOnly(o.est_color);
  est_style.occupied_thresh = o.occupied_thresh;
  canvas.DrawGrid(gt, gt_style);
  canvas.DrawGrid(est, est_style, o.est_to_gt);
  if (path.size() >= 2) {
    std::vector<Eigen::Vector2d> pts;
    pts.reserve(path.size());
    for (const auto& p : path) pts.push_back(o.est_to_gt.Transform(p.Translation()));
    canvas.DrawPolyline(pts, o.path_color, o.path_width_px);
  }
  if (o.scale_bar) canvas.DrawScaleBar(1.0, colors::kBlack);
  if (o.legend) canvas.DrawLegend({{o.gt_color, "ground truth"}, {o.est_color, "estimate"}});
  return canvas.Read();
}

}  // namespace mwf::render
