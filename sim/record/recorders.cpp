#include "sim/record/recorders.hpp"

#include <limits>

#include "hw/ros_msgs/bag_io.hpp"
#include "hw/ros_msgs/conversions.hpp"
#include "hw/ros_msgs/topics.hpp"
#include "sim/sensors/laser_model.hpp"

namespace mwf::sim {
namespace {

ros_msgs::Header MakeHeader(std::uint32_t seq, double stamp_s, const std::string& frame) {
  ros_msgs::Header h;
  h.seq = seq;
  h.stamp = rosbag::Time::FromSec(stamp_s);
  h.frame_id = frame;
  return h;
}

}  // namespace

BagRecorder::BagRecorder(const std::string& path, const Pose2& mount) : bag_(path), mount_(mount) {}

void BagRecorder::OnOdometry(const Odometry& odom) {
  ros_msgs::WriteOdometry(bag_, ros_msgs::kOdomTopic, odom, "odom", "base_link", odom_seq_++);
  ros_msgs::TFMessage tf;
  tf.transforms.push_back(ros_msgs::TransformFromPose2(odom.pose, odom.stamp_s, "odom", "base_link"));
  ros_msgs::WriteMessage(bag_, ros_msgs::kTfTopic, rosbag::Time::FromSec(odom.stamp_s), tf);
}

void BagRecorder::OnScan(const ScanFrame& f) {
  const double t = f.scan.stamp_s;
  const rosbag::Time time = rosbag::Time::FromSec(t);
  ros_msgs::TFMessage tf;
  tf.transforms.push_back(ros_msgs::TransformFromPose2(mount_, t, "base_link", f.scan.frame_id));
  ros_msgs::WriteMessage(bag_, ros_msgs::kTfTopic, time, tf);
  ros_msgs::WriteLaserScan(bag_, ros_msgs::kScanTopic, f.scan, scan_seq_++);
  // Ground truth.
  Odometry truth;
  truth.stamp_s = t;
  truth.pose = f.truth.robot_pose;
  truth.twist = f.truth.robot_velocity;
  ros_msgs::WriteMessage(bag_, ros_msgs::kTruthOdomTopic, time,
                         ros_msgs::OdometryFromMwf(truth, "map", "base_link_truth", truth_seq_));
  ros_msgs::PersonArray people, people_laser;
  people.header = MakeHeader(truth_seq_, t, "map");
  people_laser.header = MakeHeader(truth_seq_, t, f.scan.frame_id);
  const Pose2 laser_from_world = f.truth.laser_pose.Inverse();
  ros_msgs::PoseArray legs;
  legs.header = people.header;
  for (const auto& p : f.truth.people) {
    if (p.gone) continue;  // left the world
    ros_msgs::Person person;
    const Eigen::Vector2d mid = 0.5 * (p.legs[0].center + p.legs[1].center);
    person.pose = ros_msgs::PoseFromPose2({mid.x(), mid.y(), p.heading_rad});
    person.id = static_cast<std::uint32_t>(p.id);
    people.people.push_back(person);
    person.pose = ros_msgs::PoseFromPose2(laser_from_world * Pose2{mid.x(), mid.y(), p.heading_rad});
    people_laser.people.push_back(person);
    for (const auto& leg : p.legs) legs.poses.push_back(ros_msgs::PoseFromPose2({leg.center.x(), leg.center.y(), 0.0}));
  }
  ros_msgs::WriteMessage(bag_, ros_msgs::kTruthPeopleTopic, time, people);
  ros_msgs::WriteMessage(bag_, ros_msgs::kTruthLegsTopic, time, legs);
  ros_msgs::WriteMessage(bag_, ros_msgs::kTruthPeopleLaserTopic, time, people_laser);
  ++truth_seq_;
}

void BagRecorder::OnCommand(double stamp_s, const Twist& cmd) {
  ros_msgs::WriteMessage(bag_, ros_msgs::kCmdVelTopic, rosbag::Time::FromSec(stamp_s), ros_msgs::TwistFromMwf(cmd));
}

CarmenRecorder::CarmenRecorder(const std::string& path, const std::string& decimated_path, int decimate,
                               const Pose2& mount)
    : full_(path), decimate_(decimate), mount_(mount) {
  if (decimate_ > 1) decimated_ = std::make_unique<carmen::CarmenWriter>(decimated_path);
  full_.WriteLaserInBase(mount);
  if (decimated_) decimated_->WriteLaserInBase(mount);
}

void CarmenRecorder::OnOdometry(const Odometry& odom) {
  odometry_.Add(odom);
  while (!pending_.empty() && pending_.front().scan.stamp_s <= odom.stamp_s) {
    Write(pending_.front());
    pending_.pop_front();
  }
  full_.WriteOdometry(odom);
  if (decimated_) decimated_->WriteOdometry(odom);
}

void CarmenRecorder::OnScan(const ScanFrame& f) {
  PendingScan s{f.scan, f.truth.robot_pose};
  const auto latest = odometry_.LatestStamp();
  if (pending_.empty() && latest && *latest >= f.scan.stamp_s) {
    Write(s);
  } else {
    pending_.push_back(std::move(s));
  }
}

void CarmenRecorder::Write(const PendingScan& s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto odom = odometry_.At(s.scan.stamp_s);
  const Pose2 odom_pose = odom ? odom->pose : Pose2{nan, nan, nan};
  const Pose2 laser = odom_pose * mount_;
  full_.WriteTruePose(s.scan.stamp_s, s.true_pose, odom_pose);
  full_.WriteLaser(s.scan, laser, odom_pose);
  if (decimated_) {
    decimated_->WriteTruePose(s.scan.stamp_s, s.true_pose, odom_pose);
    decimated_->WriteLaser(DecimateScan(s.scan, decimate_), laser, odom_pose);
  }
}

void CarmenRecorder::Close() {
  for (const PendingScan& s : pending_) Write(s);
  pending_.clear();
  full_.Close();
  if (decimated_) decimated_->Close();
}

void PathRecorder::OnScan(const ScanFrame& f) {
  robot_path.push_back(f.truth.robot_pose);
  if (people_paths.size() < f.truth.people.size()) people_paths.resize(f.truth.people.size());
  for (std::size_t i = 0; i < f.truth.people.size(); ++i) people_paths[i].push_back(f.truth.people[i].position);
  int n = 0;
  for (const auto& l : f.labels) n += l.kind == HitKind::kPerson;
  if (n > best_person_beams) {
    best_person_beams = n;
    best_scan = f;
  }
}

}  // namespace mwf::sim
