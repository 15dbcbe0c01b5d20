// Real data: the rbpf back end on the first scans of the Intel Research Lab log (Radish, corrected
// poses as reference) degraded by the shared protocol tool (seed 1). Skips when ../shared/data is absent.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "bench/slam_bench/carmen_run.hpp"

namespace mwf::slam::bench {
namespace {

const std::string kIntel = MWF_SHARED_DIR "/data/carmen/intel-corrected.log.gz";

TEST(RbpfData, IntelFirst200ScansBeatOdometry) {
  if (!std::filesystem::exists(kIntel)) GTEST_SKIP() << "../shared/data absent: " << kIntel;
  std::string degraded, reference;
  const std::string work = ::testing::TempDir() + "/mwf_rbpf_intel";
  if (!DegradeWithSharedTool(MWF_SHARED_DIR, kIntel, work, degraded, reference))
    GTEST_SKIP() << "python3 or shared/tools/carmen_degrade.py unavailable";
  const DegradedLog log = LoadDegraded(degraded, reference, 200);
  ASSERT_EQ(log.scans.size(), 200u);
  rbpf::RbpfConfig c;
  c.grid.resolution_m = 0.05;
  c.matcher.kernel_size = 2;  // as bench/slam_bench/carmen_rbpf.yaml
  const RunResult r = RunRbpf(log, c);
  std::printf("intel[0:200] at 0.05 m: odometry ATE %.3f m, rbpf ATE %.3f m, %zu processed, %.1f s\n",
              r.odometry_ate_m, r.ate_m, r.processed, r.wall_s);
  EXPECT_GT(r.odometry_ate_m, 0.3);
  EXPECT_LT(r.ate_m, 0.25);  // measured 0.138 m (seed 1)
  EXPECT_LT(r.ate_m, r.odometry_ate_m / 2);
}

}  // namespace
}  // namespace mwf::slam::bench
