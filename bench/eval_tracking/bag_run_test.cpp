#include "bench/eval_tracking/bag_run.hpp"
#include "bench/eval_tracking/association_outputs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "bench/perf/synthetic_scene.hpp"
#include "core/perception/leg_training.hpp"
#include "hw/ros_msgs/bag_io.hpp"
#include "hw/ros_msgs/conversions.hpp"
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

// How the truth is written: leg_tracker/PersonArray with a header, the same without header, or one
// leg_tracker/Person message per person (the layout of leg_tracker_benchmarks).
enum class Truth { kArray, kHeaderless, kPerPerson };

struct BagSpec {
  Truth truth = Truth::kArray;
  int truth_every = 1;                   // annotate every n-th scan
  std::optional<Pose2> odom_pose;        // write /odom (child base_link) with the robot still here
  std::optional<Pose2> mount;            // write /tf base_link -> laser
  int bad_scan = -1;                     // this scan's header disagrees with its ranges
};
BagSpec Spec(Truth truth, int every = 1, std::optional<Pose2> odom = std::nullopt,
             std::optional<Pose2> mount = std::nullopt) {
  return {truth, every, odom, mount};
}

// 8 s of the synthetic scene at 40 Hz in frame "laser".
std::string WriteBag(const BagSpec& spec) {
  // One file per test and process: ctest -j runs the tests of this program side by side.
  static int serial = 0;
  const std::string path = ::testing::TempDir() + "/mwf_eval_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           std::to_string(::getpid()) + "_" + std::to_string(serial++) + ".bag";
  rosbag::BagWriter bag(path);
  for (int k = 0; k < 320; ++k) {
    LaserScan s = CastScan(SceneAt(k), 10.0 + 0.025 * k);
    s.frame_id = "laser";
    if (k == spec.bad_scan) s.range_max = s.range_min;
    if (spec.odom_pose) {
      Odometry o;
      o.stamp_s = s.stamp_s - 0.001;
      o.pose = *spec.odom_pose;
      ros_msgs::WriteOdometry(bag, "/odom", o, "odom", "/base_link");
    }
    if (spec.mount && k % 40 == 0) {
      const ros_msgs::TFMessage tf{{ros_msgs::TransformFromPose2(*spec.mount, s.stamp_s, "base_link", "laser")}};
      ros_msgs::WriteMessage(bag, "/tf", rosbag::Time::FromSec(s.stamp_s - 0.002), tf);
    }
    ros_msgs::WriteLaserScan(bag, "/scan", s, static_cast<std::uint32_t>(k));
    if (k % spec.truth_every != 0) continue;
    const auto truth = TruthAt(k);
    const rosbag::Time t = rosbag::Time::FromSec(s.stamp_s + 0.001);
    if (spec.truth == Truth::kHeaderless) {
      ros_msgs::RosWriter w;
      w.PutLength(truth.size());
      for (std::size_t i = 0; i < truth.size(); ++i) {
        w.Put(truth[i].x());
        w.Put(truth[i].y());
        for (double v : {0.0, 0.0, 0.0, 0.0, 1.0}) w.Put(v);
        w.Put(static_cast<std::uint32_t>(i + 1));
      }
      bag.Write("/truth", HeaderlessPeopleType(), t, w.Take());
    } else if (spec.truth == Truth::kPerPerson) {
      for (std::size_t i = 0; i < truth.size(); ++i) {
        ros_msgs::Person p;
        p.pose.position = {truth[i].x(), truth[i].y(), 0.0};
        p.id = static_cast<std::uint32_t>(i + 1);
        ros_msgs::WriteMessage(bag, "/truth", rosbag::Time::FromSec(s.stamp_s + 0.001 * static_cast<double>(i + 1)), p);
      }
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

BagRunOptions Options() {
  BagRunOptions o;
  o.scan_topic = "/scan";
  o.truth_topic = "/truth";
  o.perception.model_path = SyntheticModel();
  return o;
}

TEST(BagRun, TracksAndScoresEveryTruthLayout) {
  for (Truth layout : {Truth::kArray, Truth::kHeaderless, Truth::kPerPerson}) {
    BagRunOptions o = Options();
    const std::string bag = WriteBag(Spec(layout));
    const BagRunResult r = RunOnBag(bag, o);
    EXPECT_EQ(r.scans.size(), 320u);
    EXPECT_EQ(r.bad_scans, 0u);
    EXPECT_EQ(r.truth_messages, layout == Truth::kPerPerson ? 640u : 320u);
    ASSERT_EQ(r.truth.size(), 320u);  // two Person messages after one scan are one frame
    EXPECT_EQ(r.truth[50].scan_index, 50u);
    EXPECT_EQ(r.truth[50].people_in_scan.size(), 2u);
    EXPECT_EQ(r.scored.size(), 320u);
    EXPECT_EQ(r.mot.frames, 320u);
    EXPECT_EQ(r.mot.ground_truth, 640u);
    // People need δ of walking to start, so the first scans are misses; then tracked.
    EXPECT_GT(r.mot.Mota(), 0.6) << r.mot.ToJson();
    EXPECT_LT(r.mot.Motp(), 0.15) << r.mot.ToJson();
    EXPECT_EQ(r.mot.id_switches, 0u) << r.mot.ToJson();
    // Only the sector of person 1 (y = 1 m ahead: bearings > 0).
    o.min_angle_rad = 0.0;
    o.max_angle_rad = M_PI;
    EXPECT_EQ(RunOnBag(bag, o).mot.ground_truth, 320u);
  }
}

TEST(BagRun, ScansWithoutTruthAreScoredTheirTracksFalsePositives) {
  const BagRunResult r = RunOnBag(WriteBag(Spec(Truth::kPerPerson, 10)), Options());
  EXPECT_EQ(r.truth.size(), 32u);
  EXPECT_EQ(r.mot.frames, 320u);
  EXPECT_EQ(r.mot.ground_truth, 64u);
  std::size_t fp_without_truth = 0;
  for (const ScoredFrame& f : r.scored)
    if (f.scan_index % 10 != 0)
      for (const MotEvent& e : f.events) {
        EXPECT_EQ(e.kind, MotEventKind::kFalsePositive);
        ++fp_without_truth;
      }
  EXPECT_GT(fp_without_truth, 300u);  // two tracked people in most of the 288 scans without truth
  EXPECT_GE(r.mot.false_positives, fp_without_truth);
}

TEST(BagRun, LaserMountFromTfOrOptionOrAClearError) {
  const Pose2 robot{3.0, -1.0, 0.4}, mount{0.85, 0.235, 0.7348};
  BagRunOptions o = Options();
  o.odom_topic = "/odom";
  const BagRunResult r = RunOnBag(WriteBag(Spec(Truth::kArray, 1, robot, mount)), o);
  EXPECT_NEAR(r.laser_in_base.x, mount.x, 1e-9);
  EXPECT_NEAR(r.laser_in_base.theta, mount.theta, 1e-9);
  EXPECT_NE(r.mount_source.find("/tf: base_link -> laser"), std::string::npos) << r.mount_source;
  const Pose2 want = robot * mount;
  EXPECT_NEAR(r.frames[100].scan_in_odom.x, want.x, 1e-6);
  EXPECT_NEAR(r.frames[100].scan_in_odom.y, want.y, 1e-6);
  EXPECT_NEAR(r.frames[100].scan_in_odom.theta, want.theta, 1e-6);
  EXPECT_GT(r.mot.Mota(), 0.6) << r.mot.ToJson();  // scored back in the laser frame
  // No /tf: an error naming both frames and the option.
  const std::string no_tf = WriteBag(Spec(Truth::kArray, 1, robot));
  try {
    RunOnBag(no_tf, o);
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("no /tf or /tf_static chain from 'base_link' (child frame of /odom) to 'laser'"),
              std::string::npos) << w;
    EXPECT_NE(w.find("--laser-pose"), std::string::npos) << w;
  }
  // The option wins.
  o.laser_in_base = Pose2{0.1, 0.0, 0.0};
  const BagRunResult g = RunOnBag(no_tf, o);
  EXPECT_NEAR(g.frames[0].scan_in_odom.x, (robot * *o.laser_in_base).x, 1e-6);
  EXPECT_NE(g.mount_source.find("--laser-pose"), std::string::npos);
}

// The truth of a scan that is dropped (bad header) has no frame to be scored in: it is counted, not
// merged into the previous scan's frame (which would hold the same ids twice).
TEST(BagRun, TruthOfADroppedScanIsCountedNotMerged) {
  BagSpec spec = Spec(Truth::kPerPerson);
  spec.bad_scan = 100;
  const BagRunResult r = RunOnBag(WriteBag(spec), Options());
  EXPECT_EQ(r.bad_scans, 1u);
  EXPECT_EQ(r.truth_after_bad_scan, 2u);  // both people of scan 100
  EXPECT_EQ(r.scans.size(), 319u);
  EXPECT_EQ(r.mot.ground_truth, 2u * 319u) << r.mot.ToJson();
}

// Without odometry the tracker runs in the frame of laser odometry (the scans matched to each
// other): for a scanner that stands still that frame stays on the scan frame, people walking
// through the scene or not; with --no-laser-odometry it is the scan frame itself.
TEST(BagRun, LaserOdometryOfAStandingScannerStaysPut) {
  const std::string bag = WriteBag(Spec(Truth::kArray));
  BagRunOptions o = Options();
  const BagRunResult lo = RunOnBag(bag, o);
  EXPECT_EQ(lo.tracking_frame, "laser odometry");
  for (const ScanFrame& f : lo.frames) {
    ASSERT_LT(f.scan_in_odom.Translation().norm(), 0.05) << f.stamp_s;
    ASSERT_LT(std::abs(f.scan_in_odom.theta), 0.02) << f.stamp_s;
  }
  o.laser_odometry = false;
  const BagRunResult raw = RunOnBag(bag, o);
  EXPECT_EQ(raw.tracking_frame, "scan");
  for (const ScanFrame& f : raw.frames) ASSERT_EQ(f.scan_in_odom.Translation().norm(), 0.0);
  EXPECT_GT(lo.mot.Mota(), 0.6) << lo.mot.ToJson();
  EXPECT_NEAR(lo.mot.Mota(), raw.mot.Mota(), 0.05) << lo.mot.ToJson() << " " << raw.mot.ToJson();
}

TEST(BagRun, AssociationsCsvHasOneRowPerEventAndThePictureIsWritten) {
  const BagRunResult r = RunOnBag(WriteBag(Spec(Truth::kPerPerson, 2)), Options());
  const std::string dir = ::testing::TempDir() + "/mwf_eval_assoc_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  WriteAssociationsCsv(r, dir + "/associations.csv");
  RenderAssociations(r, dir + "/associations.png");
  std::size_t events = 0, fps = 0;
  for (const ScoredFrame& f : r.scored) events += f.events.size();
  std::ifstream csv(dir + "/associations.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "stamp_s,scan_index,truth_id,track_id,kind,distance_m,truth_x_m,truth_y_m,track_x_m,track_y_m");
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    if (line.find(",fp,") != std::string::npos) {
      ++fps;
      EXPECT_NE(line.find(",fp,,,,"), std::string::npos) << line;  // no distance or truth position
    }
  }
  EXPECT_EQ(rows, events);
  EXPECT_EQ(fps, r.mot.false_positives);
  EXPECT_GT(std::filesystem::file_size(dir + "/associations.png"), 1000u);
}

TEST(BagRun, MissingTopicIsAClearError) {
  BagRunOptions o = Options();
  o.scan_topic = "/nope";
  try {
    RunOnBag(WriteBag(Spec(Truth::kArray)), o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no topic '/nope'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mwf::eval_tracking
