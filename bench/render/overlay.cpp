// Ground truth (red) vs estimate (blue) overlay, as the paper's Figures 4–5.
#include "bench/render/overlay.hpp"

namespace mwf::render {
namespace {

Bounds TransformedGridBounds(const OccupancyGrid& g, const Pose2& to_world) {
  const Bounds b = GridBounds(g);
  Bounds out;
  for (const auto& c : {b.min, b.max, Eigen::Vector2d(b.min.x(), b.max.y()), Eigen::Vector2d(b.max.x(), b.min.y())})
    out.Add(to_world.Transform(c));
  return out;
}

}  // namespace

Image RenderOverlay(const OccupancyGrid& gt, const OccupancyGrid& est, const std::vector<Pose2>& path,
                    const OverlayOptions& o) {
  Bounds view = TransformedGridBounds(gt, Pose2{});
  view.Add(TransformedGridBounds(est, o.est_to_gt));
  for (const auto& p : path) view.Add(o.est_to_gt.Transform(p.Translation()));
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
  return canvas.Read();
}

}  // namespace mwf::render
