// Speed of ADNN (PCA + ICP + both NN directions) on two ~40 m corridor maps at 0.02 m.
#include <benchmark/benchmark.h>

#include "bench/eval/adnn.hpp"
#include "bench/eval/geometry_map.hpp"

namespace {

// A 40 m × 2.4 m corridor with door recesses and a few posts, placed by `t`.
mwf::world::Geometry Corridor(const mwf::Pose2& t) {
  mwf::world::Geometry g;
  mwf::world::Wall south, north;
  for (int i = 0; i <= 8; ++i) {
    const double x = 5.0 * i;
    south.points.push_back(t.Transform(Eigen::Vector2d(x, 0.0)));
    if (i < 8) {
      north.points.push_back(t.Transform(Eigen::Vector2d(x + 2.0, 2.4)));
      north.points.push_back(t.Transform(Eigen::Vector2d(x + 2.0, 2.8)));
      north.points.push_back(t.Transform(Eigen::Vector2d(x + 3.0, 2.8)));
      north.points.push_back(t.Transform(Eigen::Vector2d(x + 3.0, 2.4)));
    }
  }
  g.walls = {south, north};
  for (int i = 0; i < 6; ++i) {
    mwf::world::Post p;
    p.center = t.Transform(Eigen::Vector2d(3.0 + 6.0 * i, 0.5));
    p.radius_m = 0.03;
    g.posts.push_back(p);
  }
  return g;
}

void BM_AdnnCorridor(benchmark::State& state) {
  const mwf::OccupancyGrid gt = mwf::eval::RasterizeGeometry(Corridor({}), 0.02);
  const mwf::OccupancyGrid est = mwf::eval::RasterizeGeometry(Corridor({0.05, -0.03, 0.01}), 0.02);
  mwf::eval::AdnnResult r;
  for (auto _ : state) {
    r = mwf::eval::ComputeAdnn(gt, est);
    benchmark::DoNotOptimize(r);
  }
  state.counters["gt_points"] = static_cast<double>(r.gt_points);
  state.counters["adnn_cm"] = 100.0 * r.gt_to_est_m;
  state.counters["icp_iterations"] = r.icp_iterations;
}
BENCHMARK(BM_AdnnCorridor)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
