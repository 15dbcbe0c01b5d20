// Google Benchmark of the leg detector's hot path (paper II-A): segmentation + 17 features + forest on
// a 1081-beam UTM-30LX scan (270°, 0.25°) of a room with 2 people (4 legs) and clutter.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/perception/leg_detector.hpp"
#include "core/types/rng.hpp"

namespace {

using mwf::LaserScan;

void Circle(LaserScan& s, double cx, double cy, double r) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double a = s.Angle(i), dx = std::cos(a), dy = std::sin(a);
    const double b = dx * cx + dy * cy, disc = b * b - (cx * cx + cy * cy - r * r);
    if (disc < 0.0) continue;
    const double t = b - std::sqrt(disc);
    if (t > 0.0 && t < s.ranges[i]) s.ranges[i] = static_cast<float>(t);
  }
}

void Box(LaserScan& s, double x0, double y0, double x1, double y1) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double a = s.Angle(i), dx = std::cos(a), dy = std::sin(a);
    double tmin = 0.0, tmax = 1e9;
    const double lo[2] = {x0, y0}, hi[2] = {x1, y1}, d[2] = {dx, dy};
    bool hit = true;
    for (int k = 0; k < 2 && hit; ++k) {
      if (std::abs(d[k]) < 1e-12) {
        hit = lo[k] <= 0.0 && 0.0 <= hi[k];
        continue;
      }
      double t0 = lo[k] / d[k], t1 = hi[k] / d[k];
      if (t0 > t1) std::swap(t0, t1);
      tmin = std::max(tmin, t0);
      tmax = std::min(tmax, t1);
      hit = tmin <= tmax;
    }
    if (hit && tmin > 0.0 && tmin < s.ranges[i]) s.ranges[i] = static_cast<float>(tmin);
  }
}

// A 10 m × 8 m room seen from (0, 0) facing +x, 2 people, a table with 4 legs, boxes, posts, range noise.
LaserScan ClutteredScan() {
  LaserScan s;
  s.angle_min = -0.75 * M_PI;
  s.angle_increment = 0.25 * M_PI / 180.0;
  s.angle_max = s.angle_min + 1080 * s.angle_increment;
  s.range_min = 0.1;
  s.range_max = 30.0;
  s.ranges.assign(1081, 31.0f);
  Box(s, 7.0, -4.0, 7.2, 4.0);     // walls
  Box(s, -3.0, 4.0, 7.2, 4.2);
  Box(s, -3.0, -4.2, 7.2, -4.0);
  Box(s, -3.2, -4.2, -3.0, 4.2);
  Box(s, 3.0, 1.5, 4.0, 2.3);      // boxes
  Box(s, 4.5, -3.0, 5.5, -2.5);
  for (const auto& [x, y] : {std::pair{2.0, -2.0}, {2.0, -1.2}, {2.8, -2.0}, {2.8, -1.2}}) Circle(s, x, y, 0.025);  // table legs
  Circle(s, 5.0, 0.5, 0.15);       // post
  Circle(s, 1.8, 0.6, 0.06);       // person 1
  Circle(s, 2.0, 0.85, 0.06);
  Circle(s, 3.2, -0.5, 0.06);      // person 2
  Circle(s, 3.35, -0.25, 0.06);
  mwf::Rng rng(1, "perception_bench");
  for (auto& r : s.ranges) {
    if (r < 30.0f) r += static_cast<float>(rng.Normal(0.0, 0.01));
  }
  return s;
}

const mwf::perception::LegDetector& Detector() {
  static const mwf::perception::LegDetector d{mwf::perception::PerceptionConfig{}};
  return d;
}

void BM_Segment(benchmark::State& state) {
  const LaserScan s = ClutteredScan();
  for (auto _ : state) benchmark::DoNotOptimize(mwf::perception::SegmentScan(s, 0.13, 3));
}
BENCHMARK(BM_Segment);

void BM_SegmentFeatures(benchmark::State& state) {
  const LaserScan s = ClutteredScan();
  for (auto _ : state) {
    for (const auto& c : mwf::perception::SegmentScan(s, 0.13, 3))
      benchmark::DoNotOptimize(mwf::perception::ComputeFeatures(c, s));
  }
}
BENCHMARK(BM_SegmentFeatures);

void BM_DetectLegs(benchmark::State& state) {
  const LaserScan s = ClutteredScan();
  const auto& det = Detector();
  std::size_t clusters = 0, legs = 0;
  for (auto _ : state) {
    const auto cs = det.Classify(s);
    clusters = cs.size();
    legs = 0;
    for (const auto& c : cs) legs += c.is_leg ? 1 : 0;
    benchmark::DoNotOptimize(cs);
  }
  state.counters["clusters"] = static_cast<double>(clusters);
  state.counters["legs"] = static_cast<double>(legs);
  state.counters["trees"] = det.forest().num_trees();
}
BENCHMARK(BM_DetectLegs);

}  // namespace

BENCHMARK_MAIN();
