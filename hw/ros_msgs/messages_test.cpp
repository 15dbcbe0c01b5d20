// Unit tests of the ROS message codecs: MD5 test vectors, real md5sums, bit-exact round trips of every
// message type, bounded decoding of bad bytes, planar conversions and a typed bag round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "hw/ros_msgs/bag_io.hpp"
#include "hw/ros_msgs/conversions.hpp"
#include "hw/ros_msgs/messages.hpp"
#include "hw/ros_msgs/ros_md5.hpp"
#include "hw/ros_msgs/topics.hpp"

namespace mwf::ros_msgs {
namespace {

namespace fs = std::filesystem;

TEST(Md5, Rfc1321TestSuite) {
  EXPECT_EQ(Md5Hex(""), "d41d8cd98f00b204e9800998ecf8427e");
  EXPECT_EQ(Md5Hex("a"), "0cc175b9c0f1b6a831c399e269772661");
  EXPECT_EQ(Md5Hex("abc"), "900150983cd24fb0d6963f7d28e17f72");
  EXPECT_EQ(Md5Hex("message digest"), "f96b697d7cb7938d525a2f31aaf161d0");
  EXPECT_EQ(Md5Hex("abcdefghijklmnopqrstuvwxyz"), "c3fcd3d76192e4007dfb496cca67e13b");
  EXPECT_EQ(Md5Hex("12345678901234567890123456789012345678901234567890123456789012345678901234567890"),
            "57edf4a22be3c955ac49da2e2107b67a");
}

TEST(RosMd5, KnownMessageTypes) {
  EXPECT_EQ(HeaderType().md5sum, "2176decaecbce78abc3b96ef049fabed");
  EXPECT_EQ(LaserScanType().md5sum, "90c7ef2dc6895d81024acba2ac42f369");
  EXPECT_EQ(PoseArrayType().md5sum, "916c28c5764443f268b296bb671b9d97");
  EXPECT_EQ(TFMessageType().md5sum, "94810edda583a504dfda3829e70d7eec");
  EXPECT_EQ(TwistType().md5sum, "9f195f881246fdfa2798d1d3eebca84a");
  EXPECT_EQ(OdometryType().md5sum, "cd5e73d190d741a2f92e81eda573aca7");
  // leg_tracker/PersonArray (Header header, Person[] people; Person: geometry_msgs/Pose pose, uint32 id).
  EXPECT_EQ(PersonArrayType().md5sum, RosMd5("leg_tracker/PersonArray", PersonArrayType().definition));
  EXPECT_EQ(PersonArrayType().name, "leg_tracker/PersonArray");
  // leg_tracker/Person as recorded in leg_tracker_benchmarks (/ground_truth_people_tracks).
  EXPECT_EQ(PersonType().name, "leg_tracker/Person");
  EXPECT_EQ(PersonType().md5sum, "4f334171b5664340c323a1982b554a22");
}

TEST(RosMd5, ConstantsCommentsAndMissingDependencies) {
  // Comments and blank lines do not count; constants come first whatever their place.
  const std::string a = "# c\nuint8 X=1 # one\n\nint32 v  # value\n";
  const std::string b = "int32 v\nuint8 X=1\n";
  EXPECT_EQ(RosMd5("p/A", a), RosMd5("p/A", b));
  EXPECT_EQ(RosMd5("p/A", b), Md5Hex("uint8 X=1\nint32 v"));
  EXPECT_THROW(RosMd5("p/B", "Foo f\n"), std::invalid_argument);
}

Header MakeHeader() { return {42, Time{1426480000, 123456789}, "laser"}; }

TEST(Codecs, HeaderWireLayout) {
  const Bytes b = Encode(MakeHeader());
  ASSERT_EQ(b.size(), 4u + 8u + 4u + 5u);
  EXPECT_EQ(b[0], 42);
  EXPECT_EQ(b[12], 5);  // frame_id length
  EXPECT_EQ(std::string(b.begin() + 16, b.end()), "laser");
  EXPECT_EQ(DecodeHeader(b), MakeHeader());
}

template <typename T, typename D>
void ExpectRoundTrip(const T& m, D decode) {
  const Bytes b = Encode(m);
  const T back = decode(b);
  EXPECT_EQ(back, m);
  EXPECT_EQ(Encode(back), b);
  // Every strict prefix fails cleanly; one trailing byte too.
  for (std::size_t n = 0; n < b.size(); ++n) {
    EXPECT_THROW(decode(std::span<const std::uint8_t>(b.data(), n)), DecodeError) << n;
  }
  Bytes longer = b;
  longer.push_back(0);
  EXPECT_THROW(decode(longer), DecodeError);
}

TEST(Codecs, PoseArrayRoundTrip) {
  PoseArray m{MakeHeader(), {}};
  m.poses.push_back({{1.5, -2.25, 0.0}, {0, 0, 0.5, 0.8660254037844386}});
  m.poses.push_back({{3.0, 4.0, 1e-9}, {0.1, 0.2, 0.3, 0.9}});
  ExpectRoundTrip(m, DecodePoseArray);
}

TEST(Codecs, TFMessageRoundTrip) {
  TFMessage m;
  m.transforms.push_back(TransformFromPose2({1.0, 2.0, 0.5}, 3.25, "odom", "base_link"));
  m.transforms.push_back(TransformFromPose2({-1.0, 0.1, -3.0}, 3.25, "map", "odom"));
  ExpectRoundTrip(m, DecodeTFMessage);
}

TEST(Codecs, TwistRoundTrip) { ExpectRoundTrip(TwistFromMwf({0.5, -0.1, 1.25}), DecodeTwist); }

TEST(Codecs, OdometryRoundTrip) {
  OdometryMsg m = OdometryFromMwf({12.5, {1.0, -2.0, 0.75}, {0.3, 0.0, -0.2}}, "odom", "base_link", 7);
  for (std::size_t i = 0; i < 36; ++i) m.pose_covariance[i] = 0.01 * static_cast<double>(i);
  m.twist_covariance[35] = 4.0;
  ExpectRoundTrip(m, DecodeOdometry);
  EXPECT_EQ(Encode(m).size(), 4u + 8u + 4u + 4u + 4u + 9u + 56u + 288u + 48u + 288u);
}

TEST(Codecs, PersonArrayRoundTrip) {
  PersonArray m{MakeHeader(), {{PoseFromPose2({1.0, 2.0, 0.0}), 3}, {PoseFromPose2({-4.0, 0.5, 1.0}), 9}}};
  ExpectRoundTrip(m, DecodePersonArray);
}

TEST(Codecs, PersonRoundTripAndExactSize) {
  const Person m{PoseFromPose2({4.76, -2.81, 0.3}), 12};
  ExpectRoundTrip(m, DecodePerson);
  Bytes b = Encode(m);
  EXPECT_EQ(b.size(), 60u);
  b.push_back(0);
  EXPECT_THROW(DecodePerson(b), DecodeError);
  b.resize(59);
  EXPECT_THROW(DecodePerson(b), DecodeError);
}

TEST(Codecs, BeamLabelsRoundTrip) {
  BeamLabels m{MakeHeader(), {0, 1, 2, 2}, {0, 0, 3, 3}, {-1, -1, 0, 1}};
  ExpectRoundTrip(m, DecodeBeamLabels);
  EXPECT_EQ(BeamLabelsType().name, "mwf_msgs/BeamLabels");
  EXPECT_EQ(BeamLabelsType().md5sum, RosMd5("mwf_msgs/BeamLabels", BeamLabelsType().definition));
  m.leg.pop_back();
  EXPECT_THROW(Encode(m), std::invalid_argument);
}

LaserScan MakeScan() {
  LaserScan s;
  s.stamp_s = 10.025;
  s.frame_id = "laser";
  s.angle_min = static_cast<float>(-2.356194490192345);
  s.angle_increment = static_cast<float>(0.004363323129985824);
  s.angle_max = static_cast<float>(s.angle_min + 1080 * s.angle_increment);
  s.time_increment_s = static_cast<float>(1.0 / 40 / 1440);
  s.scan_time_s = 0.025f;
  s.range_min = 0.1f;
  s.range_max = 30.0f;
  for (int i = 0; i < 1081; ++i) s.ranges.push_back(i % 97 == 0 ? NAN : 0.1f + 0.001f * static_cast<float>(i));
  s.intensities.assign(1081, 100.0f);
  return s;
}

TEST(Codecs, LaserScanRoundTrip) {
  const LaserScan s = MakeScan();
  const Bytes b = EncodeLaserScan(s, 5);
  EXPECT_EQ(b.size(), 4u + 8u + 4u + 5u + 7u * 4u + 4u + 1081u * 4u + 4u + 1081u * 4u);
  Header h;
  const LaserScan back = DecodeLaserScan(b, &h);
  EXPECT_EQ(h.seq, 5u);
  EXPECT_EQ(h.stamp, (Time{10, 25000000}));
  EXPECT_EQ(back.frame_id, "laser");
  EXPECT_DOUBLE_EQ(back.stamp_s, 10.025);
  EXPECT_EQ(back.angle_min, s.angle_min);
  EXPECT_EQ(back.angle_increment, s.angle_increment);
  EXPECT_EQ(back.range_max, s.range_max);
  ASSERT_EQ(back.ranges.size(), s.ranges.size());
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    if (std::isnan(s.ranges[i])) {
      EXPECT_TRUE(std::isnan(back.ranges[i]));
    } else {
      EXPECT_EQ(back.ranges[i], s.ranges[i]);
    }
  }
  EXPECT_EQ(back.intensities, s.intensities);
  EXPECT_EQ(EncodeLaserScan(back, h), b);
  EXPECT_FALSE(CheckScanConsistency(back).has_value());
}

TEST(Codecs, LaserScanBadBytes) {
  Bytes b = EncodeLaserScan(MakeScan());
  for (std::size_t n : {0u, 10u, 30u, 60u, 100u}) {
    EXPECT_THROW(DecodeLaserScan(std::span<const std::uint8_t>(b.data(), n)), DecodeError);
  }
  // A range count far beyond the bytes left is rejected before any allocation.
  const std::size_t count_at = 4 + 8 + 4 + 5 + 7 * 4;
  b[count_at + 3] = 0x7f;
  try {
    DecodeLaserScan(b);
    FAIL();
  } catch (const DecodeError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'ranges' at byte 49"), std::string::npos) << e.what();
  }
}

TEST(Conversions, PlanarPosesAndTwists) {
  for (double yaw : {0.0, 0.3, -1.2, 3.0, -3.1}) {
    EXPECT_NEAR(YawFromQuaternion(QuaternionFromYaw(yaw)), yaw, 1e-12);
  }
  const Pose2 p = Pose2FromPose(PoseFromPose2({1.0, -2.0, 2.5}));
  EXPECT_DOUBLE_EQ(p.x, 1.0);
  EXPECT_DOUBLE_EQ(p.y, -2.0);
  EXPECT_NEAR(p.theta, 2.5, 1e-12);
  const Odometry o = OdometryToMwf(OdometryFromMwf({2.5, {1, 2, 0.5}, {0.4, 0.1, -0.3}}));
  EXPECT_DOUBLE_EQ(o.stamp_s, 2.5);
  EXPECT_DOUBLE_EQ(o.twist.vx, 0.4);
  EXPECT_DOUBLE_EQ(o.twist.vy, 0.1);
  EXPECT_DOUBLE_EQ(o.twist.wz, -0.3);
  const TransformStamped t = TransformFromPose2({3, 4, -0.5}, 1.0, "odom", "base_link");
  EXPECT_EQ(t.header.frame_id, "odom");
  EXPECT_EQ(t.child_frame_id, "base_link");
  EXPECT_NEAR(Pose2FromTransform(t).theta, -0.5, 1e-12);
  PersonTrack track;
  track.id = 4;
  track.position = {1.0, 2.0};
  track.velocity = {0.0, 1.0};
  const PersonArray a = PersonArrayFromTracks({track}, Header{});
  ASSERT_EQ(a.people.size(), 1u);
  EXPECT_EQ(a.people[0].id, 4u);
  EXPECT_NEAR(YawFromQuaternion(a.people[0].pose.orientation), M_PI / 2, 1e-12);
  const auto back = TracksFromPersonArray(a);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].position, track.position);
}

