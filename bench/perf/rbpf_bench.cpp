// Benchmarks of the rbpf back end: the mean filter update (scan matching of every particle,
// weighting, resampling, map insertion) with 30 particles at 0.02 m on simulated 1081-beam
// UTM-30LX scans of a room, and a whole Intel log at 0.05 m when ../shared/data is present.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "bench/carmen_slam/carmen_run.hpp"
#include "core/slam/rbpf/rbpf_slam.hpp"
#include "core/slam/rbpf/relocalization.hpp"
#include "core/slam/rbpf/sim_room_testing.hpp"

namespace {

using namespace mwf;
using namespace mwf::slam;

// Scans along a straight walk through the L-shaped room, 5 cm apart.
std::vector<std::pair<LaserScan, Pose2>> Walk(int n) {
  const auto room = rbpf::testing::AsymmetricRoom();
  std::vector<std::pair<LaserScan, Pose2>> out;
  for (int i = 0; i < n; ++i) {
    const Pose2 p{1.5 + 0.05 * i, 1.5 + 0.01 * i, 0.2};
    LaserScan s = rbpf::testing::SimulateScan(room, p, 1081, 1.5 * M_PI, 30.0);
    s.stamp_s = 0.025 * i;
    out.emplace_back(std::move(s), p);
  }
  return out;
}

// Counter: hill-climb score evaluations per particle and processed update.
void EvaluationsPerClimb(benchmark::State& state, const rbpf::RbpfSlam& slam) {
  const auto& c = slam.counters();
  if (c.processed > 1)
    state.counters["evals_per_climb"] = static_cast<double>(c.match_evaluations) /
                                        (static_cast<double>(c.processed - 1) * slam.config().particles);
}

// Feeds the walk's scans to a filter made from `c`, one AddScan per iteration (a fresh filter
// after the last scan, outside the timing). Returns the filter for counters.
std::unique_ptr<rbpf::RbpfSlam> RunUpdates(benchmark::State& state, const rbpf::RbpfConfig& c) {
  const auto walk = Walk(100);
  std::size_t i = 0;
  auto slam = std::make_unique<rbpf::RbpfSlam>(c);
  for (auto _ : state) {
    if (i == walk.size()) {
      state.PauseTiming();
      slam = std::make_unique<rbpf::RbpfSlam>(c);
      i = 0;
      state.ResumeTiming();
    }
    slam->AddScan(walk[i].first, Odometry{walk[i].first.stamp_s, walk[i].second, {}});
    ++i;
  }
  EvaluationsPerClimb(state, *slam);
  return slam;
}

// Defaults (30 particles) at 0.02 m with every scan a processed update (linear and angular update
// 0), so the time per AddScan is the filter update.
rbpf::RbpfConfig EveryScanUpdates() {
  rbpf::RbpfConfig c;
  c.grid.resolution_m = 0.02;
  c.linear_update_m = 0.0;
  c.angular_update_rad = 0.0;
  return c;
}

void BM_FilterUpdate(benchmark::State& state) {
  rbpf::RbpfConfig c = EveryScanUpdates();
  c.particles = static_cast<int>(state.range(0));
  const auto slam = RunUpdates(state, c);
  state.counters["live_tiles"] = static_cast<double>(slam->LiveTiles());
  for (const auto& [key, value] : slam->Stats().values)
    if (key == std::string("resamplings") || key == std::string("processed_scans")) state.counters[key] = value;
}
BENCHMARK(BM_FilterUpdate)->Arg(30)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(200);

// 30 particles with the GMapping code's proposal (sample the motion model, climb from the sample)
// instead of the default Gaussian one.
void BM_FilterUpdateGmappingProposal(benchmark::State& state) {
  rbpf::RbpfConfig c = EveryScanUpdates();
  c.proposal = rbpf::Proposal::kGmapping;
  RunUpdates(state, c);
}
BENCHMARK(BM_FilterUpdateGmappingProposal)->Unit(benchmark::kMillisecond)->Iterations(200);

// The same with lskip = 3 (every 4th beam matched), GMapping's knob for dense scanners.
void BM_FilterUpdateLskip3(benchmark::State& state) {
  rbpf::RbpfConfig c = EveryScanUpdates();
  c.lskip = 3;
  RunUpdates(state, c);
}
BENCHMARK(BM_FilterUpdateLskip3)->Unit(benchmark::kMillisecond)->Iterations(200);

// 30 particles with the climb's step halvings (GMapping "iterations", default 5; first argument) on
// N threads (second argument).
void BM_FilterUpdateIterations(benchmark::State& state) {
  rbpf::RbpfConfig c = EveryScanUpdates();
  c.matcher.iterations = static_cast<int>(state.range(0));
  c.threads = static_cast<int>(state.range(1));
  RunUpdates(state, c);
}
BENCHMARK(BM_FilterUpdateIterations)
    ->Args({3, 1})
    ->Args({4, 1})
    ->Args({4, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(200)
    ->UseRealTime();

// 30 particles matched and inserted on 2 threads (the calling one included).
void BM_FilterUpdateThreads(benchmark::State& state) {
  rbpf::RbpfConfig c = EveryScanUpdates();
  c.threads = static_cast<int>(state.range(0));
  RunUpdates(state, c);
}
BENCHMARK(BM_FilterUpdateThreads)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(200)->UseRealTime();

// 30 particles with the matching end points thinned to match_point_spacing_m (mm, first argument) on
// N threads (second argument).
void BM_FilterUpdateSpacing(benchmark::State& state) {
  rbpf::RbpfConfig c = EveryScanUpdates();
  c.match_point_spacing_m = static_cast<double>(state.range(0)) / 1000.0;
  c.threads = static_cast<int>(state.range(1));
  RunUpdates(state, c);
}
BENCHMARK(BM_FilterUpdateSpacing)
    ->Args({20, 1})
    ->Args({20, 2})
    ->Args({40, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(200)
    ->UseRealTime();

// 30 particles with the climb's first levels (argument) scoring end points 0.1 m apart.
void BM_FilterUpdateCoarseLevels(benchmark::State& state) {
  rbpf::RbpfConfig c = EveryScanUpdates();
  c.matcher.coarse_levels = static_cast<int>(state.range(0));
  RunUpdates(state, c);
}
BENCHMARK(BM_FilterUpdateCoarseLevels)->Arg(2)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond)->Iterations(200);

// 30 particles with end points thinned to one per map cell (match_point_spacing_m = resolution) and
// the climb's first 3 step sizes scoring end points 0.1 m apart, on N threads (argument).
void BM_FilterUpdateThinned(benchmark::State& state) {
  rbpf::RbpfConfig c = EveryScanUpdates();
  c.match_point_spacing_m = c.grid.resolution_m;
  c.matcher.coarse_levels = 3;
  c.threads = static_cast<int>(state.range(0));
  RunUpdates(state, c);
}
BENCHMARK(BM_FilterUpdateThinned)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(200)->UseRealTime();

// One score evaluation of a 1081-beam scan against a room map at 0.02 m (the hill climber's unit of
// work, about 40-70 per particle and update): kernel_size and free_check as arguments.
void BM_MatcherScore(benchmark::State& state) {
  const rbpf::testing::RoomMatchCase room = rbpf::testing::MakeRoomMatchCase();
  const grid::LogOddsGrid& map = room.map;
  const Pose2 truth = room.truth;
  const rbpf::MatchBeams& b = room.beams;
  rbpf::MatcherConfig mc;
  mc.kernel_size = static_cast<int>(state.range(0));
  mc.free_check = state.range(1) != 0;
  rbpf::ScanMatcher m(mc);
  double x = 0;
  for (auto _ : state) x += m.Score(map, Pose2{truth.x + 0.001, truth.y, truth.theta}, b);
  benchmark::DoNotOptimize(x);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(b.points.size()));
}
BENCHMARK(BM_MatcherScore)->Args({1, 1})->Args({1, 0})->Args({2, 1});

// The search after an odometry jump (relocalization.hpp): a 1081-beam scan against the room map at
// 0.02 m, over ±1.5 m (3 jump sigmas) and every heading, from a guess 0.9 m and 1.4 rad off, on N
// threads (argument).
void BM_Relocalize(benchmark::State& state) {
  const rbpf::testing::RoomMatchCase room = rbpf::testing::MakeRoomMatchCase();
  const grid::LogOddsGrid& map = room.map;
  const Pose2 truth = room.truth;
  const rbpf::MatchBeams& b = room.beams;
  const rbpf::ScanMatcher m{rbpf::MatcherConfig{}};
  rbpf::RelocalizationWindow w;
  w.half_xy_m = 1.5;
  w.half_theta_rad = M_PI;
  rbpf::RelocalizationResult r;
  for (auto _ : state)
    r = rbpf::Relocalize(m, map, Pose2{truth.x + 0.7, truth.y - 0.55, truth.theta - 1.4}, b, w,
                         static_cast<int>(state.range(0)));
  state.counters["grid_evaluations"] = r.grid_evaluations;
  state.counters["error_mm"] = 1000.0 * std::hypot(r.laser_pose.x - truth.x, r.laser_pose.y - truth.y);
}
BENCHMARK(BM_Relocalize)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Map insertion of one 1081-beam scan at 0.02 m (Bresenham rays and end points), into one grid
// (argument 1, cache-warm) or round-robin into 30 separate grids (argument 30, as 30 particles).
void BM_InsertScan(benchmark::State& state) {
  const auto room = rbpf::testing::AsymmetricRoom();
  const Pose2 p{4.0, 3.8, 0.4};
  const LaserScan scan = rbpf::testing::SimulateScan(room, p, 1081, 1.5 * M_PI, 30.0);
  grid::GridConfig g;
  std::vector<grid::LogOddsGrid> maps;
  for (int i = 0; i < state.range(0); ++i) maps.emplace_back(g);
  std::size_t i = 0, cells = 0;
  for (auto _ : state) {
    rbpf::testing::InsertScan(maps[i], scan, p);
    i = (i + 1) % maps.size();
  }
  for (std::size_t k = 0; k < scan.size(); ++k)
    if (scan.IsValid(k)) cells += static_cast<std::size_t>(std::ceil(scan.ranges[k] / g.resolution_m));
  state.counters["cells_per_scan"] = static_cast<double>(cells);
}
BENCHMARK(BM_InsertScan)->Arg(1)->Arg(30)->Unit(benchmark::kMicrosecond);

void BM_IntelWholeLog(benchmark::State& state) {
  const std::string path = MWF_SHARED_DIR "/data/carmen/intel-corrected.log.gz";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("../shared/data absent");
    return;
  }
  std::string degraded, reference;
  if (!bench::DegradeWithSharedTool(MWF_SHARED_DIR, path, "/tmp/mwf_slam_bench", degraded, reference)) {
    state.SkipWithError("python3 or carmen_degrade.py unavailable");
    return;
  }
  const bench::DegradedLog log = bench::LoadDegraded(degraded, reference);
  rbpf::RbpfConfig c;
  c.grid.resolution_m = 0.05;
  c.matcher.kernel_size = 2;  // as bench/carmen_slam/carmen_rbpf.yaml
  for (auto _ : state) {
    const bench::RunResult r = bench::RunRbpf(log, c);
    state.counters["ate_m"] = r.ate_m;
    state.counters["processed"] = static_cast<double>(r.processed);
  }
}
BENCHMARK(BM_IntelWholeLog)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
