// Outputs of `mwf track`: tracks CSV and the scans + tracks picture (bench/render).
#include "bench/eval_tracking/bag_outputs.hpp"

#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>

#include "bench/render/canvas.hpp"

namespace mwf::eval_tracking {

void WriteTracksCsv(const BagRunResult& run, const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f.get(), "stamp_s,id,x_m,y_m,vx_mps,vy_mps,var_x_m2,var_y_m2,confidence\n");
  for (const ScanFrame& fr : run.frames)
    for (const PersonTrack& p : fr.people_in_odom)
      std::fprintf(f.get(), "%.6f,%u,%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.4f\n", fr.stamp_s, p.id, p.position.x(),
                   p.position.y(), p.velocity.x(), p.velocity.y(), p.covariance(0, 0), p.covariance(1, 1),
                   p.confidence);
  if (std::ferror(f.get())) throw std::runtime_error("error writing " + path);
}

ScanCloud CollectScanCloud(const BagRunResult& run, double max_range_m) {
  ScanCloud cloud;
  for (std::size_t k = 0; k < run.scans.size(); ++k) {
    const bool is_last = k + 1 == run.scans.size();
    if (k % 10 != 0 && !is_last) continue;
    const LaserScan& s = run.scans[k];
    const Pose2& pose = run.frames[k].scan_in_odom;
    cloud.bounds.Add(pose.Translation());
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.IsValid(i) || s.ranges[i] > max_range_m) continue;
      const Eigen::Vector2d p = pose.Transform(s.Point(i));
      (is_last ? cloud.last : cloud.grey).push_back(p);
      cloud.bounds.Add(p);
    }
  }
  return cloud;
}

void RenderTracks(const BagRunResult& run, const std::string& path, double max_range_m) {
  const ScanCloud cloud = CollectScanCloud(run, max_range_m);
  render::Bounds box = cloud.bounds;
  std::map<std::uint32_t, std::vector<Eigen::Vector2d>> trails;
  for (const ScanFrame& fr : run.frames)
    for (const PersonTrack& p : fr.people_in_odom) {
      trails[p.id].push_back(p.position);
      box.Add(p.position);
    }
  if (box.Empty()) box.Add(Eigen::Vector2d::Zero());
  render::Canvas canvas = render::Canvas::ForBounds(box.Padded(0.5), 80.0, 1600);
  canvas.DrawPoints(cloud.grey, render::colors::kLightGrey, 2.0);
  canvas.DrawPoints(cloud.last, render::colors::kBlack, 3.0);
  for (const auto& [id, trail] : trails) {
    const render::Rgba c = render::PaletteColor(static_cast<int>(id));
    if (trail.size() > 1) canvas.DrawPolyline(trail, c, 2.0);
    canvas.FillCircle(trail.back(), 0.12, c);
  }
  canvas.DrawPose(run.frames.back().scan_in_odom, 0.5, render::colors::kRed, 2.0);  // the sensor
  canvas.DrawScaleBar(1.0);
  canvas.SavePng(path);
}

}  // namespace mwf::eval_tracking
