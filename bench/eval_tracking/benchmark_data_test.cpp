// Data test: the full CLEAR-MOT evaluation on leg_tracker_benchmarks' general_tracking_moving_1
// (../shared/data/leg_tracker_benchmarks; skipped when absent), by the protocol of its clear_mot.py
// (bag_run.hpp): /ground_truth_people_tracks (leg_tracker/Person), sector -80..12 degrees, odometry
// with the laser mount from /tf. The zip is extracted with python3's zipfile module (scripts/deps.sh
// installs python3).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench/eval_tracking/bag_run.hpp"

namespace mwf::eval_tracking {
namespace {

namespace fs = std::filesystem;

const std::string kZip = MWF_SHARED_DIR "/data/leg_tracker_benchmarks/general_tracking_moving_1.bag.zip";

// The figures at the current tracker and detector defaults. THE ONE PLACE TO UPDATE when the
// defaults change (issue 22); leg_tracker itself scores MOTA 10.2 % here (Leigh et al. 2015,
// Table III, "Moving").
struct Pinned {
  std::size_t misses, false_positives, id_switches, ground_truth, frames;
};
constexpr Pinned kAtDefaults{114, 4, 0, 133, 873};  // MOTA 11.3 %
// The same without /odom: the tracker runs on laser odometry (bag_run.hpp, laser_odometry).
constexpr Pinned kWithoutOdometry{114, 6, 0, 133, 873};  // MOTA 9.8 %

// Extracts the bag once per process into a folder of its own; "" when python3 cannot.
std::string ExtractedBag() {
  static const std::string path = [] {
    const fs::path dir = fs::path(::testing::TempDir()) / ("mwf_ltb_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string cmd = "python3 -m zipfile -e '" + kZip + "' '" + dir.string() + "'";
    if (std::system(cmd.c_str()) != 0) return std::string();
    return (dir / "general_tracking_moving_1.bag").string();
  }();
  return path;
}

TEST(LegTrackerBenchmark, GeneralTrackingMoving1AtTheDefaultsWithAndWithoutOdometry) {
  if (!fs::exists(kZip)) GTEST_SKIP() << "../shared/data absent: " << kZip << " not found";
  const std::string bag = ExtractedBag();
  ASSERT_TRUE(!bag.empty() && fs::exists(bag)) << "could not extract " << kZip << " with python3 -m zipfile";
  BagRunOptions o;
  o.scan_topic = "/scan";
  o.odom_topic = "/odom";
  o.truth_topic = "/ground_truth_people_tracks";
  o.min_angle_rad = -80.0 * M_PI / 180.0;
  o.max_angle_rad = 12.0 * M_PI / 180.0;
  const BagRunResult r = RunOnBag(bag, o);
  BagRunOptions no_odom = o;
  no_odom.odom_topic.clear();
  const BagRunResult lo = RunOnBag(bag, no_odom);
  fs::remove_all(fs::path(bag).parent_path());

  // The recording as documented in ../shared/data/README.md.
  EXPECT_EQ(r.scans.size(), 873u);
  EXPECT_EQ(r.bad_scans, 0u);
  EXPECT_EQ(r.truth_messages, 153u);
  EXPECT_EQ(r.truth.size(), 123u);  // 30 scans carry two people: one frame each
  EXPECT_EQ(r.truth_unmatched, 0u);
  // left_laser on base_link from /tf (the /odom child frame is "/base_link").
  EXPECT_NEAR(r.laser_in_base.x, 0.850326, 1e-6);
  EXPECT_NEAR(r.laser_in_base.y, 0.235214, 1e-6);
  EXPECT_NEAR(r.laser_in_base.theta * 180.0 / M_PI, 42.10, 0.01);
  EXPECT_NE(r.mount_source.find("base_link -> left_laser"), std::string::npos) << r.mount_source;

  const ClearMotResult& m = r.mot;
  EXPECT_EQ(m.frames, kAtDefaults.frames) << m.ToJson();
  EXPECT_EQ(m.ground_truth, kAtDefaults.ground_truth) << m.ToJson();
  EXPECT_EQ(m.misses, kAtDefaults.misses) << m.ToJson();
  EXPECT_EQ(m.false_positives, kAtDefaults.false_positives) << m.ToJson();
  EXPECT_EQ(m.id_switches, kAtDefaults.id_switches) << m.ToJson();
  // clear_mot.py's own consistency check: ground truth = correct + switches + misses.
  EXPECT_EQ(m.ground_truth, m.correct + m.id_switches + m.misses) << m.ToJson();

  // Without odometry (as a recording may come): laser odometry keeps the world still.
  const ClearMotResult& l = lo.mot;
  EXPECT_EQ(lo.tracking_frame, "laser odometry");
  EXPECT_EQ(l.frames, kWithoutOdometry.frames) << l.ToJson();
  EXPECT_EQ(l.ground_truth, kWithoutOdometry.ground_truth) << l.ToJson();
  EXPECT_EQ(l.misses, kWithoutOdometry.misses) << l.ToJson();
  EXPECT_EQ(l.false_positives, kWithoutOdometry.false_positives) << l.ToJson();
  EXPECT_EQ(l.id_switches, kWithoutOdometry.id_switches) << l.ToJson();
}

}  // namespace
}  // namespace mwf::eval_tracking
