// Data tests: reading the real leg_tracker bags in ../shared/data (skipped when absent) with the bag
// reader and the message codecs; md5sums recomputed from the stored definitions; truncated and
// corrupted copies give clean errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <cstring>
#include <fstream>

#include "hw/ros_msgs/bag_io.hpp"
#include "hw/ros_msgs/ros_md5.hpp"

namespace mwf::ros_msgs {
namespace {

namespace fs = std::filesystem;

const std::string kTraining = MWF_SHARED_DIR "/data/leg_tracker_training/";
const std::string kDemo = MWF_SHARED_DIR "/data/leg_tracker_demo/demo_stationary_simple_environment.bag";

#define MWF_REQUIRE_FILE(path)                                                             \
  if (!fs::exists(path)) GTEST_SKIP() << "../shared/data absent: " << (path) << " not found"

TEST(RealBags, PositiveTrainingBag) {
  const std::string path = kTraining + "positive_1_extracted.bag";
  MWF_REQUIRE_FILE(path);
  rosbag::BagReader bag(path);
  EXPECT_EQ(bag.Topics(), (std::vector<std::string>{"/leg_cluster_positions", "/training_scan",
                                                     "/visualization_marker_array"}));
  const auto scans = ReadLaserScans(bag, "/training_scan");
  ASSERT_EQ(scans.size(), 197u);
  for (const LaserScan& s : scans) {
    ASSERT_EQ(s.ranges.size(), 768u);
    EXPECT_FALSE(CheckScanConsistency(s).has_value()) << *CheckScanConsistency(s);
  }
  EXPECT_NEAR(scans[0].angle_min, -2.356, 1e-3);
  EXPECT_NEAR(scans[0].angle_max, 2.350, 1e-3);
  EXPECT_NEAR(scans[0].angle_increment, 0.00614, 1e-5);
  EXPECT_NEAR(scans[0].range_max, 11.0, 0.5);
  const auto legs = ReadTopic<PoseArray>(bag, "/leg_cluster_positions");
  ASSERT_EQ(legs.size(), 197u);
  std::size_t n = 0;
  for (const auto& l : legs) n += l.msg.poses.size();
  EXPECT_GT(n, 197u);  // about 1.5 legs per labelled scan
}

TEST(RealBags, AllTrainingBagsReEncodeBitExactAndMd5sMatch) {
  MWF_REQUIRE_FILE(kTraining);
  std::size_t files = 0, scans = 0, legs = 0;
  for (const auto& entry : fs::directory_iterator(kTraining)) {
    if (entry.path().extension() != ".bag") continue;
    ++files;
    rosbag::BagReader bag(entry.path().string());
    for (const rosbag::Connection& c : bag.connections()) {
      EXPECT_EQ(RosMd5(c.type.name, c.type.definition), c.type.md5sum) << entry.path() << " " << c.topic;
    }
    bag.ForEach([&](const rosbag::BagMessage& m) {
      if (m.type().name == LaserScanType().name) {
        ASSERT_EQ(m.type().md5sum, LaserScanType().md5sum);
        Header h;
        const LaserScan s = DecodeLaserScan(m.data, &h);
        ASSERT_EQ(EncodeLaserScan(s, h), m.data) << entry.path() << " " << m.topic();
        ++scans;
      } else if (m.type().name == PoseArrayType().name) {
        ASSERT_EQ(m.type().md5sum, PoseArrayType().md5sum);
        const PoseArray p = DecodePoseArray(m.data);
        ASSERT_EQ(Encode(p), m.data);
        legs += p.poses.size();
      }
    });
  }
  EXPECT_EQ(files, 7u);
  EXPECT_GT(legs, 1700u);  // "about 1,850 legs over 1,200 scans in total"
  EXPECT_LT(legs, 2000u);
  EXPECT_GT(scans, 2400u);
}

TEST(RealBags, NegativeBagThreeScanners) {
  const std::string path = kTraining + "negative_2.bag";
  MWF_REQUIRE_FILE(path);
  rosbag::BagReader bag(path);
  EXPECT_EQ(bag.Topics(), (std::vector<std::string>{"/left_scan", "/rear_scan", "/right_scan"}));
  for (const char* t : {"/left_scan", "/right_scan", "/rear_scan"}) {
    const auto scans = ReadLaserScans(bag, t);
    EXPECT_NEAR(static_cast<double>(scans.size()), 435.0, 2.0) << t;
  }
}

TEST(RealBags, DemoBag) {
  MWF_REQUIRE_FILE(kDemo);
  rosbag::BagReader bag(kDemo);
  const auto scans = ReadLaserScans(bag, "/scan");
  ASSERT_EQ(scans.size(), 1265u);
  EXPECT_EQ(scans.front().ranges.size(), 512u);
  for (std::size_t i = 1; i < scans.size(); ++i) EXPECT_LE(scans[i - 1].stamp_s, scans[i].stamp_s);
  const double hz = static_cast<double>(scans.size() - 1) / (scans.back().stamp_s - scans.front().stamp_s);
  EXPECT_NEAR(hz, 10.0, 0.5);
}

// Cut and corrupted copies of a real bag (made in a temp dir) give a BagError naming the copy.
TEST(RealBags, TruncatedAndCorruptedCopies) {
  const std::string path = kTraining + "positive_2_extracted.bag";
  MWF_REQUIRE_FILE(path);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const fs::path dir = fs::temp_directory_path() / ("mwf_hw_real_bag_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  struct Cleanup {
    fs::path d;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(d, ec);
    }
  } cleanup{dir};
  const fs::path copy = dir / "copy.bag";
  auto write = [&](const std::string& b) {
    std::ofstream out(copy, std::ios::binary | std::ios::trunc);
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  };
  for (std::size_t n : {std::size_t{5}, std::size_t{100}, std::size_t{5000}, bytes.size() / 2, bytes.size() - 1}) {
    write(bytes.substr(0, n));
    try {
      rosbag::BagReader bag(copy.string());
      bag.ReadAll();
      ADD_FAILURE() << n << "-byte copy read without error";
    } catch (const rosbag::BagError& e) {
      EXPECT_NE(std::string(e.what()).find(copy.string() + ": offset"), std::string::npos) << e.what();
    }
  }
  // The first chunk record follows the 13-byte magic and the bag header record (4096 bytes + lengths).
  const std::size_t chunk = 13 + 8 + 4096;
  std::uint32_t hlen = 0;
  std::memcpy(&hlen, bytes.data() + chunk, 4);
  ASSERT_LT(hlen, 200u);
  const std::size_t data_len_at = chunk + 4 + hlen;
  auto expect_error = [&](const std::string& b, const std::string& what) {
    write(b);
    try {
      rosbag::BagReader bag(copy.string());
      bag.ReadAll();
      ADD_FAILURE() << "corrupt copy read without error, expected: " << what;
    } catch (const rosbag::BagError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  std::string bad = bytes;
  bad.replace(data_len_at, 4, "\xff\xff\xff\xff");
  expect_error(bad, ": offset " + std::to_string(data_len_at) + ": record data length 4294967295 exceeds");
  // The first record inside the chunk claims a huge header.
  bad = bytes;
  bad.replace(data_len_at + 4, 4, "\xff\xff\xff\x7f");
  expect_error(bad, "(chunk data byte 0): record header length 2147483647 exceeds");
  // The chunk's compression field says something else.
  bad = bytes;
  const auto comp = bad.find("compression=none");
  ASSERT_NE(comp, std::string::npos);
  bad.replace(comp + 12, 4, "zzzz");
  expect_error(bad, "unknown chunk compression 'zzzz'");
}

}  // namespace
}  // namespace mwf::ros_msgs
