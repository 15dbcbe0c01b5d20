// Real data: the rbpf back end on the Intel Research Lab (first scans) and UT Austin ACES (whole)
// logs (Radish, corrected poses as reference) degraded by the shared protocol tool (seed 1). Skips
// when ../shared/data is absent.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "bench/carmen_slam/carmen_run.hpp"

namespace mwf::slam::bench {
namespace {

const std::string kIntel = MWF_SHARED_DIR "/data/carmen/intel-corrected.log.gz";
const std::string kAces = MWF_SHARED_DIR "/data/carmen/aces-corrected.log.gz";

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
  c.matcher.kernel_size = 2;  // as bench/carmen_slam/carmen_rbpf.yaml
  const RunResult r = RunRbpf(log, c);
  std::printf("intel[0:200] at 0.05 m: odometry ATE %.3f m, rbpf ATE %.3f m, %zu processed, %.1f s\n",
              r.odometry_ate_m, r.ate_m, r.processed, r.wall_s);
  EXPECT_GT(r.odometry_ate_m, 0.3);
  EXPECT_LT(r.ate_m, 0.25);  // measured 0.096 m (seed 1; 0.138 m with the gmapping proposal)
  EXPECT_LT(r.ate_m, r.odometry_ate_m / 2);
}

// ACES: corridors around a courtyard, scans about 1 m apart and turns of up to 40° between them.
// OpenSLAM GMapping reaches 0.501 m ATE on this degraded log (shared/data/README.md); each filter
// seed must stay within twice that. With the GMapping code's proposal (sample the motion model,
// then climb) half of ten seeds diverged by 3-12 m here.
class AcesSeed : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(AcesSeed, WholeLogWithinTwiceGMapping) {
  if (!std::filesystem::exists(kAces)) GTEST_SKIP() << "../shared/data absent: " << kAces;
  std::string degraded, reference;
  const std::string work = ::testing::TempDir() + "/mwf_rbpf_aces_" + std::to_string(GetParam());
  if (!DegradeWithSharedTool(MWF_SHARED_DIR, kAces, work, degraded, reference))
    GTEST_SKIP() << "python3 or shared/tools/carmen_degrade.py unavailable";
  const DegradedLog log = LoadDegraded(degraded, reference);
  ASSERT_EQ(log.scans.size(), 440u);
  rbpf::RbpfConfig c;
  c.grid.resolution_m = 0.05;
  c.matcher.kernel_size = 2;  // as bench/carmen_slam/carmen_rbpf.yaml
  c.seed = GetParam();
  const RunResult r = RunRbpf(log, c);
  std::printf("aces at 0.05 m, filter seed %llu: odometry ATE %.3f m, rbpf ATE %.3f m, %.1f s\n",
              static_cast<unsigned long long>(GetParam()), r.odometry_ate_m, r.ate_m, r.wall_s);
  EXPECT_GT(r.odometry_ate_m, 3.0);
  EXPECT_LT(r.ate_m, 2 * 0.501);
}

INSTANTIATE_TEST_SUITE_P(FilterSeeds, AcesSeed, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace mwf::slam::bench
