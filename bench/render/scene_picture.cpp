#include "bench/render/scene_picture.hpp"

#include "bench/render/canvas.hpp"
#include "bench/render/scene.hpp"
#include "sim/scenario/geometry_query.hpp"

namespace mwf::sim {
namespace {
using render::Rgba;

Rgba PersonColor(std::size_t i) {
  static const Rgba kColors[] = {render::colors::kOrange, render::colors::kMagenta, render::colors::kCyan,
                                 render::colors::kGreen};
  return kColors[i % 4];
}

}  // namespace

// The world, the robot's true path (blue), people's paths (one colour each) and the scan that saw
// people best, its points coloured by label: static structure red, each person in its colour.
void DrawScenePicture(const scenario::Scenario& sc, const SimConfig& config, const PathRecorder& paths,
               const std::string& png_path) {
  auto canvas = render::Canvas::ForBounds(render::GeometryBounds(sc.geometry).Padded(0.5), 50.0, 2400);
  render::DrawGeometry(canvas, sc.geometry);
  for (std::size_t i = 0; i < paths.people_paths.size(); ++i)
    canvas.DrawPolyline(paths.people_paths[i], PersonColor(i), 1.5);
  std::vector<Eigen::Vector2d> robot_path;
  for (const auto& p : paths.robot_path) robot_path.push_back(p.Translation());
  canvas.DrawPolyline(robot_path, render::colors::kBlue, 2.0);
  const ScanFrame& f = paths.best_scan;
  const Pose2 robot = f.truth.robot_pose;
  std::vector<Eigen::Vector2d> corners =
      world::FootprintCorners(robot, config.robot.length_m, config.robot.width_m);
  canvas.FillPolygon(corners, render::colors::kLightGrey);
  canvas.DrawPolyline(corners, render::colors::kBlue, 1.5, true);
  canvas.DrawPose(robot, 0.5, render::colors::kBlue, 2.0);
  for (std::size_t i = 0; i < f.truth.people.size(); ++i)
    for (const auto& leg : f.truth.people[i].legs) canvas.DrawCircle(leg.center, leg.radius_m, PersonColor(i), 1.5);
  std::vector<Eigen::Vector2d> points;
  std::vector<Rgba> colors;
  for (std::size_t k = 0; k < f.scan.size(); ++k) {
    if (!f.scan.IsValid(k)) continue;
    points.push_back(f.truth.laser_pose.Transform(f.scan.Point(k)));
    const auto& label = f.labels[k];
    colors.push_back(label.kind == HitKind::kPerson ? PersonColor(static_cast<std::size_t>(label.person_id - 1))
                                                          : render::colors::kRed);
  }
  canvas.DrawPoints(points, colors, 3.0);
  canvas.DrawScaleBar(1.0);
  canvas.SavePng(png_path);
}

}  // namespace mwf::sim
