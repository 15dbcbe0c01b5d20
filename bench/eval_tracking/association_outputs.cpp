// CLEAR-MOT events of `mwf eval-tracking --out` as CSV and PNG (association_outputs.hpp).
#include "bench/eval_tracking/association_outputs.hpp"

#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>

#include "bench/eval_tracking/bag_outputs.hpp"
#include "bench/render/canvas.hpp"

namespace mwf::eval_tracking {

void WriteAssociationsCsv(const BagRunResult& run, const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f.get(), "stamp_s,scan_index,truth_id,track_id,kind,distance_m,truth_x_m,truth_y_m,track_x_m,track_y_m\n");
  for (const ScoredFrame& s : run.scored)
    for (const MotEvent& e : s.events) {
      std::fprintf(f.get(), "%.6f,%zu,", run.frames[s.scan_index].stamp_s, s.scan_index);
      if (e.has_truth) std::fprintf(f.get(), "%lld", static_cast<long long>(e.truth.id));
      std::fprintf(f.get(), ",");
      if (e.has_hypothesis) std::fprintf(f.get(), "%lld", static_cast<long long>(e.hypothesis.id));
      std::fprintf(f.get(), ",%s,", ToString(e.kind));
      if (e.has_truth && e.has_hypothesis) std::fprintf(f.get(), "%.4f", e.distance_m);
      if (e.has_truth)
        std::fprintf(f.get(), ",%.4f,%.4f", e.truth.position.x(), e.truth.position.y());
      else
        std::fprintf(f.get(), ",,");
      if (e.has_hypothesis)
        std::fprintf(f.get(), ",%.4f,%.4f\n", e.hypothesis.position.x(), e.hypothesis.position.y());
      else
        std::fprintf(f.get(), ",,\n");
    }
  if (std::ferror(f.get())) throw std::runtime_error("error writing " + path);
}

void RenderAssociations(const BagRunResult& run, const std::string& path, double max_range_m) {
  namespace c = render::colors;
  const ScanCloud cloud = CollectScanCloud(run, max_range_m);
  render::Bounds box = cloud.bounds;
  // Trails in the odometry frame: tracks from every scan, truth from every annotated scan.
  std::map<std::uint32_t, std::vector<Eigen::Vector2d>> tracks;
  for (const ScanFrame& fr : run.frames)
    for (const PersonTrack& p : fr.people_in_odom) tracks[p.id].push_back(p.position);
  std::map<std::int64_t, std::vector<Eigen::Vector2d>> truth;
  for (const TruthFrame& t : run.truth)
    for (const MotObject& o : t.people_in_scan) {
      const Eigen::Vector2d p = run.frames[t.scan_index].scan_in_odom.Transform(o.position);
      truth[o.id].push_back(p);
      box.Add(p);
    }
  std::vector<Eigen::Vector2d> sensor;
  for (const ScanFrame& fr : run.frames) sensor.push_back(fr.scan_in_odom.Translation());
  if (box.Empty()) box.Add(Eigen::Vector2d::Zero());
  render::Canvas canvas = render::Canvas::ForBounds(box.Padded(1.0), 80.0, 1800, 40);
  canvas.DrawPoints(cloud.grey, c::kLightGrey, 2.0);
  canvas.DrawPolyline(sensor, c::kBlue, 1.5);
  canvas.DrawPose(run.frames.back().scan_in_odom, 0.5, c::kBlue, 2.0);
  // Track trails half transparent so they never read as events; "T" + id at their end.
  for (const auto& [id, trail] : tracks) {
    render::Rgba col = render::PaletteColor(static_cast<int>(id));
    col.a = 110;
    if (trail.size() > 1) canvas.DrawPolyline(trail, col, 2.0);
    col.a = 255;
    canvas.DrawMarker(trail.back(), render::Marker::kSquare, 6.0, col);
    char label[32];
    std::snprintf(label, sizeof label, "T%u", id);
    canvas.DrawLabel(trail.back(), label, col, 1);
  }
  const render::Rgba truth_col{70, 70, 70, 255};
  for (const auto& [id, trail] : truth) {
    if (trail.size() > 1) canvas.DrawPolyline(trail, truth_col, 3.0);
    canvas.DrawPoints(trail, truth_col, 5.0);
    char label[32];
    std::snprintf(label, sizeof label, "P%lld", static_cast<long long>(id));
    canvas.DrawLabel(trail.front(), label, truth_col, 2);
  }
  // Events on top, the rarer kinds last: false positives, misses, matches, switches.
  for (const MotEventKind kind :
       {MotEventKind::kFalsePositive, MotEventKind::kMiss, MotEventKind::kMatch, MotEventKind::kSwitch})
    for (const ScoredFrame& s : run.scored) {
      const Pose2& pose = run.frames[s.scan_index].scan_in_odom;
      for (const MotEvent& e : s.events) {
        if (e.kind != kind) continue;
        const Eigen::Vector2d t = pose.Transform(e.truth.position), h = pose.Transform(e.hypothesis.position);
        switch (kind) {
          case MotEventKind::kFalsePositive: canvas.DrawMarker(h, render::Marker::kCross, 8.0, c::kOrange); break;
          case MotEventKind::kMiss: canvas.DrawCircle(t, 0.2, c::kRed, 2.0); break;
          case MotEventKind::kMatch:
            canvas.DrawLine(t, h, c::kGreen, 3.0);
            canvas.DrawMarker(h, render::Marker::kDisc, 5.0, c::kGreen);
            break;
          case MotEventKind::kSwitch:
            canvas.DrawLine(t, h, c::kMagenta, 3.0);
            canvas.DrawCircle(t, 0.3, c::kMagenta, 3.0);
            break;
        }
      }
    }
  const ClearMotResult& m = run.mot;
  char lines[3][96];
  std::snprintf(lines[0], sizeof lines[0], "MOTA %.1f%%  MOTP %.3f m", 100.0 * m.Mota(), m.Motp());
  std::snprintf(lines[1], sizeof lines[1], "misses %zu  FP %zu  switches %zu", m.misses, m.false_positives,
                m.id_switches);
  std::snprintf(lines[2], sizeof lines[2], "truth %zu  scans %zu", m.ground_truth, m.frames);
  for (int i = 0; i < 3; ++i) canvas.DrawTextPx({12.0, 10.0 + 20.0 * i}, lines[i], c::kBlack, 2);
  canvas.DrawLegend({{truth_col, "truth (annotated people)"},
                     {c::kGreen, "match"},
                     {c::kRed, "miss"},
                     {c::kOrange, "false positive"},
                     {c::kMagenta, "id switch"},
                     {{120, 120, 220, 110}, "track trails (faint, one colour per id, T + id)"},
                     {c::kBlue, "sensor path"}},
                    2);
  canvas.DrawScaleBar(1.0);
  canvas.SavePng(path);
}

}  // namespace mwf::eval_tracking
