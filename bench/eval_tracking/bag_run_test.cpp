#include "bench/eval_tracking/bag_run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "bench/tracking_bench/synthetic_scene.hpp"
#include "core/perception/leg_training.hpp"
#include "hw/ros_msgs/bag_io.hpp"
#include "hw/ros_msgs/ros_serialization.hpp"
#include "hw/rosbag/bag_writer.hpp"

namespace mwf::eval_tracking {
namespace {

using tracking_bench::CastScan;
using tracking_bench::SceneAt;

// A forest trained on the synthetic scenes, saved where the detector can load it.
std::string SyntheticModel() {
  // Per process: ctest -j runs this program's tests side by side, and a stale file from another
  // build must never be read.
  const std::string path = ::testing::TempDir() + "/mwf_eval_tracking_forest_" + std::to_string(::getpid()) + ".yml.gz";
  if (std::filesystem::exists(path)) return path;
  const perception::PerceptionConfig cfg;
  std::vector<perception::FeatureVector> x;
  std::vector<bool> y;
  for (int k = 0; k < 400; k += 9) {
    std::vector<bool> labels;
    const LaserScan s = CastScan(SceneAt(k), 0.0, &labels);
    for (const auto& smp : perception::BeamLabelledSamples(s, labels, cfg)) {
      x.push_back(smp.features);
      y.push_back(smp.is_leg);
    }
  }
  perception::ForestTrainOptions o;
  o.num_trees = 15;
  perception::LegForest f;
  f.Train(x, y, o);
  f.Save(path);
  return path;
}

// True person centres of SceneAt(k) (midpoints of each leg pair).
std::vector<Eigen::Vector2d> TruthAt(int k) {
  const auto c = SceneAt(k);
  return {0.5 * (c[6].centre + c[7].centre), 0.5 * (c[8].centre + c[9].centre)};
}

rosbag::MessageType HeaderlessPeopleType() {
  return {"test_msgs/PeopleNoHeader", "0123456789abcdef0123456789abcdef",
          "test_msgs/PersonNoHeader[] people\n"};
}

// 8 s of the synthetic scene at 40 Hz; truth every 10th scan, with or without a header.
std::string WriteBag(bool headerless) {
  // One file per test and process: ctest -j runs the tests of this program side by side.
  const std::string path = ::testing::TempDir() + "/mwf_eval_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           std::to_string(::getpid()) + (headerless ? "_nohdr.bag" : "_hdr.bag");
  rosbag::BagWriter bag(path);
  for (int k = 0; k < 320; ++k) {
    const LaserScan s = CastScan(SceneAt(k), 10.0 + 0.025 * k);
    ros_msgs::WriteLaserScan(bag, "/scan", s, static_cast<std::uint32_t>(k));
    if (k % 10 != 0) continue;
    const auto truth = TruthAt(k);
    const rosbag::Time t = rosbag::Time::FromSec(s.stamp_s + 0.001);
    if (headerless) {
      ros_msgs::RosWriter w;
      w.PutLength(truth.size());
      for (std::size_t i = 0; i < truth.size(); ++i) {
        w.Put(truth[i].x());
        w.Put(truth[i].y());
        for (double v : {0.0, 0.0, 0.0, 0.0, 1.0}) w.Put(v);
        w.Put(static_cast<std::uint32_t>(i + 1));
      }
      bag.Write("/truth", HeaderlessPeopleType(), t, w.Take());
    } else {
      ros_msgs::PersonArray a;
      a.header.stamp = rosbag::Time::FromSec(s.stamp_s);
      a.header.frame_id = "laser";
      for (std::size_t i = 0; i < truth.size(); ++i) {
        ros_msgs::Person p;
        p.pose.position = {truth[i].x(), truth[i].y(), 0.0};
        p.id = static_cast<std::uint32_t>(i + 1);
        a.people.push_back(p);
      }
      ros_msgs::WriteMessage(bag, "/truth", t, a);
    }
  }
  bag.Close();
  return path;
}

TEST(BagRun, TracksAndScoresSyntheticBagWithAndWithoutHeaders) {
  for (bool headerless : {false, true}) {
    BagRunOptions o;
    o.scan_topic = "/scan";
    o.truth_topic = "/truth";
    o.perception.model_path = SyntheticModel();
    const BagRunResult r = RunOnBag(WriteBag(headerless), o);
    EXPECT_EQ(r.scans.size(), 320u);
    EXPECT_EQ(r.bad_scans, 0u);
    ASSERT_EQ(r.truth.size(), 32u);
    EXPECT_EQ(r.truth[5].scan_index, 50u);  // both rules give the scan the truth was made for
    EXPECT_EQ(r.mot.ground_truth, 64u);
    // People need δ of walking to start, so the first annotated scans are misses; then tracked.
    EXPECT_GT(r.mot.Mota(), 0.6) << r.mot.ToJson();
    EXPECT_LT(r.mot.Motp(), 0.15) << r.mot.ToJson();
    EXPECT_EQ(r.mot.id_switches, 0u) << r.mot.ToJson();
    // Only the sector of person 1 (y = 1 m ahead: bearings > 0).
    o.min_angle_rad = 0.0;
    o.max_angle_rad = M_PI;
    EXPECT_EQ(RunOnBag(WriteBag(headerless), o).mot.ground_truth, 32u);
  }
}

TEST(BagRun, MissingTopicIsAClearError) {
  BagRunOptions o;
  o.scan_topic = "/nope";
  o.perception.model_path = SyntheticModel();
  try {
    RunOnBag(WriteBag(false), o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no topic '/nope'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mwf::eval_tracking
