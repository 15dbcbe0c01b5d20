// Google Benchmarks of the graph SLAM hot paths (issue 5 "Speed"): local SLAM per inserted scan at
// 0.02 m (1081-beam UTM-30LX scans in a ring corridor), a loop-closure branch-and-bound search
// (7 m, 30° window), and whole-system SLAM per scan at 40 Hz.
#include <benchmark/benchmark.h>

#include "core/slam/graph/branch_and_bound.hpp"
#include "core/slam/graph/graph_slam.hpp"
#include "core/slam/graph/local_trajectory_builder.hpp"
#include "core/slam/graph/testing/ray_caster.hpp"

namespace {

using mwf::Pose2;
using namespace mwf::slam::graph;
using testing::AddBox;
using testing::Segment;

std::vector<Segment> Ring() {
  std::vector<Segment> w;
  AddBox(w, 0, 0, 20, 14);
  AddBox(w, 3, 3, 17, 11);
  for (const double x : {6.0, 11.0, 14.5}) AddBox(w, x, 0.0, x + 0.4, 0.6);
  for (const double x : {5.0, 9.5, 13.0}) AddBox(w, x, 13.3, x + 0.7, 14.0);
  AddBox(w, 8.0, 1.3, 8.3, 1.6);
  return w;
}

// Poses along the bottom corridor of the ring, `step_m` apart, there and back.
std::vector<Pose2> Path(double step_m) {
  std::vector<Pose2> p;
  for (double x = 1.5; x <= 18.5; x += step_m) p.push_back({x, 1.5 + 0.2 * std::sin(x), 0.1 * std::cos(x)});
  for (double x = 18.5; x >= 1.5; x -= step_m) p.push_back({x, 1.5 + 0.2 * std::sin(x), M_PI + 0.1 * std::cos(x)});
  return p;
}

mwf::LaserScan Scan(const std::vector<Segment>& w, const Pose2& pose, double stamp) {
  return testing::MakeScan(w, pose, 1081, 270.0 * M_PI / 180.0, 30.0, stamp);
}

void BM_LocalSlamPerInsertedScan(benchmark::State& state) {
  const auto world = Ring();
  const auto path = Path(0.25);  // every scan passes the motion filter
  std::vector<mwf::LaserScan> scans;
  for (std::size_t i = 0; i < path.size(); ++i) scans.push_back(Scan(world, path[i], 0.1 * i));
  GraphSlamConfig config;  // defaults: 0.02 m submaps, 0.05 m coarse grids
  LocalTrajectoryBuilder local(config);
  std::size_t i = 0;
  double stamp = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % scans.size();
    const RangeData data = ScanToRangeData(scans[k], config.laser_in_base, config.preprocess);
    stamp += 1.0;
    const auto r = local.AddRangeData(stamp, data, path[k]);
    benchmark::DoNotOptimize(r.local_pose);
  }
}
BENCHMARK(BM_LocalSlamPerInsertedScan)->Unit(benchmark::kMillisecond);

void BM_LoopClosureSearch(benchmark::State& state) {
  const auto world = Ring();
  const auto path = Path(0.25);
  GraphSlamConfig config;
  config.submaps.num_range_data = 40;
  LocalTrajectoryBuilder local(config);
  for (std::size_t i = 0; i < 40; ++i) {
    local.AddRangeData(static_cast<double>(i), ScanToRangeData(Scan(world, path[i], 0.1 * i), config.laser_in_base, config.preprocess), path[i]);
  }
  const Submap& submap = *local.submaps().front();
  const PrecomputationGridStack stack(submap.coarse, config.loop_closure.branch_and_bound_depth);
  const Pose2 truth = path[20];
  const RangeData data = ScanToRangeData(Scan(world, truth, 0.0), config.laser_in_base, config.preprocess);
  const PointCloud points = AdaptiveVoxelFilter(data.returns, 0.5, 200, 50.0);
  const Pose2 in_submap = Between(submap.local_pose, truth);
  const Pose2 initial{in_submap.x + 2.0, in_submap.y - 1.0, in_submap.theta + 0.2};
  const SearchWindow window{config.loop_closure.linear_search_window_m, config.loop_closure.angular_search_window_rad};
  for (auto _ : state) {
    const auto m = BranchAndBoundMatch(stack, points, initial, window, config.loop_closure.min_score);
    if (!m) state.SkipWithError("no match");
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_LoopClosureSearch)->Unit(benchmark::kMillisecond);

void BM_PrecomputationGridStack(benchmark::State& state) {
  const auto world = Ring();
  const auto path = Path(0.25);
  GraphSlamConfig config;
  LocalTrajectoryBuilder local(config);
  for (std::size_t i = 0; i < 60; ++i) {
    local.AddRangeData(static_cast<double>(i), ScanToRangeData(Scan(world, path[i], 0.1 * i), config.laser_in_base, config.preprocess), path[i]);
  }
  for (auto _ : state) {
    PrecomputationGridStack stack(local.submaps().front()->coarse, config.loop_closure.branch_and_bound_depth);
    benchmark::DoNotOptimize(stack.depth());
  }
}
BENCHMARK(BM_PrecomputationGridStack)->Unit(benchmark::kMillisecond);

// Whole graph SLAM (local + loop closure + optimisation) per scan at 40 Hz and 0.5 m/s; real-time
// factor = 25 ms / time per scan.
void BM_GraphSlamPerScan40Hz(benchmark::State& state) {
  const auto world = Ring();
  const auto path = Path(0.5 / 40.0);
  std::vector<mwf::LaserScan> scans;
  for (std::size_t i = 0; i < path.size(); ++i) scans.push_back(Scan(world, path[i], 0.025 * i));
  for (auto _ : state) {
    GraphSlam slam(GraphSlamConfig{});
    for (std::size_t i = 0; i < scans.size(); ++i) slam.AddScan(scans[i], mwf::Odometry{scans[i].stamp_s, path[i], {}});
    slam.Finish();
    benchmark::DoNotOptimize(slam.CurrentPose());
  }
  state.counters["scans"] = static_cast<double>(scans.size());
  state.counters["ms_per_scan"] = benchmark::Counter(static_cast<double>(scans.size()) * state.iterations(),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_GraphSlamPerScan40Hz)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