// A run-style bag with every topic of topics.hpp, written and read back through the typed helpers.
TEST(BagIo, RunBagRoundTrip) {
  const fs::path dir = fs::temp_directory_path() / ("mwf_hw_msgs_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "run.bag").string();
  struct Cleanup {
    fs::path d;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(d, ec);
    }
  } cleanup{dir};
  std::vector<LaserScan> scans;
  {
    rosbag::BagWriter bag(path);
    for (std::uint32_t k = 0; k < 20; ++k) {
      LaserScan s = MakeScan();
      s.stamp_s = 0.025 * (k + 1);
      s.ranges[k] = 5.0f;
      scans.push_back(s);
      WriteLaserScan(bag, kScanTopic, s, k);
      const Time t = Time::FromSec(s.stamp_s);
      WriteOdometry(bag, kOdomTopic, {s.stamp_s, {0.1 * k, 0.0, 0.01 * k}, {0.1, 0, 0}});
      WriteMessage(bag, kTfTopic, t, TFMessage{{TransformFromPose2({0.1 * k, 0, 0}, s.stamp_s, "odom", "base_link")}});
      WriteMessage(bag, kCmdVelTopic, t, TwistFromMwf({0.5, 0, 0.1}));
      WriteMessage(bag, kTruthPeopleTopic, t, PersonArray{{k, t, "map"}, {{PoseFromPose2({2, 1, 0}), 0}}});
      WriteMessage(bag, kTruthLegsTopic, t, PoseArray{{k, t, "map"}, {PoseFromPose2({2, 1.1, 0}), PoseFromPose2({2, 0.9, 0})}});
      WriteMessage(bag, kTruthOdomTopic, t, OdometryFromMwf({s.stamp_s, {1, 2, 3}, {}}, "map", "base_link_truth", k));
      WriteMessage(bag, kTruthScanLabelsTopic, t,
                   BeamLabels{{k, t, "laser"}, std::vector<std::uint8_t>(1081, 1), std::vector<std::uint32_t>(1081, 0),
                              std::vector<std::int8_t>(1081, -1)});
    }
    bag.Close();
  }
  rosbag::BagReader bag(path);
  EXPECT_EQ(bag.Topics().size(), 8u);
  EXPECT_EQ(ReadTopic<BeamLabels>(bag, kTruthScanLabelsTopic).at(5).msg.kind.size(), 1081u);
  const auto got = ReadLaserScans(bag, kScanTopic);
  ASSERT_EQ(got.size(), 20u);
  for (std::size_t k = 0; k < got.size(); ++k) EXPECT_EQ(got[k].ranges[k], 5.0f);
  EXPECT_EQ(ReadOdometry(bag, kOdomTopic).at(3).pose.x, 0.1 * 3);
  EXPECT_EQ(ReadTopic<PersonArray>(bag, kTruthPeopleTopic).at(19).msg.header.seq, 19u);
  EXPECT_EQ(ReadTopic<PoseArray>(bag, kTruthLegsTopic).at(0).msg.poses.size(), 2u);
  EXPECT_EQ(ReadTopic<TwistMsg>(bag, kCmdVelTopic).size(), 20u);
  EXPECT_EQ(ReadTopic<TFMessage>(bag, kTfTopic).at(2).msg.transforms.at(0).child_frame_id, "base_link");
  EXPECT_EQ(ReadTopic<OdometryMsg>(bag, kTruthOdomTopic).at(0).msg.child_frame_id, "base_link_truth");
  // Wrong type or missing topic: a BagError naming both.
  EXPECT_THROW(ReadLaserScans(bag, kOdomTopic), rosbag::BagError);
  EXPECT_THROW(ReadTopic<PoseArray>(bag, "/nope"), rosbag::BagError);
}

}  // namespace
}  // namespace mwf::ros_msgs
